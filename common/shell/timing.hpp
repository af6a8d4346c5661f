// Timing: a stopwatch, and the median of repeated runs (robust to the odd slow run on a
// shared, noisy machine; the minimum is reported beside it as the best case).
// Introduced in chapter 01.
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace raystep {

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
