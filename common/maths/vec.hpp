// Vector maths: GLM's types and functions, the few names raystep adds, and the ray; then,
// from chapter 02 on, how far float rounding can move a result, with bounds.
// Introduced in chapter 01.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

namespace raystep {

using glm::dvec3;
using glm::vec3;

// A 3-vector of any scalar (float, double, __float128 is not supported by GLM).
// Chapter 03 writes each intersection once, as a template on T.
template <typename T>
using vec3_t = glm::vec<3, T, glm::defaultp>;

// A ray: an origin and a direction; the point at parameter t is origin + t * direction.
struct Ray {
    vec3 origin;
    vec3 direction;  // unit length for camera rays; the intersections accept any length

    vec3 at(float t) const { return origin + t * direction; }
};

// Rounding error, bounded: how far a float computation can be from the exact result, a point
// on a surface with a bound on its distance from the true surface, and the next float up or
// down. Following pbrt-v4 (Pharr, Jakob, Humphreys, "Physically Based Rendering", 4th ed.,
// 2023, section 6.8 "Managing Rounding Error"); docs/06-shadows.md derives the bounds.
// bounds (common/shapes/sphere.hpp); chapters 05 and 06 use them.

// gamma(n) bounds the relative error of n float operations in a row: n u / (1 - n u), with
// u = 2^-24 the unit roundoff of float (Higham; pbrt-v4 eq. 6.12).
constexpr float gamma(int n)
{
    constexpr float u = 0x1p-24f;
    return static_cast<float>(n) * u / (1.0f - static_cast<float>(n) * u);
}

// A point on a surface and, per coordinate, a bound on its distance from the true surface.
struct SurfacePoint {
    vec3 point;
    vec3 error;
};

// The next float above or below v: one step of the bit pattern (what std::nextafter does,
// without its cost; pbrt-v4's NextFloatUp/NextFloatDown).
inline float next_float_up(float v)
{
    if (std::isinf(v) && v > 0.0f) return v;
    // -0 to +0, so the step goes up (cppcheck sees only the values compare equal, not the sign).
    // cppcheck-suppress duplicateConditionalAssign
    if (v == 0.0f) v = 0.0f;
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(v);
    return std::bit_cast<float>(v >= 0.0f ? bits + 1 : bits - 1);
}

inline float next_float_down(float v)
{
    if (std::isinf(v) && v < 0.0f) return v;
    if (v == 0.0f) v = -0.0f;  // +0 to -0, so the step goes down
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(v);
    return std::bit_cast<float>(v <= 0.0f ? bits + 1 : bits - 1);
}

}  // namespace raystep
