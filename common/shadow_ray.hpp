// The shadow query: is anything between a point and a light? Any blocker answers it, so the
// loop stops at the first hit closer than the light, where the closest-hit loop would test
// every object and keep the nearest (docs/06-shadows.md measures the difference).
#pragma once

#include "common/counters.hpp"
#include "common/plane_intersect.hpp"
#include "common/ray.hpp"
#include "common/scene.hpp"
#include "common/sphere_robust.hpp"

namespace raystep {

//! region occluded
inline bool occluded(const Ray& ray, float distance, const Scene& scene, Counters& counters)
{
    for (const Sphere& s : scene.spheres) {
        ++counters.intersection_tests;
        const std::optional<float> t = intersect_robust(ray.origin, ray.direction, s.center, s.radius);
        if (t && *t < distance) {
            ++counters.hits;
            return true;  // one blocker is enough: stop here
        }
    }
    for (const Plane& p : scene.planes) {
        ++counters.intersection_tests;
        const std::optional<float> t = intersect_plane(ray.origin, ray.direction, p.point, p.normal);
        if (t && *t < distance) {
            ++counters.hits;
            return true;
        }
    }
    return false;
}
//! endregion

}  // namespace raystep
