// libFuzzer target: chapter 03's reader of the learners' cases files
// (read_cases in chapters/03_algebraic_vs_geometric/cases_lab.hpp).
// Bytes -> the first byte picks allow_special (--special), the rest is the file's text.
// Properties: read_cases returns or throws UsageError, nothing else; a message is one
// non-empty line without control characters that starts "line N: " with N a line of the
// input; without allow_special every value returned is finite and fits a float; the cases
// come back in the order of their lines, each line within the input.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "chapters/03_algebraic_vs_geometric/cases_lab.hpp"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail)
{
    std::cerr << "fuzz_cases: " << what << ": " << detail << "\n";
    std::abort();
}

// How many inputs ended each way, printed at exit (docs/robustness.md quotes it): to show
// that the fuzzer gets past the first error to files with cases in them.
struct Tally {
    unsigned long long inputs = 0, refused = 0, no_cases = 0, with_cases = 0, cases = 0, special = 0;
} tally;

const bool print_tally_at_exit = [] {
    std::atexit([] {
        std::fprintf(stderr,
                     "tally: inputs %llu, refused with a line named %llu, read without a case %llu, "
                     "read with cases %llu (cases %llu, of them with --special %llu)\n",
                     tally.inputs, tally.refused, tally.no_cases, tally.with_cases, tally.cases,
                     tally.special);
    });
    return true;
}();

bool fits_a_float(double x)
{
    return std::isfinite(x) && std::fabs(x) <= double(std::numeric_limits<float>::max()) &&
           std::isfinite(static_cast<float>(x));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0) return 0;
    ++tally.inputs;
    const bool allow_special = (data[0] & 1) != 0;
    const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
    // The lines std::getline reads: one per '\n', and one more for text after the last.
    long lines = 0;
    for (const char c : text) lines += c == '\n';
    if (!text.empty() && text.back() != '\n') ++lines;

    std::istringstream in(text);
    std::vector<raystep::Case> cases;
    try {
        cases = raystep::read_cases(in, allow_special);
    } catch (const raystep::UsageError& e) {
        const std::string message = e.what();
        if (message.empty()) fail("empty message", "");
        for (const char c : message) {
            const auto byte = static_cast<unsigned char>(c);
            if (byte < 0x20 || byte == 0x7f) fail("control character in the message", message);
        }
        if (message.rfind("line ", 0) != 0) fail("message does not name a line", message);
        std::size_t digits = 5;
        while (digits < message.size() && message[digits] >= '0' && message[digits] <= '9') ++digits;
        if (digits == 5 || digits > 15 || message.compare(digits, 2, ": ") != 0)
            fail("message does not start 'line N: '", message);
        const long n = std::stol(message.substr(5, digits - 5));
        if (n < 1 || n > lines)
            fail("message names a line outside the input", message + " (lines: " + std::to_string(lines) + ")");
        ++tally.refused;
        return 0;
    }
    // Anything else thrown (IoError included: a string cannot fail to be read) escapes, and
    // libFuzzer reports it as a crash.
    ++(cases.empty() ? tally.no_cases : tally.with_cases);
    tally.cases += cases.size();
    if (allow_special) tally.special += cases.size();
    int previous = 0;
    for (const raystep::Case& c : cases) {
        if (c.line <= previous || c.line > lines)
            fail("case lines not increasing within the input", std::to_string(c.line));
        previous = c.line;
        if (allow_special) continue;
        const double values[] = {c.origin.x, c.origin.y, c.origin.z, c.direction.x, c.direction.y,
                                 c.direction.z, c.centre.x,  c.centre.y, c.centre.z,  c.radius,
                                 c.tmin};
        for (const double v : values)
            if (!fits_a_float(v)) fail("a value that is not a finite float", "line " + std::to_string(c.line));
    }
    return 0;
}
