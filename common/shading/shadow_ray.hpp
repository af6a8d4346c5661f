// The shadow query: is anything between a point and a light? Any blocker answers it, so the
// loop stops at the first hit closer than the light, where the closest-hit loop would test
// every object and keep the nearest (docs/06-shadows.md measures the difference).
// Introduced in chapter 06.
#pragma once

#include "common/scene/counters.hpp"
#include "common/shapes/plane_intersect.hpp"
#include "common/maths/ray.hpp"
#include "common/scene/scene.hpp"
#include "common/shapes/sphere_miss.hpp"
#include "common/shapes/sphere_robust.hpp"

namespace raystep {

//! region occluded
inline bool occluded(const Ray& ray, float distance, const Scene& scene, Counters& counters)
{
    // Tests are counted in a local and added once: an increment in memory per test would chain
    // every iteration to the last one.
    std::uint64_t tests = 0;
    bool blocked = false;
    const float a = glm::dot(ray.direction, ray.direction);
    for (const Sphere& s : scene.spheres) {
        ++tests;
        if (surely_misses(ray.origin, ray.direction, a, s.centre, s.radius)) continue;
        const std::optional<float> t = intersect_robust(ray.origin, ray.direction, s.centre, s.radius);
        if (t && *t < distance) {
            blocked = true;  // one blocker is enough: stop here
            break;
        }
    }
    if (!blocked) {
        for (const Plane& p : scene.planes) {
            ++tests;
            const std::optional<float> t = intersect_plane(ray.origin, ray.direction, p.point, p.normal);
            if (t && *t < distance) {
                blocked = true;
                break;
            }
        }
    }
    counters.intersection_tests += tests;
    counters.hits += blocked;
    return blocked;
}
//! endregion

}  // namespace raystep
