// Frame times, kept once for both the screen and the report: the overlay's fps and ms are
// the last second's frames, the report's median and best are all of them.
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

#include "common/shell/report.hpp"

namespace raystep::live {

class FrameClock {
public:
    // A frame that took `ms` and ended at `end_ms` (on any one clock).
    void record(double ms, double end_ms)
    {
        all_.push_back(ms);
        recent_.push_back({ms, end_ms});
        while (!recent_.empty() && recent_.front().end_ms <= end_ms - 1000.0) recent_.pop_front();
    }

    // Over the last second: frames ended, and their mean time.
    double recent_fps() const { return static_cast<double>(recent_.size()); }
    double recent_ms() const
    {
        double sum = 0.0;
        for (const Frame& f : recent_) sum += f.ms;
        return recent_.empty() ? 0.0 : sum / static_cast<double>(recent_.size());
    }

    Timing timing() const { return summarize(all_); }
    const std::vector<double>& times() const { return all_; }

private:
    struct Frame {
        double ms, end_ms;
    };
    std::vector<double> all_;
    std::deque<Frame> recent_;
};

}  // namespace raystep::live
