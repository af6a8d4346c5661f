// The two kinds of failure a program reports, and the exit codes they map to
// (common/shell/program.hpp): a bad command line or input is the user's to fix (exit 2); a file
// that cannot be written is the machine's (exit 1).
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace raystep {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct IoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Text from the user (a flag's value, a path) inside a message: control characters become
// \xNN, so that the message stays the one line on stderr that bad input gets.
inline std::string printable(std::string_view text)
{
    std::string out;
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 || byte == 0x7f) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
            out += escaped;
        } else {
            out += c;
        }
    }
    return out;
}

}  // namespace raystep
