// Reading typed values out of a JSON tree (common/scene/json_tree.hpp), each refusal one
// message that says where (line and column), which key (its path, `objects[3].radius`) and
// what was expected. Numbers become floats straight from their digits, in one rounding, as a
// C++ compiler reads a float literal: a float written with 9 significant digits (or the
// shortest digits that round-trip, as the writer prints them) reads back to the same bits.
// Introduced in chapter 04, the first to read scene files (docs/scene-files.md).
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "common/maths/checks.hpp"
#include "common/maths/vec.hpp"
#include "common/scene/json_tree.hpp"

namespace raystep {

namespace json_detail {

// How many single-character edits turn a into b (Levenshtein), for "did you mean".
inline std::size_t edit_distance(std::string_view a, std::string_view b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

}  // namespace json_detail

// ", did you mean 'radius'?" when one of `choices` is within two edits of `given`. A choice may
// be a name from the file (a material's), so it is quoted as the file's text is: escaped and cut.
inline std::string did_you_mean(std::string_view given, const std::vector<std::string>& choices)
{
    const std::string* best = nullptr;
    std::size_t best_distance = 3;
    for (const std::string& c : choices) {
        const std::size_t d = json_detail::edit_distance(given.substr(0, 64), c);
        if (d < best_distance) {
            best = &c;
            best_distance = d;
        }
    }
    return best ? ", did you mean " + json_detail::quoted(*best) + "?" : "";
}

// "chrome, floor, red": the words escaped and cut as the file's text is (they may be names from
// the file); given `most`, only the first `most` of them and "and 9 more", so that a list of
// the file's names stays one line a person reads however many the file has.
inline std::string joined(const std::vector<std::string>& words,
                          std::size_t most = std::numeric_limits<std::size_t>::max())
{
    std::string out;
    for (std::size_t i = 0; i < words.size() && i < most; ++i)
        out += (i == 0 ? "" : ", ") + json_detail::escaped(words[i]);
    if (words.size() > most) out += " and " + std::to_string(words.size() - most) + " more";
    return out;
}

// One JSON object of the file, with its path: what keys it may have, which it must.
class JsonObject {
public:
    JsonObject(const JsonDocument& doc, const JsonNode& node, std::string path, std::vector<std::string> keys)
        : doc_(doc), node_(node), path_(std::move(path)), keys_(std::move(keys))
    {
        if (node.kind != JsonNode::Kind::object)
            fail_at(node.at, (path_.empty() ? "the file" : path_) + ": expected an object {...}, got " + kind_name(node.kind));
        for (const JsonNode& member : node.children) {
            bool known = false;
            for (const std::string& k : keys_) known = known || member.key == k;
            if (!known)
                fail_at(member.key_at, member_path(member.key) + ": unknown key" + did_you_mean(member.key, keys_) +
                                           " (expected one of " + joined(keys_) + ")");
        }
    }

    const JsonNode* find(std::string_view key) const
    {
        for (const JsonNode& member : node_.children)
            if (member.key == key) return &member;
        return nullptr;
    }

    const JsonNode& require(std::string_view key) const
    {
        if (const JsonNode* member = find(key)) return *member;
        fail_at(node_.at, (path_.empty() ? "the file" : path_) + ": missing key '" + std::string(key) + "'");
    }

    std::string member_path(std::string_view key) const { return json_member_path(path_, key); }

    const JsonNode& node() const { return node_; }
    const std::string& path() const { return path_; }

private:
    [[noreturn]] void fail_at(std::size_t offset, const std::string& what) const { doc_.fail(offset, what); }

