// The closest hit in a scene of spheres and planes: every object is tested, the nearest hit
// beyond tmin wins (chapter 02's loop, now over two kinds of shape). Spheres use the robust
// intersection of chapter 03.
// Introduced in chapter 04.
#pragma once

#include <optional>

#include "common/scene/counters.hpp"
#include "common/scene/hit.hpp"
#include "common/shapes/plane_intersect.hpp"
#include "common/maths/ray.hpp"
#include "common/scene/scene.hpp"
#include "common/shapes/sphere_miss.hpp"
#include "common/shapes/sphere_robust.hpp"

namespace raystep {

//! region closest_hit
inline std::optional<Hit> closest_hit(const Ray& ray, const Scene& scene, Counters& counters,
                                      float tmin = 0.0f)
{
    // The best hit so far as two plain numbers (object -1: none), made an optional once at the
    // end: GCC keeps an optional's flag in memory, and each read of it after a write stalled
    // the loop (chapter 07's page measures it).
    float closest_t = 0.0f;
    int closest = -1;
    int object = 0;
    const float a = glm::dot(ray.direction, ray.direction);
    for (const Sphere& s : scene.spheres) {
        if (tmin >= 0.0f && surely_misses(ray.origin, ray.direction, a, s.centre, s.radius)) {
            ++object;
            continue;
        }
        const std::optional<float> t =
            intersect_robust(ray.origin, ray.direction, s.centre, s.radius, tmin);
        if (t && (closest < 0 || *t < closest_t)) {
            closest_t = *t;
            closest = object;
        }
        ++object;
    }
    for (const Plane& p : scene.planes) {
        const std::optional<float> t =
            intersect_plane(ray.origin, ray.direction, p.point, p.normal, tmin);
        if (t && (closest < 0 || *t < closest_t)) {
            closest_t = *t;
            closest = object;
        }
        ++object;
    }
    counters.intersection_tests += static_cast<std::uint64_t>(object);
    if (closest < 0) return std::nullopt;
    ++counters.hits;
    return Hit{closest_t, closest};
}
//! endregion

}  // namespace raystep
