// Chapter 03's test rays: one ray and one sphere per case, and the reader for the learners'
// own cases (`03_algebraic_vs_geometric cases FILE`). The reader is strict: a line that is not
// exactly 10 or 11 numbers is an error naming its line, never a silently skipped ray.
#pragma once

#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "common/shell/errors.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

// Inputs are kept in double: the generated cases hold float values (exact in double), the
// learners' cases hold whatever they typed; a float method gets them rounded to float.
struct Case {
    dvec3 origin{0.0};
    dvec3 direction{0.0, 0.0, 1.0};
    dvec3 center{0.0};
    double radius = 1.0;
    double tmin = 0.0;
    int line = 0;  // where it came from in a cases file (0: generated)
};

namespace detail {

// Without `allow_special`, a number must be finite and fit a float (|x| <= 3.4e38): a NaN, an
// infinity or a huge value in a learner's file is far more often a typo than a question.
inline double parse_number(std::string_view word, int line, bool allow_special)
{
    double value = 0.0;
    const char* end = word.data() + word.size();
    // from_chars takes no leading '+'; accept it, people write it.
    const char* begin = word.data() + (word.size() > 1 && word[0] == '+' ? 1 : 0);
    const auto [stop, error] = std::from_chars(begin, end, value);
    // The word is echoed with its control characters as \xNN: the message stays one line.
    if (error == std::errc::result_out_of_range)
        throw UsageError("line " + std::to_string(line) + ": '" + printable(word) +
                         "' is out of range for a double");
    if (error != std::errc() || stop != end)
        throw UsageError("line " + std::to_string(line) + ": '" + printable(word) +
                         "' is not a number");
    if (!allow_special && !(std::fabs(value) <= double(std::numeric_limits<float>::max())))
        throw UsageError("line " + std::to_string(line) + ": '" + printable(word) +
                         "' is not a finite float (NaN, infinity and |x| > 3.4e38 need --special)");
    return value;
}

}  // namespace detail

// Each line: ox oy oz dx dy dz cx cy cz r [tmin]; '#' starts a comment; blank lines are
// skipped. NaN, infinity and values too large for a float are errors unless `allow_special`
// (--special): then they are cases worth trying.
//! region read_cases
inline std::vector<Case> read_cases(std::istream& in, bool allow_special = false)
{
    std::vector<Case> cases;
    std::string text;
    for (int line = 1; std::getline(in, text); ++line) {
        if (const std::size_t hash = text.find('#'); hash != std::string::npos) text.resize(hash);
        std::vector<double> numbers;
        std::string_view rest = text;
        while (true) {
            const std::size_t begin = rest.find_first_not_of(" \t\r");
            if (begin == std::string_view::npos) break;
            rest.remove_prefix(begin);
            const std::size_t end = std::min(rest.find_first_of(" \t\r"), rest.size());
            if (numbers.size() == 11)
                throw UsageError("line " + std::to_string(line) +
                                 ": more than 11 numbers (ox oy oz dx dy dz cx cy cz r [tmin])");
            numbers.push_back(detail::parse_number(rest.substr(0, end), line, allow_special));
            rest.remove_prefix(end);
        }
        if (numbers.empty()) continue;
        if (numbers.size() < 10)
            throw UsageError("line " + std::to_string(line) + ": expected 10 or 11 numbers " +
                             "(ox oy oz dx dy dz cx cy cz r [tmin]), got " +
                             std::to_string(numbers.size()));
        Case c;
        c.origin = dvec3(numbers[0], numbers[1], numbers[2]);
        c.direction = dvec3(numbers[3], numbers[4], numbers[5]);
        c.center = dvec3(numbers[6], numbers[7], numbers[8]);
        c.radius = numbers[9];
        c.tmin = numbers.size() == 11 ? numbers[10] : 0.0;
        c.line = line;
        cases.push_back(c);
    }
    if (in.bad()) throw IoError("read error");
    return cases;
}
//! endregion

// A missing or unreadable file, or one without a single case, is the user's to fix (exit 2).
inline std::vector<Case> read_cases_file(const std::string& path, bool allow_special = false)
{
    std::ifstream in(path);
    if (!in) throw UsageError("cannot read cases file '" + printable(path) + "'");
    std::vector<Case> cases;
    try {
        cases = read_cases(in, allow_special);
    } catch (const UsageError& e) {
        throw UsageError(printable(path) + ": " + e.what());
    } catch (const IoError& e) {
        throw UsageError("cannot read cases file '" + printable(path) + "': " + e.what());
    }
    if (cases.empty()) throw UsageError(printable(path) + ": no cases (each line: ox oy oz dx dy dz cx cy cz r [tmin])");
    return cases;
}

}  // namespace raystep
