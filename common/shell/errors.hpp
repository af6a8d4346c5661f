// The two kinds of failure a program reports, and the exit codes they map to
// (common/shell/program.hpp): a bad command line or input is the user's to fix (exit 2); a file
// that cannot be written is the machine's (exit 1).
// Introduced in chapter 01.
#pragma once

#include <cstring>
#include <stdexcept>
#include <string>

#include "common/shell/text.hpp"

namespace raystep {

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
