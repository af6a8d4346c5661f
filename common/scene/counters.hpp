// What a render did, counted: every ray traced by kind, every ray-object test, every hit.
// The counters are how a chapter shows that it left out what its scene does not need.
// Introduced in chapter 01.
#pragma once

#include <cstdint>


namespace raystep {

struct Counters {
    std::uint64_t primary_rays = 0;
    std::uint64_t shadow_rays = 0;
    std::uint64_t reflection_rays = 0;
    std::uint64_t intersection_tests = 0;
    std::uint64_t hits = 0;

    // Another part's counts (one thread's, one pass's) added to these.
    Counters& operator+=(const Counters& part)
    {
        primary_rays += part.primary_rays;
        shadow_rays += part.shadow_rays;
        reflection_rays += part.reflection_rays;
        intersection_tests += part.intersection_tests;
        hits += part.hits;
        return *this;
    }

    // Into any table with count(key, label, value): the program shell's Report
    // (common/shell/report.hpp), which the tracer does not include.
    template <typename Table>
    void add_to(Table& report) const
    {
        report.count("primary_rays", "primary rays", primary_rays);
        report.count("shadow_rays", "shadow rays", shadow_rays);
        report.count("reflection_rays", "reflection rays", reflection_rays);
        report.count("intersection_tests", "intersection tests", intersection_tests);
        report.count("hits", "hits", hits);
    }
};

}  // namespace raystep
