// The bench table's text: a comma-separated list split, numbers to a fixed number of
// decimals (timings with "~" before them, as every chapter marks them) and columns padded.
#pragma once

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace raystep::bench {

inline std::vector<std::string> split(const std::string& list)
{
    std::vector<std::string> out;
    std::stringstream ss(list);
    for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
    return out;
}

inline std::string fixed(double v, int decimals)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
    return buffer;
}

// A timing as printed: "~" before it. (Appended, not "~" + fixed(...): g++ 12 warns wrongly
// about an overlapping copy when that concatenation is inlined here.)
inline std::string approx(double v, int decimals)
{
    std::string s(1, '~');
    return s.append(fixed(v, decimals));
}

inline std::string pad(const std::string& s, std::size_t width, bool left = false)
{
    if (s.size() >= width) return s;
    return left ? s + std::string(width - s.size(), ' ') : std::string(width - s.size(), ' ') + s;
}

}  // namespace raystep::bench