    const JsonDocument& doc_;
    const JsonNode& node_;
    std::string path_;
    std::vector<std::string> keys_;
};

// A float read from a number's digits: finite, and within a float's range.
inline float json_float(const JsonDocument& doc, const JsonNode& node, const std::string& path)
{
    if (node.kind != JsonNode::Kind::number)
        doc.fail(node.at, path + ": expected a number, got " + kind_name(node.kind));
    constexpr double kMost = std::numeric_limits<float>::max();
    if (!(std::fabs(node.number) <= kMost))
        doc.fail(node.at, path + ": " + node.text + " is too large for a float (at most 3.4e38)");
    float value = 0.0f;
    const char* begin = node.text.data();
    const char* end = begin + node.text.size();
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (error == std::errc::result_out_of_range) return static_cast<float>(node.number);  // under 1e-38: 0 or subnormal
    if (error != std::errc() || stop != end || !std::isfinite(value))
        doc.fail(node.at, path + ": " + json_detail::quoted(node.text) + " does not read as a float");
    return value;
}

// A float with its range: [lo, hi], or (lo, hi] when `above_lo`.
inline float json_float(const JsonDocument& doc, const JsonNode& node, const std::string& path, float lo, float hi,
                        bool above_lo = false)
{
    const float value = json_float(doc, node, path);
    const bool in_range = (above_lo ? value > lo : value >= lo) && value <= hi;
    if (!in_range)
        doc.fail(node.at, path + ": expected " + (above_lo ? "more than " : "at least ") + describe(lo) +
                              (hi < std::numeric_limits<float>::max() ? " and at most " + describe(hi) : "") + ", got " +
                              node.text);
    return value;
}

// [x, y, z], three floats; with `non_negative`, none below 0 (a colour, an intensity).
inline vec3 json_vec3(const JsonDocument& doc, const JsonNode& node, const std::string& path, bool non_negative = false)
{
    if (node.kind != JsonNode::Kind::array || node.children.size() != 3)
        doc.fail(node.at, path + ": expected a list of three numbers [x, y, z], got " +
                              (node.kind == JsonNode::Kind::array
                                   ? "a list of " + std::to_string(node.children.size())
                                   : std::string(kind_name(node.kind))));
    vec3 v;
    for (int i = 0; i < 3; ++i) {
        const JsonNode& item = node.children[static_cast<std::size_t>(i)];
        const std::string item_path = path + "[" + std::to_string(i) + "]";
        v[i] = non_negative ? json_float(doc, item, item_path, 0.0f, std::numeric_limits<float>::max())
                            : json_float(doc, item, item_path);
    }
    return v;
}

inline int json_int(const JsonDocument& doc, const JsonNode& node, const std::string& path, int lo, int hi)
{
    const bool whole = node.kind == JsonNode::Kind::number &&
                       node.text.find_first_of(".eE") == std::string::npos;
    if (!whole) doc.fail(node.at, path + ": expected a whole number, got " +
                                      (node.kind == JsonNode::Kind::number ? node.text : kind_name(node.kind)));
    if (!(node.number >= lo && node.number <= hi))
        doc.fail(node.at, path + ": expected " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + node.text);
    return static_cast<int>(node.number);
}

// A string of 1 to `most` bytes without control characters (it is printed in reports).
inline std::string json_string(const JsonDocument& doc, const JsonNode& node, const std::string& path,
                               std::size_t most)
{
    if (node.kind != JsonNode::Kind::string)
        doc.fail(node.at, path + ": expected a string, got " + kind_name(node.kind));
    if (node.text.empty() || node.text.size() > most)
        doc.fail(node.at, path + ": expected 1 to " + std::to_string(most) + " characters, got " +
                              std::to_string(node.text.size()));
    for (const char c : node.text)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
            doc.fail(node.at, path + ": control characters are not allowed here");
    return node.text;
}

// A list, of at most `most` items.
inline const JsonNode& json_list(const JsonDocument& doc, const JsonNode& node, const std::string& path,
                                 std::size_t most)
{
    if (node.kind != JsonNode::Kind::array)
        doc.fail(node.at, path + ": expected a list [...], got " + kind_name(node.kind));
    if (node.children.size() > most)
        doc.fail(node.at, path + ": more than " + std::to_string(most) + " items");
    return node;
}

}  // namespace raystep
