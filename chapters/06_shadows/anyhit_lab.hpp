// Chapter 06's first measurement: the shadow rays of one frame, answered by any-hit (the
// renderer's occluded()) and by closest-hit, in this chapter's scene and under a canopy of
// spheres; and how far those rays start from their surfaces. The rays are made by the
// renderer's own shadow_ray_toward(), so the comparison measures the renderer's rays.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "chapters/06_shadows/shadows.hpp"
#include "common/shell/report.hpp"

namespace raystep {

// Calls f(surface) for the surface every primary ray of the frame hits, in pixel order.
template <typename F>
void for_each_primary_surface(const Scene& scene, const Camera& camera, const DirectionTable& table,
                              F&& f)
{
    Counters ignored;
    for (int y = 0; y < camera.height; ++y) {
        for (int x = 0; x < camera.width; ++x) {
            const Ray ray{camera.eye, table.at(x, y)};
            const std::optional<Hit> hit = closest_hit(ray, scene, ignored);
            if (hit) f(surface_at(scene, ray, *hit));
        }
    }
}

// The shadow rays the renderer traces for this camera, in order.
inline std::vector<ShadowRay> frame_shadow_rays(const Scene& scene, const Camera& camera,
                                                const DirectionTable& table)
{
    std::vector<ShadowRay> rays;
    for_each_primary_surface(scene, camera, table, [&](const Surface& s) {
        const vec3 origin = shadow_origin(s);
        for (const PointLight& l : scene.lights)
            if (ShadowRay shadow; shadow_ray_toward(s, origin, l, shadow)) rays.push_back(shadow);
    });
    return rays;
}

// A scene where shadow rays are often blocked and have many objects to test: chapter 05's
// ground and lights under a canopy of 120 spheres in a grid, 12 across and 10 deep.
inline Scene canopy_scene(const Scene& base)
{
    Scene scene;
    scene.background = base.background;
    scene.lights = base.lights;
    const Material m = base.objects.front().material;  // the base's first sphere's
    for (int row = 0; row < 10; ++row)
        for (int col = 0; col < 12; ++col)
            scene.add(Sphere{{-660.0f + 120.0f * float(col), -60.0f, 120.0f * float(row)}, 45.0f}, m);
    // The base's ground after the spheres, as the base has it after its own.
    for (const Object& o : base.objects)
        if (std::holds_alternative<Plane>(o.shape)) scene.objects.push_back(o);
    return scene;
}

// How far the shadow rays of one frame start from their hit points: the smallest and largest
// offset d = dot(|n|, error) (offset_ray_origin, common/shading/surface.hpp), over every hit of a primary ray.
struct OffsetRange {
    float smallest = INFINITY;
    float largest = 0.0f;
};

inline OffsetRange frame_offsets(const Scene& scene, const Camera& camera, const DirectionTable& table)
{
    OffsetRange range;
    for_each_primary_surface(scene, camera, table, [&](const Surface& s) {
        const float d = glm::dot(glm::abs(s.normal), s.error);
        range.smallest = std::min(range.smallest, d);
        range.largest = std::max(range.largest, d);
    });
    return range;
}

//! region blocked_closest
// The shadow query asked the slow way: find the closest hit, then compare it with the light.
inline bool blocked_by_closest_hit(const ShadowRay& q, const Scene& scene, Counters& counters)
{
    const std::optional<Hit> hit = closest_hit(q.ray, scene, counters);
    return hit && hit->t < q.distance;
}
//! endregion

inline constexpr int kQueryRuns = 11;  // odd: a true median

// Each way of answering in a function of its own, kept out of line, so that the compiler
// makes its inlining choices for each loop alone (inlined into one big function, g++ stopped
// inlining the sphere test in one of them, and the comparison measured that instead).
[[gnu::noinline]] inline std::uint64_t blocked_any_hit(const std::vector<ShadowRay>& queries,
                                                const Scene& scene, Counters& counters)
{
    std::uint64_t blocked = 0;
    for (const ShadowRay& q : queries) blocked += occluded(q.ray, q.distance, scene, counters);
    return blocked;
}

[[gnu::noinline]] inline std::uint64_t blocked_closest_hit(const std::vector<ShadowRay>& queries,
                                                    const Scene& scene, Counters& counters)
{
    std::uint64_t blocked = 0;
    for (const ShadowRay& q : queries) blocked += blocked_by_closest_hit(q, scene, counters);
    return blocked;
}

// The shadow rays of one frame of `scene`, answered by any-hit and by closest-hit.
inline void compare_shadow_queries(Report& report, const std::string& key, const std::string& what,
                            const Scene& scene, const Camera& camera, const DirectionTable& table)
{
    const std::vector<ShadowRay> queries = frame_shadow_rays(scene, camera, table);
    Counters any, closest;
    std::uint64_t blocked_any = 0, blocked_closest = 0;
    // Interleaved, so that a slow spell of a shared machine falls on both alike.
    std::vector<double> any_ms, closest_ms;
    for (int pass = 0; pass < kQueryRuns; ++pass) {
        any = Counters{};
        closest = Counters{};
        Stopwatch any_watch;
        blocked_any = blocked_any_hit(queries, scene, any);
        any_ms.push_back(any_watch.elapsed_ms());
        Stopwatch closest_watch;
        blocked_closest = blocked_closest_hit(queries, scene, closest);
        closest_ms.push_back(closest_watch.elapsed_ms());
    }
    const Timing any_time = summarize(any_ms);
    const Timing closest_time = summarize(closest_ms);
    if (blocked_any != blocked_closest) throw std::logic_error("any-hit and closest-hit disagree");
    report.heading("shadow rays of one frame, " + what + ": any-hit against closest-hit");
    report.count(key + "shadow_queries", "shadow rays", queries.size());
    report.count(key + "blocked", "blocked (both agree)", blocked_any);
    report.count(key + "any_hit_tests", "any-hit: intersection tests", any.intersection_tests);
    report.count(key + "closest_hit_tests", "closest-hit: intersection tests",
                 closest.intersection_tests);
    report.measured(key + "any_hit_ms", "any-hit: time, median", any_time.median_ms, "ms");
    report.measured(key + "closest_hit_ms", "closest-hit: time, median", closest_time.median_ms, "ms");
    report.measured(key + "closest_over_any", "closest-hit / any-hit time",
                    closest_time.median_ms / std::max(any_time.median_ms, 1e-9), "x");
}

}  // namespace raystep
