// The skeleton of every chapter's main(): parse the command line, run, and turn failures into
// one line on stderr and an exit code: 2 for bad input (UsageError, and the tracer's
// SettingError: a render setting it cannot use); 1 for a file that
// cannot be written (IoError), for memory that ran out, or anything else the machine refused;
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

namespace raystep {

// The report (and chapter 03's table, chapter 10's timings) is written to stdout, and a
// write there can fail as any other: a full disk behind `> file`, a closed stdout (`>&-`).
// A pipe whose reader has gone (`| head -1`) ends the program quietly by SIGPIPE, as for any
// Unix tool, unless SIGPIPE is ignored: then the write fails with EPIPE and is reported like
// the others.
inline void check_stdout(const CheckedStdout& out)
{
    std::cout.flush();
    if (out.error() != 0)
        throw IoError(std::string("cannot write the report to stdout: ") + std::strerror(out.error()));
}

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

template <typename Body>
int run_program(const std::string& name, Body&& body)
{
    CheckedStdout out;
    const StdoutSwap swap(&out);
    try {
        const int code = body();
        check_stdout(out);
        return code;
    } catch (const UsageError& e) {
        std::cout.flush();  // what was printed before the failure comes before its line
        std::cerr << name << ": error: " << e.what() << '\n';
        return 2;
    } catch (const SettingError& e) {
        std::cout.flush();
        std::cerr << name << ": error: " << e.what() << '\n';
        return 2;
    } catch (const IoError& e) {
        std::cout.flush();
        std::cerr << name << ": error: " << e.what() << '\n';
        return 1;
    } catch (const std::logic_error& e) {
        std::cout.flush();
        std::cerr << name << ": internal error (a bug in the program, not in your input): "
                  << e.what() << '\n';
        return 3;
    } catch (const std::bad_alloc&) {
        std::cout.flush();
        // A large --size on a small machine: say what ran out, not "std::bad_alloc".
        std::cerr << name << ": error: out of memory (try a smaller --size)\n";
        return 1;
    } catch (const std::exception& e) {
        std::cout.flush();
        std::cerr << name << ": internal error: " << e.what() << '\n';
        return 1;
    }
}

}  // namespace raystep
