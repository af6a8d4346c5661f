// The glass scene's line under the bench's table: each Embree row's image and rays against
// chapter 09's, on stdout and in the JSON.
#pragma once

#include <cstdint>
#include <iostream>
#include <sstream>
#include <vector>

#include "chapters/10_fast/bench/rows.hpp"
#include "common/shell/report.hpp"

namespace raystep::bench {

// The glass scene's line under the table: each Embree row's image against chapter 09's, and its
// rays (primary, shadow, reflection, refraction) against chapter 09's count. Its array in the
// JSON.
inline void print_against_chapter09(const SceneBench& b, std::ostringstream& json)
{
    const Entry* scalar = b.entry("scalar", 1);
    if (!scalar) return;
    auto rays = [](const Counters& c) {
        return std::vector<std::uint64_t>{c.primary_rays, c.shadow_rays, c.reflection_rays, c.refraction_rays_total()};
    };
    const std::vector<std::uint64_t> theirs = rays(scalar->counters);
    std::cout << "  Embree against chapter 09's image and rays:";
    json << ",\n     \"embree_against_chapter09\": [";
    bool first = true;
    for (const auto& e : b.entries) {
        if (e->family != "embree1" && e->family != "embree16") continue;
        const std::vector<std::uint64_t> ours = rays(e->counters);
        std::cout << (first ? " " : "; ") << (e->family == "embree1" ? "rtc1/" : "rtc16/") << e->threads << "t "
                  << e->against_scalar.differing << " px differ";
        if (e->against_scalar.differing) std::cout << " (by up to " << e->against_scalar.largest << ")";
        if (ours == theirs) std::cout << ", rays the same";
        static const char* kinds[] = {"primary", "shadow", "reflection", "refraction"};
        for (std::size_t k = 0; k < ours.size(); ++k)
            if (ours[k] != theirs[k])
                std::cout << ", " << kinds[k] << " " << Report::grouped(ours[k]) << " (09: "
                          << Report::grouped(theirs[k]) << ")";
        json << (first ? "" : ", ") << "{\"family\": \"" << e->family << "\", \"threads\": " << e->threads
             << ", \"pixels_differing\": " << e->against_scalar.differing
             << ", \"largest_difference\": " << e->against_scalar.largest
             << ", \"same_rays\": " << (ours == theirs ? "true" : "false") << "}";
        first = false;
    }
    std::cout << "\n";
    json << "]";
}

}  // namespace raystep::bench
