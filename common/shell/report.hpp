// The report every chapter prints: an aligned table of labelled figures on stdout, and the
// same figures as one flat JSON object for --json PATH.
//
// Convention: a value printed with a leading "~" is a measured time (or a ratio of times):
// it changes from run to run. Every other figure is deterministic for a given command.
// The times come from the stopwatch at the end of this file.
// Introduced in chapter 01.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "common/shell/errors.hpp"

namespace raystep {

class Report {
public:
    explicit Report(const std::string& chapter) { json_.push_back({"chapter", quote(chapter)}); }

    // A heading line, e.g. what the program drew.
    void heading(std::string text) { rows_.push_back({std::move(text), "", true}); }

    void text(const std::string& key, std::string label, const std::string& value)
    {
        add(key, std::move(label), value, quote(value));
    }

    void count(const std::string& key, std::string label, std::uint64_t value)
    {
        add(key, std::move(label), grouped(value), std::to_string(value));
    }

    // A deterministic number with a unit, printed with `digits` significant digits.
    void number(const std::string& key, std::string label, double value,
                const std::string& unit = "", int digits = 4)
    {
        add(key, std::move(label), format(value, digits) + suffix(unit), json_number(value));
    }

    // A measured time or ratio of times: printed with "~", stored as a plain number.
    void measured(const std::string& key, std::string label, double value,
                  const std::string& unit, int digits = 3)
    {
        add(key, std::move(label), "~ " + format(value, digits) + suffix(unit),
            json_number(value));
    }

    // A JSON-only figure (no line in the table), e.g. a value the table shows merged.
    void json_only(const std::string& key, double value) { json_.push_back({key, json_number(value)}); }

    // The table; text from the user in it (a path with an escape code or a newline) is
    // printed as \xNN, as in a message.
    void print(std::ostream& out) const
    {
        std::size_t width = 0;
        for (const Row& row : rows_)
            if (!row.is_heading) width = std::max(width, row.label.size());
        for (const Row& row : rows_)
            out << (row.is_heading ? "" : "  " + row.label + std::string(width + 2 - row.label.size(), ' '))
                << printable(row.is_heading ? row.label : row.value, std::string::npos) << '\n';
    }

    std::string json() const
    {
        std::string s = "{\n";
        for (std::size_t i = 0; i < json_.size(); ++i) {
            s += "  " + quote(json_[i].first) + ": " + json_[i].second;
            s += i + 1 < json_.size() ? ",\n" : "\n";
        }
        return s + "}\n";
    }

    static std::string format(double value, int digits)
    {
        if (std::isnan(value)) return "nan";
        if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
        return buffer;
    }

    // 307200 -> "307,200": easier to read at a glance.
    static std::string grouped(std::uint64_t value)
    {
        std::string digits = std::to_string(value);
        std::string out;
        for (std::size_t i = 0; i < digits.size(); ++i) {
            if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
            out += digits[i];
        }
        return out;
    }

private:
    struct Row {
        std::string label;
        std::string value;
        bool is_heading = false;
    };

    void add(const std::string& key, std::string label, std::string value, std::string json)
    {
        rows_.push_back({std::move(label), std::move(value), false});
        if (!key.empty()) json_.push_back({key, std::move(json)});
    }

    static std::string suffix(const std::string& unit) { return unit.empty() ? "" : " " + unit; }

    static std::string json_number(double value)
    {
        if (!std::isfinite(value)) return "null";  // JSON has no NaN or infinity
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, "%.9g", value);
        return buffer;
    }

    // A JSON string. JSON text is UTF-8 (RFC 8259, section 8.1) and has no way to carry a raw
    // byte, so a byte that is not UTF-8 (a path such as $'\xff.png') is written as the four
    // characters \xff, the spelling the error messages use; control characters are \u escapes.
    static std::string quote(const std::string& text)
    {
        std::string s = "\"";
        for (std::size_t i = 0, length = 0; i < text.size(); i += std::max<std::size_t>(length, 1)) {
            const auto byte = static_cast<unsigned char>(text[i]);
            length = utf8_length(text, i);
            char escaped[8] = {};
            if (length == 0) std::snprintf(escaped, sizeof escaped, "\\\\x%02x", byte);
            else if (byte == '"' || byte == '\\') std::snprintf(escaped, sizeof escaped, "\\%c", byte);
            else if (byte < 0x20 || byte == 0x7f) std::snprintf(escaped, sizeof escaped, "\\u%04x", byte);
            s += escaped[0] != '\0' ? std::string(escaped) : text.substr(i, length);
        }
        return s + "\"";
    }

    std::vector<Row> rows_;
    std::vector<std::pair<std::string, std::string>> json_;  // key, and the value as JSON text
};

// Timing: a stopwatch, and the median of repeated runs (robust to the odd slow run on a
// shared, noisy machine; the minimum is reported beside it as the best case).

class Stopwatch {
public:
    Stopwatch() : start_(Clock::now()) {}
    double elapsed_ms() const
    {
        return std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
    }

private:
    using Clock = std::chrono::steady_clock;
    Clock::time_point start_;
};

inline double median(std::vector<double> values)
{
    if (values.empty()) return 0.0;
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    if (values.size() % 2 == 1) return *middle;
    const double upper = *middle;
    const double lower = *std::max_element(values.begin(), middle);
    return (lower + upper) / 2.0;
}

struct Timing {
    double median_ms = 0.0;
    double min_ms = 0.0;
    int runs = 0;
};

inline Timing summarize(const std::vector<double>& times_ms)
{
    const double best = times_ms.empty() ? 0.0 : *std::min_element(times_ms.begin(), times_ms.end());
    return {median(times_ms), best, static_cast<int>(times_ms.size())};
}

// Runs `work` `runs` times and times each run.
template <typename Work>
Timing time_runs(int runs, Work&& work)
{
    std::vector<double> times;
    times.reserve(static_cast<std::size_t>(runs));
    for (int i = 0; i < runs; ++i) {
        Stopwatch watch;
        work();
        times.push_back(watch.elapsed_ms());
    }
    return summarize(times);
}

}  // namespace raystep
