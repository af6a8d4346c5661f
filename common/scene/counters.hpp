// What a render did, counted: every ray traced by kind, every ray-object test, every hit; from
// chapter 07 on the rays of each depth, from chapter 09 on what glass did, and in chapter 10
// the lanes its packets hand to the scalar glass code. The counters are how a chapter shows
// that it left out what its scene does not need: a scene without mirrors counts no reflection
// ray, one without glass no Fresnel term. One tally for every chapter, added up over threads
// and passes.
// Introduced in chapter 01.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace raystep {

// The deepest any chapter traces (07's and 09's --max-depth): the counts by depth have a slot
// for every depth up to it.
inline constexpr int kMaxDepthLimit = 16;

// Rays at each depth: [0] the primary rays, [d] the rays of the d-th bounce.
using DepthCounts = std::array<std::uint64_t, kMaxDepthLimit + 1>;

struct Counters {
    std::uint64_t primary_rays = 0;
    std::uint64_t shadow_rays = 0;
    std::uint64_t reflection_rays = 0;
    std::uint64_t intersection_tests = 0;
    std::uint64_t hits = 0;
    DepthCounts per_depth{};                       // every ray traced, by depth (chapter 07)
    std::uint64_t fresnel_terms = 0;               // transparent surfaces shaded (chapter 09)
    std::uint64_t total_internal_reflections = 0;  // ... of them past the critical angle
    DepthCounts refraction_rays{};                 // [d]: transmitted rays of depth d
    std::uint64_t glass_lanes = 0;         // packet lanes finished by the scalar glass code (10)
    std::uint64_t glass_shadow_lanes = 0;  // ... whose direct light was worked out again

    // Another part's counts (one thread's, one pass's) added to these.
    Counters& operator+=(const Counters& part)
    {
        primary_rays += part.primary_rays;
        shadow_rays += part.shadow_rays;
        reflection_rays += part.reflection_rays;
        intersection_tests += part.intersection_tests;
        hits += part.hits;
        for (std::size_t d = 0; d < per_depth.size(); ++d) {
            per_depth[d] += part.per_depth[d];
            refraction_rays[d] += part.refraction_rays[d];
        }
        fresnel_terms += part.fresnel_terms;
        total_internal_reflections += part.total_internal_reflections;
        glass_lanes += part.glass_lanes;
        glass_shadow_lanes += part.glass_shadow_lanes;
        return *this;
    }

    // Refraction rays of every depth.
    std::uint64_t refraction_rays_total() const
    {
        std::uint64_t n = 0;
        for (std::uint64_t r : refraction_rays) n += r;
        return n;
    }

    // The five every chapter reports, into any table with count(key, label, value): the
    // program shell's Report (common/shell/report.hpp), which the tracer does not include.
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
