// A JSON text as a tree that remembers where each value came from, so that a scene file's
// reader (common/scene/scene_file.cpp) can say "line 12, column 5" about a value it refuses,
// not only that something is wrong. nlohmann-json (Debian's nlohmann-json3-dev) does the
// parsing: its event interface (SAX) calls us for every key and value, and we build the tree,
// noting each one's byte offset, refusing a key given twice in one object (nlohmann's own tree
// keeps the last silently), and holding the text within the limits below.
// Introduced in chapter 04, the first to read scene files (docs/scene-files.md).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/maths/checks.hpp"
#include "common/scene/json_text.hpp"
#include "common/scene/scene_files.hpp"

namespace raystep {

// Something wrong in a scene file: what, and where (a byte offset into the text, turned into
// a line and column by the message). A setting the tracer cannot use, as any other: the
// program says so in one line, with exit code 2.
struct SceneFileError : SettingError {
    using SettingError::SettingError;
};

struct JsonNode {
    enum class Kind : unsigned char { null, boolean, number, string, array, object };
    Kind kind = Kind::null;
    bool boolean = false;
    double number = 0.0;     // a number's value in double (nlohmann's)
    std::string text;        // a string's value; a number's digits as the file has them
    std::string key;         // its key in the enclosing object
    std::size_t key_at = 0;  // byte offsets of its key (or of itself, outside an object)...
    std::size_t at = 0;      // ... and of its value
    std::vector<JsonNode> children;  // an array's items, an object's members in file order
};

inline const char* kind_name(JsonNode::Kind kind)
{
    switch (kind) {
    case JsonNode::Kind::null: return "null";
    case JsonNode::Kind::boolean: return "true or false";
    case JsonNode::Kind::number: return "a number";
    case JsonNode::Kind::string: return "a string";
    case JsonNode::Kind::array: return "a list [...]";
    case JsonNode::Kind::object: return "an object {...}";
    }
    return "?";
}

// The text and its tree; where(offset) is "line L, column C" (both from 1; columns count
// characters, not bytes, as an editor does).
class JsonDocument {
public:
    std::string text;
    JsonNode root;

    std::string where(std::size_t offset) const
    {
        offset = std::min(offset, text.size());
        const auto line = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset) - 1;
        std::size_t column = 1;
        for (std::size_t i = *line; i < offset; ++i)
            column += (static_cast<unsigned char>(text[i]) & 0xC0) != 0x80 ? 1 : 0;  // not a continuation byte
        return "line " + std::to_string(line - line_starts_.begin() + 1) + ", column " + std::to_string(column);
    }

    // An error about the value at `offset`: "line L, column C: what".
    [[noreturn]] void fail(std::size_t offset, const std::string& what) const
    {
        throw SceneFileError(where(offset) + ": " + what);
    }

    void index_lines()
    {
        line_starts_.assign(1, 0);
        for (std::size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n') line_starts_.push_back(i + 1);
    }

private:
    std::vector<std::size_t> line_starts_;
};

namespace json_detail {

// A read-only stream over the text that can say how far nlohmann's lexer has read: at each
// event that is just past the token it reports (one character further after a number, which
// the lexer ends by reading the character after it).
class CountingBuffer : public std::streambuf {
public:
    explicit CountingBuffer(std::string& text)
    {
        char* begin = text.data();
        setg(begin, begin, begin + text.size());
    }
    std::size_t consumed() const { return static_cast<std::size_t>(gptr() - eback()); }
};

// Builds the tree from nlohmann's events. A token starts at the first character after the
// previous event's end that is not white space or a separator (',' or ':').
class TreeBuilder {
public:
    using json = nlohmann::json;

    TreeBuilder(JsonDocument& document, const CountingBuffer& buffer) : doc_(document), buffer_(buffer) {}

    bool null() { return leaf(JsonNode::Kind::null); }
    bool boolean(bool value)
    {
        if (!leaf(JsonNode::Kind::boolean)) return false;
        last().boolean = value;
        return true;
    }
    bool number_integer(json::number_integer_t value) { return number(static_cast<double>(value)); }
    bool number_unsigned(json::number_unsigned_t value) { return number(static_cast<double>(value)); }
    bool number_float(json::number_float_t value, const std::string&) { return number(value); }
    bool string(std::string& value)
    {
        if (!leaf(JsonNode::Kind::string)) return false;
        last().text = std::move(value);
        return true;
    }
    bool binary(json::binary_t&) { return refuse(token_start(), "binary values are not JSON text"); }
    bool start_object(std::size_t) { return open(JsonNode::Kind::object); }
    bool start_array(std::size_t) { return open(JsonNode::Kind::array); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }

    bool key(std::string& name)
    {
        const std::size_t at = token_start();
        last_end_ = buffer_.consumed();
        auto [seen, fresh] = keys_.back().try_emplace(name, at);
        if (!fresh) {
            const std::string first = " (the first at " + doc_.where(seen->second) + ")";
            return refuse(at, json_member_path(paths_.back(), name) + ": " +
                                  (paths_.back() == "materials" ? "a second material named " + json_detail::quoted(name)
                                                                : "the key " + json_detail::quoted(name) + " is given twice") +
                                  first);
        }
        pending_key_ = std::move(name);
        pending_key_at_ = at;
        return true;
    }

    bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e)
    {
        // nlohmann counts the characters read, the offending one included.
        const std::size_t at = std::min(position > 0 ? position - 1 : 0, doc_.text.size());
        const char c = at < doc_.text.size() ? doc_.text[at] : '\0';
        const char* hint = c == '/' ? " (JSON has no comments)"
                           : c == 'N' || c == 'n' || c == 'I' || c == 'i' ? " (JSON has no NaN or infinity)"
                                                                          : "";
        return refuse(at, syntax_message(e.what()) + hint);
    }

    // The first refusal, if any: the parse stops there.
    bool failed() const { return !error_.empty(); }
    const std::string& error() const { return error_; }

private:
    std::size_t token_start() const
    {
        std::string_view text = doc_.text;
        std::size_t i = last_end_;
        if (i == 0 && text.substr(0, 3) == "\xEF\xBB\xBF") i = 3;  // UTF-8's byte-order mark
        while (i < text.size() && std::string_view(" \t\r\n,:").find(text[i]) != std::string_view::npos) ++i;
        return i;
    }

    bool refuse(std::size_t offset, const std::string& what)
    {
        if (error_.empty()) error_ = doc_.where(offset) + ": " + what;
        return false;
    }

    // A new node at the current place: the root, an array's next item, or an object's member.
    bool add(JsonNode::Kind kind)
    {
        const std::size_t at = token_start();
        if (++values_ > kSceneFileMaxValues)
            return refuse(at, "more than " + std::to_string(kSceneFileMaxValues) + " values in the file");
        JsonNode node;
        node.kind = kind;
        node.at = at;
        node.key_at = at;
        if (!open_.empty() && open_.back()->kind == JsonNode::Kind::object) {
            node.key = std::move(pending_key_);
            node.key_at = pending_key_at_;
        }
        if (open_.empty()) {
            doc_.root = std::move(node);
        } else {
            open_.back()->children.push_back(std::move(node));
        }
        last_end_ = buffer_.consumed();
        return true;
    }

    JsonNode& last() { return open_.empty() ? doc_.root : open_.back()->children.back(); }

    bool leaf(JsonNode::Kind kind) { return add(kind); }

    bool number(double value)
    {
        if (!leaf(JsonNode::Kind::number)) return false;
        JsonNode& node = last();
        node.number = value;
        // The digits as written, so that a float is read from them in one rounding (through
        // double it would be two, which can differ in the last bit).
        std::string_view text = doc_.text;
        std::size_t end = node.at;
        while (end < text.size() && std::string_view("0123456789+-.eE").find(text[end]) != std::string_view::npos) ++end;
        node.text = std::string(text.substr(node.at, end - node.at));
        return true;
    }

    bool open(JsonNode::Kind kind)
    {
        if (static_cast<int>(open_.size()) >= kSceneFileMaxDepth)
            return refuse(token_start(), "nested more than " + std::to_string(kSceneFileMaxDepth) + " deep");
        if (!add(kind)) return false;
        // Only the innermost open node grows, so pointers to the ones around it stay valid.
        const std::string path = open_.empty() ? ""
                                 : open_.back()->kind == JsonNode::Kind::object
                                     ? json_member_path(paths_.back(), last().key)
                                     : paths_.back() + "[" + std::to_string(open_.back()->children.size() - 1) + "]";
        open_.push_back(&last());
        keys_.emplace_back();
        paths_.push_back(path);
        return true;
    }

    bool close()
    {
        open_.pop_back();
        keys_.pop_back();
        paths_.pop_back();
        last_end_ = buffer_.consumed();
        return true;
    }

    JsonDocument& doc_;
    const CountingBuffer& buffer_;
    std::vector<JsonNode*> open_;  // the arrays and objects not yet closed, outermost first
    std::vector<std::unordered_map<std::string, std::size_t>> keys_;  // each open object's keys so far
    std::vector<std::string> paths_;  // each open node's path, "objects[3]"
    std::string pending_key_;
    std::size_t pending_key_at_ = 0;
    std::size_t last_end_ = 0;
    std::size_t values_ = 0;
    std::string error_;
};

}  // namespace json_detail

// Parses `text` (the whole file) into a tree. Throws SceneFileError naming the line and
// column of the first problem: a syntax error, a key given twice, a limit passed.
inline JsonDocument parse_json_tree(std::string text)
{
    JsonDocument doc;
    doc.text = std::move(text);
    doc.index_lines();
    if (doc.text.size() > kSceneFileMaxBytes)
        throw SceneFileError("the file is larger than " + std::to_string(kSceneFileMaxBytes >> 20) + " MiB");
    json_detail::CountingBuffer buffer(doc.text);
    std::istream in(&buffer);
    json_detail::TreeBuilder builder(doc, buffer);
    const bool ok = nlohmann::json::sax_parse(in, &builder, nlohmann::json::input_format_t::json, true, false);
    if (builder.failed()) throw SceneFileError(builder.error());
    if (!ok) throw SceneFileError(doc.where(doc.text.size()) + ": syntax error");  // not reached: nlohmann says why
    return doc;
}

}  // namespace raystep
