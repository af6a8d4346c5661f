// The two kinds of failure a program reports, and the exit codes they map to
// (common/shell/program.hpp): a bad command line or input is the user's to fix (exit 2); a file
// that cannot be written is the machine's (exit 1). A message quotes what the user typed, so
// the first part of this file makes such text safe to print.
// Introduced in chapter 01.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

namespace raystep {

// UTF-8 as the messages and the reports need it: how long the character starting at a byte
// is, or that the byte starts none (a stray continuation byte, an overlong or truncated
// sequence, a UTF-16 surrogate, a code point past U+10FFFF), by the rules of RFC 3629,
// section 4; and text from the user made safe to print.

// The length (1 to 4) of the valid UTF-8 character at text[at], or 0 when the bytes there
// are not one.
inline std::size_t utf8_length(std::string_view text, std::size_t at)
{
    const auto byte = [&](std::size_t i) {
        return at + i < text.size() ? static_cast<unsigned char>(text[at + i]) : 0u;
    };
    const unsigned lead = byte(0);
    if (lead < 0x80) return 1;
    const auto continuation = [&](std::size_t i, unsigned low = 0x80, unsigned high = 0xbf) {
        return byte(i) >= low && byte(i) <= high;
    };
    // The second byte's range depends on the lead: it rules out overlong forms and surrogates.
    if (lead >= 0xc2 && lead <= 0xdf) return continuation(1) ? 2 : 0;
    if (lead >= 0xe0 && lead <= 0xef) {
        const unsigned low = lead == 0xe0 ? 0xa0 : 0x80;
        const unsigned high = lead == 0xed ? 0x9f : 0xbf;
        return continuation(1, low, high) && continuation(2) ? 3 : 0;
    }
    if (lead >= 0xf0 && lead <= 0xf4) {
        const unsigned low = lead == 0xf0 ? 0x90 : 0x80;
        const unsigned high = lead == 0xf4 ? 0x8f : 0xbf;
        return continuation(1, low, high) && continuation(2) && continuation(3) ? 4 : 0;
    }
    return 0;
}

// Text from the user (a flag's value, a path, a line of a file) in a message or a report: it
// must stay one readable line. Control characters (C0, DEL and C1) and bytes that are not
// UTF-8 become \xNN; text past `max_length` bytes is cut, at a character, with "..." (a
// 200 MB line is not echoed whole).
inline constexpr std::size_t kMaxEchoed = 200;

inline std::string printable(std::string_view text, std::size_t max_length = kMaxEchoed)
{
    std::string out;
    const auto escape = [&out](unsigned char byte) {
        char escaped[8];
        std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
        out += escaped;
    };
    for (std::size_t i = 0, length = 0; i < text.size(); i += length) {
        if (out.size() >= max_length) return out + "...";
        const auto byte = static_cast<unsigned char>(text[i]);
        const std::size_t valid = utf8_length(text, i);  // 0: not a character
        length = std::max<std::size_t>(valid, 1);
        // C1 controls (U+0080 to U+009F, 0xC2 0x80 to 0xC2 0x9F) are invisible, and some
        // terminals obey them as they do ESC.
        const bool c1 = length == 2 && byte == 0xc2 && static_cast<unsigned char>(text[i + 1]) <= 0x9f;
        if (byte < 0x20 || byte == 0x7f || valid == 0 || c1) {
            for (std::size_t k = i; k < i + length; ++k) escape(static_cast<unsigned char>(text[k]));
        } else {
            out.append(text.substr(i, length));
        }
    }
    return out;
}

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct IoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

[[noreturn]] inline void cannot_write(const std::string& path, const std::string& reason)
{
    throw IoError("cannot write " + printable(path) + ": " + reason);
}

[[noreturn]] inline void cannot_write(const std::string& path, int error)
{
    cannot_write(path, std::strerror(error));
}

}  // namespace raystep
