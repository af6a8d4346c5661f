// run_program (common/shell/program.hpp): each kind of failure becomes one line on stderr, in the
// form "program: error: ...", and its exit code.
#include <doctest/doctest.h>

#include <iostream>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/shell/program.hpp"

using namespace raystep;

namespace {

struct Outcome {
    int code;
    std::string err;
};

template <typename Body>
Outcome run(Body body)
{
    std::ostringstream err;
    std::streambuf* const saved = std::cerr.rdbuf(err.rdbuf());
    const int code = run_program("prog", body);
    std::cerr.rdbuf(saved);
    return {code, err.str()};
}

}  // namespace

TEST_CASE("each failure is one line and its exit code")
{
    const Outcome ok = run([] { return 0; });
    CHECK(ok.code == 0);
    CHECK(ok.err.empty());

    const Outcome usage = run([]() -> int { throw UsageError("--size: bad"); });
    CHECK(usage.code == 2);
    CHECK(usage.err == "prog: error: --size: bad\n");

    const Outcome io = run([]() -> int { throw IoError("cannot write x.png: No space left on device"); });
    CHECK(io.code == 1);
    CHECK(io.err == "prog: error: cannot write x.png: No space left on device\n");

    const Outcome memory = run([]() -> int { throw std::bad_alloc(); });
    CHECK(memory.code == 1);
    CHECK(memory.err == "prog: error: out of memory (try a smaller --size)\n");

    const Outcome bug = run([]() -> int { throw std::logic_error("NaN colour at pixel (3, 4)"); });
    CHECK(bug.code == 3);
    CHECK(bug.err == "prog: internal error (a bug in the program, not in your input): NaN colour at pixel (3, 4)\n");
}
