// The shading contract (BRIEF, chapters 05-08), in the small pieces both of chapter 08's
// renderers call: the scalar reference (reference.hpp) and the SIMD one (fast.hpp) differ only
// in how they find hits, so the same hit gives the same bits.
#pragma once

#include <cmath>

#include "common/light.hpp"
#include "common/material.hpp"
#include "common/phong.hpp"
#include "common/ray.hpp"
#include "common/sphere.hpp"
#include "common/srgb.hpp"
#include "common/vec.hpp"

namespace raystep {

// Secondary rays start this far off the surface, along the normal that faces the incoming
// ray, so they cannot hit the surface they leave. The scenes are ~1000 units across with the
// ground at distance ~5000 from its centre, where a float's step is ~0.0005: 0.01 is 20 steps.
inline constexpr float kSurfaceOffset = 0.01f;

// Below this path weight a reflection cannot change an 8-bit pixel.
inline constexpr float kMinPathWeight = 0.5f / 255.0f;

struct SurfacePoint {
    vec3 point;
    vec3 normal;  // unit, facing the incoming ray
    vec3 to_eye;  // unit, toward the ray's origin
};

inline SurfacePoint surface_point(const Ray& ray, float t, const Sphere& sphere)
{
    SurfacePoint s;
    s.point = ray.at(t);
    s.normal = glm::normalize(s.point - sphere.center);
    if (glm::dot(s.normal, ray.direction) > 0.0f) s.normal = -s.normal;
    s.to_eye = -ray.direction;
    return s;
}

inline vec3 offset_origin(const SurfacePoint& s) { return s.point + kSurfaceOffset * s.normal; }

// What a shadow ray toward `light` needs: its direction, and how far the light is. A light
// behind the surface gets no shadow ray at all (`needs_ray` false).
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

// Whether a reflection ray is traced from a surface of reflectivity r reached with path
// weight `weight` at recursion depth `depth`.
inline bool reflects(float r, float weight, int depth, int max_depth)
{
    return r > 0.0f && depth < max_depth && weight * r >= kMinPathWeight;
}

inline vec3 reflected_direction(const Ray& ray, const SurfacePoint& s)
{
    return glm::reflect(ray.direction, s.normal);
}

inline vec3 mix_reflection(const vec3& local, float r, const vec3& reflected)
{
    return (1.0f - r) * local + r * reflected;
}

// Linear colour to what Image::set takes: clamped, then the sRGB curve.
inline vec3 display_value(const vec3& linear) { return encode_srgb(linear); }

}  // namespace raystep
