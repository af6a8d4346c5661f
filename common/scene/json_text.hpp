// A scene file's text inside a message: bytes that are not printable UTF-8 escaped, text cut
// short, and the path of a key ("objects[3].radius"), so that every message about a file
// stays one readable line (common/scene/json_tree.hpp, json_fields.hpp).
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
