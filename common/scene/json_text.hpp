// A scene file's text inside a message: bytes that are not printable UTF-8 escaped, text cut
// short, nlohmann's syntax errors in plain words, and the path of a key ("objects[3].radius"),
// so that every message about a file stays one readable line (common/scene/json_tree.hpp,
// json_fields.hpp).
// Introduced in chapter 04, the first to read scene files (docs/scene-files.md).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace raystep {

namespace json_detail {

// How many bytes of well-formed UTF-8 start at text[at] (RFC 3629: no overlong form, no
// UTF-16 surrogate, nothing past U+10FFFF), or 0 when they are not a character.
inline std::size_t utf8_character(std::string_view text, std::size_t at)
{
    const auto byte = [&](std::size_t i) { return at + i < text.size() ? static_cast<unsigned char>(text[at + i]) : 0u; };
    const unsigned lead = byte(0);
    const std::size_t length = lead < 0x80 ? 1 : lead >= 0xc2 && lead <= 0xdf ? 2 : lead >= 0xe0 && lead <= 0xef ? 3
                               : lead >= 0xf0 && lead <= 0xf4                 ? 4
                                                                              : 0;
    // The second byte's range is narrower after E0, ED, F0 and F4; every later one is 80 to BF.
    const unsigned low = lead == 0xe0 ? 0xa0 : lead == 0xf0 ? 0x90 : 0x80;
    const unsigned high = lead == 0xed ? 0x9f : lead == 0xf4 ? 0x8f : 0xbf;
    for (std::size_t i = 1; i < length; ++i)
        if (byte(i) < (i == 1 ? low : 0x80) || byte(i) > (i == 1 ? high : 0xbf)) return 0;
    return length;
}

// Text of the file (or its path) inside a message: control characters and bytes that are not
// UTF-8 as \xNN, cut to `most` bytes with "...", so that a message stays one printable line.
inline std::string escaped(std::string_view text, std::size_t most = 40)
{
    std::string out;
    std::size_t i = 0;
    while (i < text.size() && i < most) {
        const auto c = static_cast<unsigned char>(text[i]);
        const std::size_t length = utf8_character(text, i);
        if (length == 0 || c < 0x20 || c == 0x7f) {
            constexpr char kHex[] = "0123456789abcdef";
            out += "\\x";
            out += kHex[c >> 4];
            out += kHex[c & 15];
            ++i;
        } else {
            out.append(text.substr(i, length));
            i += length;
        }
    }
    return out + (i < text.size() ? "..." : "");
}

inline std::string quoted(std::string_view text, std::size_t most = 40)
{
    // Appended piece by piece: g++ 12 warns falsely (-Wrestrict, GCC bug 105651) on "'" + a string.
    std::string out = "'";
    out += escaped(text, most);
    out += "'";
    return out;
}

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 1,
// column 2: " (we say where ourselves).
inline std::string syntax_message(std::string message)
{
    if (const std::size_t column = message.find("column "); column != std::string::npos)
        if (const std::size_t colon = message.find(": ", column); colon != std::string::npos)
            message.erase(0, colon + 2);
    if (message.rfind("[json.exception.", 0) == 0)
        if (const std::size_t end = message.find("] "); end != std::string::npos) message.erase(0, end + 2);
    // One clause after another with commas: a message stays one plain line, free of the
    // semicolons CMake's lists would split a test's expected line at.
    for (std::size_t at; (at = message.find("; ")) != std::string::npos;) message.replace(at, 2, ", ");
    if (const std::size_t dash = message.find(" - "); dash != std::string::npos) message.replace(dash, 3, ": ");
    // What a value may start with, in words a learner reads (and without the lone '[' that
    // would end a CMake list element in the tests' tables).
    const std::string lexer_words = "expected '[', '{', or a literal";
    if (const std::size_t at = message.find(lexer_words); at != std::string::npos)
        message.replace(at, lexer_words.size(), "expected a value: an object, a list, a string, a number, true, false or null");
    // nlohmann echoes what it last read, which may be a byte that is not UTF-8.
    message = escaped(message, 400);
    return message.rfind("syntax error", 0) == 0 ? message : "syntax error: " + message;
}

}  // namespace json_detail

// The path of member `key` of the object at `path`: "objects[3].radius"; a key that is not a
// plain word is quoted, "materials['my chrome']".
inline std::string json_member_path(const std::string& path, std::string_view key)
{
    const bool plain = !key.empty() && key.size() <= 40 && key.find_first_of(".[]'\" ") == std::string_view::npos &&
                       json_detail::quoted(key) == "'" + std::string(key) + "'";
    const std::string part = plain ? std::string(key) : "[" + json_detail::quoted(key) + "]";
    return path.empty() ? part : path + (plain ? "." : "") + part;
}

}  // namespace raystep
