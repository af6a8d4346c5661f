// The two kinds of failure a program reports, and the exit codes they map to
// (common/program.hpp): a bad command line or input is the user's to fix (exit 2); a file
// that cannot be written is the machine's (exit 1).
#pragma once

#include <stdexcept>
#include <string>

namespace raystep {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct IoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace raystep
