// The two kinds of failure a program reports, and the exit codes they map to
// (common/shell/program.hpp): a bad command line or input is the user's to fix (exit 2); a file
// that cannot be written is the machine's (exit 1).
// Introduced in chapter 01.
#pragma once

#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

#include "common/shell/text.hpp"

namespace raystep {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct IoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Text from the user (a flag's value, a path, a line of a file) inside a message: it must
// stay one readable line. Control characters (C0, DEL and C1) and bytes that are not UTF-8
// become \xNN; text past `max_length` bytes is cut, at a character, with "..." (a 200 MB line
// is not echoed whole).
inline constexpr std::size_t kMaxEchoed = 200;

inline std::string printable(std::string_view text, std::size_t max_length = kMaxEchoed)
{
    std::string out;
    const auto escape = [&out](unsigned char byte) {
        char escaped[8];
        std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
        out += escaped;
    };
    for (std::size_t i = 0; i < text.size();) {
        if (out.size() >= max_length) return out + "...";
        const auto byte = static_cast<unsigned char>(text[i]);
        const std::size_t length = utf8_length(text, i);
        if (byte < 0x20 || byte == 0x7f || length == 0) {
            escape(byte);
            ++i;
        } else if (is_c1_control(text, i)) {
            escape(byte);
            escape(static_cast<unsigned char>(text[i + 1]));
            i += 2;
        } else {
            out.append(text.substr(i, length));
            i += length;
        }
    }
    return out;
}

}  // namespace raystep
