// The shading contract (BRIEF, chapters 05-08) as chapters 06 and 07 implement it
// (common/shading/ray_offset.hpp, common/scene/normal.hpp, common/shading/direct_light.hpp, chapter 07's trace()),
// cut into the pieces chapter 08's packet renderers call lane by lane. fast.hpp's SIMD
// shading repeats each piece for 16 lanes in the same order, so the same hit gives the same
// bits: the hit point moved back onto the sphere with a bound on its rounding error
// (pbrt-v4, section 6.8), secondary rays started just outside that bound.
#pragma once

#include <cmath>

#include "common/scene/light.hpp"
#include "common/scene/normal.hpp"
#include "common/shading/ray_offset.hpp"
#include "common/scene/material.hpp"
#include "common/shading/phong.hpp"
#include "common/maths/ray.hpp"
#include "common/shapes/sphere.hpp"
#include "common/image/srgb.hpp"
#include "common/maths/vec.hpp"

namespace raystep::shading {

// Chapter 07's default weight cut-off (its TraceSettings): below it a reflection cannot move
// a pixel by half a code after the sRGB curve (slope 12.92 at most), where rays bring back at
// most 1; chapter 07's min_weight_for(scene) gives the bound for any scene.
inline constexpr float kMinPathWeight = 0.5f / (255.0f * 12.92f);

struct SurfacePoint {
    vec3 point;   // on the sphere, within `error` per coordinate (common/shading/ray_offset.hpp)
    vec3 error;
    vec3 normal;  // unit, facing the incoming ray
    vec3 to_eye;  // unit, back along the incoming ray
};

inline SurfacePoint surface_point(const Ray& ray, float t, const Sphere& sphere)
{
    const raystep::SurfacePoint at = on_sphere(sphere, ray.at(t));
    return {at.point, at.error, facing(sphere_normal(sphere, at.point), ray.direction), -ray.direction};
}

// The same for any object of a chapter-07 scene (spheres, then planes), with its material and
// the colour at the point (a plane's checker).
inline SurfacePoint surface_point(const Scene& scene, int object, const Ray& ray, float t,
                                  Material& material)
{
    const raystep::SurfacePoint at = raystep::surface_point(scene, object, ray.at(t));
    material = scene.material(object);
    material.colour = scene.colour_at(object, at.point);
    return {at.point, at.error, facing(outward_normal(scene, object, at.point), ray.direction),
            -ray.direction};
}

// Where a ray leaving s toward w starts (common/shading/ray_offset.hpp, offset_ray_origin).
inline vec3 offset_origin(const SurfacePoint& s, const vec3& w)
{
    return offset_ray_origin(s.point, s.error, s.normal, w);
}

// What a shadow ray toward `light` needs. A light behind the surface gets none.
struct ShadowQuery {
    vec3 to_light;
    float distance;
    bool needs_ray;
};

inline ShadowQuery shadow_query(const SurfacePoint& s, const PointLight& light)
{
    const vec3 towards = light.position - s.point;
    ShadowQuery q;
    q.distance = glm::length(towards);
    q.to_light = towards / q.distance;
    q.needs_ray = glm::dot(q.to_light, s.normal) > 0.0f;
    return q;
}

// Whether a surface of reflectivity k > 0, reached with path weight `weight` at `depth`,
// sends a reflection ray.
inline bool reflects(float k, float weight, int depth, int max_depth)
{
    return k > 0.0f && depth < max_depth && weight * k >= kMinPathWeight;
}

inline vec3 reflected_direction(const Ray& ray, const SurfacePoint& s)
{
    return glm::reflect(ray.direction, s.normal);
}

// A mirror keeps (1 - k) of its own light; the reflection, when traced, adds k of its own.
inline vec3 kept_light(const vec3& local, float k) { return k == 0.0f ? local : (1.0f - k) * local; }
inline vec3 add_reflection(const vec3& kept, float k, const vec3& reflected) { return kept + k * reflected; }

}  // namespace raystep::shading
