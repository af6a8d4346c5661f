// The shading contract (BRIEF, chapters 05-08) as chapters 06 and 07 implement it, in the
// small pieces both of chapter 08's renderers call: the scalar reference (reference.hpp) and
// the SIMD one (fast.hpp, which repeats each piece for 16 lanes in the same order). Same hit,
// same bits. The pieces mirror chapter 06's common/ray_offset.hpp and common/direct_light.hpp
// and chapter 07's trace(): the hit point is moved back onto the sphere with a bound on its
// rounding error (pbrt-v4, section 6.8), and every secondary ray starts just outside that bound.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include "common/light.hpp"
#include "common/material.hpp"
#include "common/phong.hpp"
#include "common/ray.hpp"
#include "common/sphere.hpp"
#include "common/srgb.hpp"
#include "common/vec.hpp"

namespace raystep::shading {

// Below this path weight a reflection cannot change an 8-bit pixel (half a step).
inline constexpr float kMinPathWeight = 0.5f / 255.0f;

// n u / (1 - n u), u = 2^-24: the relative error bound of n float roundings in a row.
constexpr float gamma(int n)
{
    constexpr float u = 0x1p-24f;
    return static_cast<float>(n) * u / (1.0f - static_cast<float>(n) * u);
}

struct SurfacePoint {
    vec3 point;   // on the sphere, within `error` per coordinate
    vec3 error;
    vec3 normal;  // unit, facing the incoming ray
    vec3 to_eye;  // unit, back along the incoming ray
};

inline SurfacePoint surface_point(const Ray& ray, float t, const Sphere& sphere)
{
    SurfacePoint s;
    vec3 local = ray.at(t) - sphere.center;
    local *= sphere.radius / glm::length(local);
    s.point = sphere.center + local;
    s.error = gamma(5) * glm::abs(local) + gamma(1) * glm::abs(s.point);
    s.normal = glm::normalize(s.point - sphere.center);
    if (glm::dot(s.normal, ray.direction) > 0.0f) s.normal = -s.normal;
    s.to_eye = -ray.direction;
    return s;
}

inline float next_float_up(float v)
{
    if (std::isinf(v) && v > 0.0f) return v;
    if (v == 0.0f) v = 0.0f;
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(v);
    return std::bit_cast<float>(v >= 0.0f ? bits + 1 : bits - 1);
}

inline float next_float_down(float v)
{
    if (std::isinf(v) && v < 0.0f) return v;
    if (v == 0.0f) v = -0.0f;
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(v);
    return std::bit_cast<float>(v <= 0.0f ? bits + 1 : bits - 1);
}

// Where a ray leaving s toward w starts: pushed along the normal past the error box, to the
// side w goes, then one float further out per coordinate.
inline vec3 offset_origin(const SurfacePoint& s, const vec3& w)
{
    const float d = glm::dot(glm::abs(s.normal), s.error);
    vec3 offset = d * s.normal;
    if (glm::dot(w, s.normal) < 0.0f) offset = -offset;
    vec3 origin = s.point + offset;
    for (int i = 0; i < 3; ++i) {
        if (offset[i] > 0.0f) origin[i] = next_float_up(origin[i]);
        else if (offset[i] < 0.0f) origin[i] = next_float_down(origin[i]);
    }
    return origin;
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
