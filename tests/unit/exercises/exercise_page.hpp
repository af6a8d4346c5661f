// The exercises of a page, as the page states them: the tests of the test_exercises_*.cpp beside
// this file work an exercise out with the tracer's own code and check both the answer and that
// the page states that answer, so neither can drift from the other.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace raystep::exercises {

// The text of exercise `n` (1, 2, ...) of `page` (a path from the repository's root): the
// n-th numbered item of its "## Exercises" section, its lines joined by single spaces.
inline std::string exercise(const std::string& page, int n)
{
    std::ifstream in(std::string(RAYSTEP_SOURCE_DIR) + "/" + page);
    if (!in) throw std::runtime_error("cannot read " + page);
    bool inside = false;
    int item = 0;
    std::string text;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("## ", 0) == 0) {
            if (inside) break;
            inside = line == "## Exercises";
            continue;
        }
        if (!inside) continue;
        const std::string number = std::to_string(item + 1) + ". ";
        if (line.rfind(number, 0) == 0) {
            if (item == n) break;
            ++item;
            line = line.substr(number.size());
        }
        if (item != n) continue;
        const auto begin = line.find_first_not_of(' ');
        if (begin != std::string::npos) text += line.substr(begin) + " ";
    }
    if (text.empty()) throw std::runtime_error(page + " has no exercise " + std::to_string(n));
    return text;
}

// Whether exercise n of the page states `figure`.
inline bool states(const std::string& page, int n, const std::string& figure)
{
    return exercise(page, n).find(figure) != std::string::npos;
}

// A count as the reports print it: 1843200 -> "1,843,200".
inline std::string with_commas(unsigned long long n)
{
    std::string digits = std::to_string(n), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

// A value to `decimals` places: 50.39 -> "50.4".
inline std::string fixed(double v, int decimals)
{
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(decimals);
    s << v;
    return s.str();
}

}  // namespace raystep::exercises
