// The reader of the learners' own cases (`03_algebraic_vs_geometric cases FILE`, one case of
// cases.hpp a line). It is strict: a line that is not exactly 10 or 11 numbers is an error
// naming its line, never a silently skipped ray.
#pragma once

#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <ios>
#include <limits>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

#include "chapters/03_algebraic_vs_geometric/cases.hpp"
#include "common/shell/errors.hpp"
#include "common/shell/progress.hpp"

namespace raystep {

namespace detail {

// The most characters of a line's numbers (its comment aside) the reader takes: eleven numbers
// need far fewer, and a runaway line (a binary file, a missing newline) is not held whole.
inline constexpr std::size_t kMaxLineLength = 4096;

// A word of the input as an error message shows it: control characters as \xNN, so the
// message stays one line, and cut to 40 characters.
inline std::string echo(std::string_view word)
{
    constexpr std::size_t kShown = 40;
    return word.size() <= kShown ? printable(word) : printable(word.substr(0, kShown)) + "...";
}

// Without `allow_special`, a number must be finite and fit a float (|x| <= 3.4e38): a NaN, an
// infinity or a huge value in a learner's file is far more often a typo than a question.
inline double parse_number(std::string_view word, int line, bool allow_special)
{
    double value = 0.0;
    const char* end = word.data() + word.size();
    // from_chars takes no leading '+'; accept it, people write it.
    const char* begin = word.data() + (word.size() > 1 && word[0] == '+' ? 1 : 0);
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (error == std::errc::result_out_of_range)
        throw UsageError("line " + std::to_string(line) + ": '" + echo(word) +
                         "' is out of range for a double");
    if (error != std::errc() || stop != end)
        throw UsageError("line " + std::to_string(line) + ": '" + echo(word) + "' is not a number");
    if (!allow_special && !(std::fabs(value) <= double(std::numeric_limits<float>::max())))
        throw UsageError("line " + std::to_string(line) + ": '" + echo(word) +
                         "' is not a finite float (NaN, infinity and |x| > 3.4e38 need --special)");
    return value;
}

// Reads one line into `text` without its comment ('#' to the end of the line is skipped, not
// stored). Returns the characters consumed, 0 at the end of the input.
inline std::size_t read_line(std::istream& in, std::string& text, int line)
{
    text.clear();
    std::streambuf& buffer = *in.rdbuf();
    std::size_t consumed = 0;
    bool comment = false;
    // The file buffer throws on a read error (a folder, a failing disk): that is the caller's
    // "read error", as when istream's own getline catches it.
    const auto next = [&buffer, &in] {
        try {
            return buffer.sbumpc();
        } catch (const std::ios_base::failure&) {
            in.setstate(std::ios::badbit);
            return std::char_traits<char>::eof();
        }
    };
    for (int c; (c = next()) != std::char_traits<char>::eof();) {
        ++consumed;
        if (c == '\n') return consumed;
        if (c == '#') comment = true;
        if (comment) continue;
        if (text.size() == kMaxLineLength)
            throw UsageError("line " + std::to_string(line) + ": longer than " +
                             std::to_string(kMaxLineLength) + " characters ('" + echo(text) + "')");
        text += static_cast<char>(c);
    }
    if (consumed == 0) in.setstate(std::ios::eofbit);
    return consumed;
}

}  // namespace detail

// Each line: ox oy oz dx dy dz cx cy cz r [tmin]; '#' starts a comment; blank lines are
// skipped. NaN, infinity and values too large for a float are errors unless `allow_special`
// (--special): then they are cases worth trying. A byte-order mark at the start is skipped.
// `progress`, if given, advances by the characters read.
//! region read_cases
inline std::vector<Case> read_cases(std::istream& in, bool allow_special = false,
                                    Progress* progress = nullptr)
{
    std::vector<Case> cases;
    std::string text;
    for (int line = 1;; ++line) {
        const std::size_t consumed = detail::read_line(in, text, line);
        if (consumed == 0) break;
        if (progress) progress->advance(consumed);
        if (line == 1 && text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8's BOM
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
        c.centre = dvec3(numbers[6], numbers[7], numbers[8]);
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
inline std::vector<Case> read_cases_file(const std::string& path, bool allow_special = false,
                                         Progress* progress = nullptr)
{
    std::ifstream in(path);
    if (!in) throw UsageError("cannot read cases file '" + printable(path) + "'");
    std::vector<Case> cases;
    try {
        cases = read_cases(in, allow_special, progress);
    } catch (const UsageError& e) {
        throw UsageError(printable(path) + ": " + e.what());
    } catch (const IoError& e) {
        throw UsageError("cannot read cases file '" + printable(path) + "': " + e.what());
    }
    if (cases.empty()) throw UsageError(printable(path) + ": no cases (each line: ox oy oz dx dy dz cx cy cz r [tmin])");
    return cases;
}

}  // namespace raystep
