// The skeleton of every chapter's main(): parse the command line, run, and turn failures into
// one line on stderr and an exit code: 2 for bad input (UsageError, and the tracer's
// SettingError: a render setting it cannot use); 1 for a file that cannot be written
// (IoError), for memory that ran out, or anything else the machine refused;
// 3 for the program's own mistake (std::logic_error: a built-in scene that fails validation,
// a NaN colour), which no input of the user's can fix.
// Introduced in chapter 01.
#pragma once

#include <cstring>
#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>

#include "common/maths/checks.hpp"
#include "common/shell/checked_stdout.hpp"
#include "common/shell/errors.hpp"
#include "common/shell/signal_cleanup.hpp"

namespace raystep {

// Puts std::cout back as it was, however the run ends.
class StdoutSwap {
public:
    explicit StdoutSwap(std::streambuf* replacement) : saved_(std::cout.rdbuf(replacement)) {}
    StdoutSwap(const StdoutSwap&) = delete;
    StdoutSwap& operator=(const StdoutSwap&) = delete;
    ~StdoutSwap()
    {
        std::cout.flush();
        std::cout.rdbuf(saved_);
    }

private:
    std::streambuf* saved_;
};

// The exit code and the line on stderr for the exception being handled.
inline int failure(const std::string& name)
{
    const auto say = [&](const std::string& line, int code) {
        std::cout.flush();  // what was printed before the failure comes before its line
        std::cerr << name << line << '\n';
        return code;
    };
    try {
        throw;
    } catch (const UsageError& e) {
        return say(std::string(": error: ") + e.what(), 2);
    } catch (const SettingError& e) {  // a tracer's setting out of its range (common/maths/checks.hpp)
        return say(std::string(": error: ") + e.what(), 2);
    } catch (const IoError& e) {
        return say(std::string(": error: ") + e.what(), 1);
    } catch (const std::logic_error& e) {
        return say(std::string(": internal error (a bug in the program, not in your input): ") + e.what(), 3);
    } catch (const std::bad_alloc&) {
        return say(": error: out of memory (try a smaller --size)", 1);  // a large --size on a small machine
    } catch (const std::exception& e) {
        return say(std::string(": internal error: ") + e.what(), 1);
    }
}

// The report (and chapter 03's table, chapter 10's timings) is written to stdout, and a
// write there can fail as any other: a full disk behind `> file`, a closed stdout (`>&-`).
// A pipe whose reader has gone (`| head -1`) ends the program quietly by SIGPIPE, as for any
// Unix tool, unless SIGPIPE is ignored: then the write fails with EPIPE and is reported like
// the others.
template <typename Body>
int run_program(const std::string& name, Body&& body)
{
    interrupt::install_once();  // from this thread, the one that writes the files
    CheckedStdout out;
    const StdoutSwap swap(&out);
    try {
        const int code = body();
        std::cout.flush();
        if (out.error() != 0)
            throw IoError(std::string("cannot write the report to stdout: ") + std::strerror(out.error()));
        return code;
    } catch (const std::exception&) {
        return failure(name);
    }
}

}  // namespace raystep
