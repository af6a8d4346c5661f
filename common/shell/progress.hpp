// A progress line on stderr for long work: "02_closest_hit: frame 3 of 10 (30%), 2.1 s so
// far, about 4.9 s left", or with a phase, "03_algebraic_vs_geometric: timing: family 3 of
// 13 (23%), ...". Only when stderr is a terminal and --quiet is off (a pipe or a log gets
// nothing), and only once the work has taken over a second: short runs stay silent.
// The line is rewritten in place (\r) and erased when the work ends, fails (the destructor
// runs before common/shell/program.hpp prints the error, so the message starts on a clean
// line) or is interrupted (common/shell/program.hpp). advance() may be called from
// several threads; phase() from one. The tests that run a program under a terminal shorten
// the second with RAYSTEP_PROGRESS_AFTER_MS (progress_delay_ms), so that the line shows on
// any machine, however fast.
// Introduced in chapter 01.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <ostream>
#include <string>

#include "common/shell/program.hpp"
#include "common/shell/report.hpp"

namespace raystep {

// How long work runs before its line first shows: a second, or the whole number of
// milliseconds (0 to 60000) in RAYSTEP_PROGRESS_AFTER_MS. A test of the line on a terminal
// must see it whatever the machine's speed, and machines differ several times over; anything
// else in the variable is not a delay, and the second stands.
inline double progress_delay_ms(const char* setting)
{
    if (setting == nullptr || std::isdigit(static_cast<unsigned char>(*setting)) == 0) return 1000.0;
    char* end = nullptr;
    const long ms = std::strtol(setting, &end, 10);  // a number too large for a long: LONG_MAX
    return *end == '\0' && ms <= 60000 ? static_cast<double>(ms) : 1000.0;
}

class Progress {
public:
    // `what` names one unit of work ("frame", "row"); `total` is how many there are.
    Progress(std::string label, std::string what, std::uint64_t total, bool quiet)
        : Progress(std::move(label), std::move(what), total,
                   !quiet && ::isatty(STDERR_FILENO) ? &std::cerr : nullptr,
                   progress_delay_ms(std::getenv("RAYSTEP_PROGRESS_AFTER_MS")))
    {
    }

    // For tests: write to `out` (nullptr: nowhere) once `delay_ms` have passed.
    Progress(std::string label, std::string what, std::uint64_t total, std::ostream* out,
             double delay_ms = 1000.0)
        : label_(std::move(label)), what_(std::move(what)), total_(total), out_(out),
          delay_ms_(delay_ms)
    {
    }

    // A phase of several: from now on the line says "TEXT: UNIT k of TOTAL", counted from 0
    // and timed from here. The line stays on screen until the next print.
    void phase(std::string text, std::string unit, std::uint64_t total)
    {
        const std::lock_guard lock(mutex_);
        phase_ = std::move(text);
        what_ = std::move(unit);
        total_ = total;
        done_ = 0;
        phase_watch_ = Stopwatch();
        next_print_ms_ = 0.0;
    }

    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;
    ~Progress() { clear(); }

    void advance(std::uint64_t units = 1)
    {
        const std::uint64_t done = done_.fetch_add(units) + units;
        if (out_ == nullptr) return;
        const double elapsed = watch_.elapsed_ms();
        if (elapsed < delay_ms_ || elapsed < next_print_ms_.load()) return;
        const std::unique_lock lock(mutex_, std::try_to_lock);
        if (!lock.owns_lock()) return;  // another thread is printing: skip, never wait
        next_print_ms_ = elapsed + 200.0;  // five updates a second at most
        print(done, phase_watch_.elapsed_ms());
    }

    // Erases the line, if one was printed (also done by the destructor).
    void clear()
    {
        const std::lock_guard lock(mutex_);
        if (out_ == nullptr || width_ == 0) return;
        *out_ << erase_text() << std::flush;
        width_ = 0;
        interrupt::set_erase_text("");
    }

    // The line for `done` units after `elapsed_ms` (what advance() prints after a "\r").
    std::string line(std::uint64_t done, double elapsed_ms) const
    {
        done = std::min(done, total_);
        const double fraction = total_ == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total_);
        char text[320];
        std::snprintf(text, sizeof text, "%s%s%s: %s %llu of %llu (%.0f%%), %.1f s so far, ", label_.c_str(),
                      phase_.empty() ? "" : ": ", phase_.c_str(), what_.c_str(), static_cast<unsigned long long>(done),
                      static_cast<unsigned long long>(total_), 100.0 * fraction, elapsed_ms / 1000.0);
        const std::string so_far = text;
        if (done == 0) return so_far + "time left unknown";
        std::snprintf(text, sizeof text, "about %.1f s left", elapsed_ms / 1000.0 * (1.0 - fraction) / fraction);
        return so_far + text;
    }

private:
    void print(std::uint64_t done, double elapsed_ms)
    {
        std::string s = line(done, elapsed_ms);
        const std::size_t length = s.size();
        if (length < width_) s += std::string(width_ - length, ' ');  // cover a longer line
        if (length > width_) {
            width_ = length;
            interrupt::set_erase_text(erase_text());  // what a signal writes to erase it
        }
        *out_ << '\r' << s << std::flush;
    }

    std::string erase_text() const { return '\r' + std::string(width_, ' ') + '\r'; }

    std::string label_;
    std::string phase_;  // empty: none
    std::string what_;
    std::uint64_t total_;
    std::ostream* out_;
    double delay_ms_;
    Stopwatch watch_;        // since the start: the delay before the first line
    Stopwatch phase_watch_;  // since the phase began: the time so far and left
    std::atomic<std::uint64_t> done_{0};
    std::atomic<double> next_print_ms_{0.0};
    std::mutex mutex_;
    std::size_t width_ = 0;  // the longest line printed so far; 0: nothing on screen
};

}  // namespace raystep
