// What a render did, counted: every ray traced by kind, every ray-object test, every hit.
// The counters are how a chapter shows that it left out what its scene does not need.
#pragma once

#include <cstdint>

#include "common/shell/report.hpp"

namespace raystep {

struct Counters {
    std::uint64_t primary_rays = 0;
    std::uint64_t shadow_rays = 0;
    std::uint64_t reflection_rays = 0;
    std::uint64_t intersection_tests = 0;
    std::uint64_t hits = 0;

    void add_to(Report& report) const
    {
        report.count("primary_rays", "primary rays", primary_rays);
        report.count("shadow_rays", "shadow rays", shadow_rays);
        report.count("reflection_rays", "reflection rays", reflection_rays);
        report.count("intersection_tests", "intersection tests", intersection_tests);
        report.count("hits", "hits", hits);
    }
};

}  // namespace raystep
