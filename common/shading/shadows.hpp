// Shadows: the light a surface point receives straight from the point lights. The ambient term,
// then, for every light in front of the surface that no object blocks, its diffuse and specular
// light (common/shading/phong.hpp). Whether an object blocks is the shadow query: is anything
// between the point and the light? Any blocker answers it, so the loop stops at the first hit
// closer than the light, where the closest-hit loop would test every object and keep the
// nearest (docs/06-shadows.md measures the difference). Chapters 06 and 07 shade with this.
// Introduced in chapter 06.
#pragma once

#include <cmath>
#include <cstdint>
#include <variant>

#include "common/maths/vec.hpp"
#include "common/scene/counters.hpp"
#include "common/scene/scene.hpp"
#include "common/shading/phong.hpp"
#include "common/shading/surface.hpp"

namespace raystep {

//! region occluded
inline bool occluded(const Ray& ray, float distance, const Scene& scene, Counters& counters)
{
    // Tests are counted in a local and added once: an increment in memory per test would chain
    // every iteration to the last one.
    std::uint64_t tests = 0;
    bool blocked = false;
    const float a = glm::dot(ray.direction, ray.direction);
    for (const Object& o : scene.objects) {
        ++tests;
        const float t = std::visit(
            [&](const auto& shape) { return intersect(shape, ray, a, 0.0f).value_or(INFINITY); }, o.shape);
        if (t < distance) {
            blocked = true;  // one blocker is enough: stop here
            break;
        }
    }
    counters.intersection_tests += tests;
    counters.hits += blocked;
    return blocked;
}
//! endregion

// A shadow ray, and the distance to its light: a blocker beyond the light casts no shadow.
struct ShadowRay {
    Ray ray;
    float distance;
};

//! region shadow_ray_toward
// Where every shadow ray of surface s starts: just off the surface, on the normal's side
// (offset_ray_origin, common/shading/surface.hpp). offset_ray_origin asks of a direction only
// which side of the surface it leaves by, and a shadow ray always leaves by the normal's side
// (a light behind the surface gets none), so one origin serves every light.
inline vec3 shadow_origin(const Surface& s) { return offset_ray_origin(s.point, s.error, s.normal, s.normal); }

// The shadow ray from surface s toward light l, from `origin` (shadow_origin(s)), into
// `shadow`; or false, and no ray: a light behind the surface adds no light, and needs no ray
// to find that out. (An out-parameter rather than a std::optional: GCC builds an optional's
// copy through memory in pieces and reads it back whole, a stall in the hottest loop of
// chapter 07's frame; docs/07-reflections.md explains it.)
inline bool shadow_ray_toward(const Surface& s, const vec3& origin, const PointLight& l, ShadowRay& shadow)
{
    const vec3 to_light = l.position - s.point;
    const float distance = glm::length(to_light);
    const vec3 dir = to_light / distance;
    if (!(glm::dot(dir, s.normal) > 0.0f)) return false;
    shadow.ray = {origin, dir};
    shadow.distance = distance;
    return true;
}
//! endregion

//! region direct_light
inline vec3 direct_light(const Scene& scene, const Surface& s, Counters& counters)
{
    vec3 light = ambient_term(s.material);
    const vec3 origin = shadow_origin(s);  // once for every light
    for (const PointLight& l : scene.lights) {
        ShadowRay shadow;
        if (!shadow_ray_toward(s, origin, l, shadow)) continue;  // behind the surface: no light, no shadow ray
        ++counters.shadow_rays;
        if (occluded(shadow.ray, shadow.distance, scene, counters)) continue;
        light += diffuse_and_specular(s.material, l.intensity, shadow.ray.direction, s.normal,
                                      s.to_eye);
    }
    return light;
}
//! endregion

}  // namespace raystep
