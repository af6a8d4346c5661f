// The most memory this program has held: the peak of its resident set, in MB, for the reports
// of 10_fast and the bench. Read from /proc/self/status (VmHWM, the high-water mark of this
// address space), not from getrusage: on Linux, ru_maxrss survives exec, so a program started
// by a larger one reported the parent's peak (9 MB of work read as 78 MB under a shell that
// held 40 MB, and as 14 MB under Python). Elsewhere, ru_maxrss is what there is.
#pragma once

#include <sys/resource.h>

#include <fstream>
#include <string>

namespace raystep::fast {

inline double peak_rss_mb()
{
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // "VmHWM:  8704 kB"
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

}  // namespace raystep::fast
