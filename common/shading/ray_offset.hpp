// Where a ray leaving a surface must start. A hit point computed in float is off the true
// surface by a rounding error; a shadow or reflection ray started there can hit its own surface
// at a tiny t ("shadow acne"). Following pbrt-v4 (Pharr, Jakob, Humphreys, "Physically Based
// Rendering", 4th ed., 2023, section 6.8 "Managing Rounding Error"), we
//   1. move the rough point back onto the surface, and bound, per coordinate, how far the
//      result can still be from the true surface;
//   2. start the new ray at that point pushed along the normal, to the side the ray leaves
//      by, just far enough that no point within the bound lies on that side of the surface.
// The offset scales with the size of the coordinates, so it works for a marble and a planet
// alike, where a fixed epsilon fails one or the other. docs/06-shadows.md derives the bounds.
// Introduced in chapter 05.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include "common/shapes/plane.hpp"
#include "common/shapes/sphere.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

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

//! region reproject
// Onto the sphere: scale the point's offset from the centre to exactly the radius. Scaling
// costs about five roundings relative to that offset (pbrt's gamma(5)), and adding the centre
// back one more relative to the result.
inline SurfacePoint on_sphere(const Sphere& s, const vec3& rough)
{
    vec3 local = rough - s.centre;
    local *= s.radius / glm::length(local);
    const vec3 p = s.centre + local;
    return {p, gamma(5) * glm::abs(local) + gamma(1) * glm::abs(p)};
}

// Onto the plane: remove the point's distance along the normal. That distance is a dot
// product of coordinates no bigger than |p| + |q|; a handful of roundings of that size bound
// what is left.
inline SurfacePoint on_plane(const Plane& plane, const vec3& rough)
{
    const vec3 p = rough - glm::dot(rough - plane.point, plane.normal) * plane.normal;
    return {p, gamma(7) * (glm::abs(p) + glm::abs(rough) + glm::abs(plane.point))};
}
//! endregion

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

//! region offset_ray_origin
// One coordinate of p moved by `offset`, then one float further the same way: p + offset is
// itself rounded, and the extra step makes sure the rounding did not undo the move.
inline float pushed(float p, float offset)
{
    const float moved = p + offset;
    if (offset > 0.0f) return next_float_up(moved);
    if (offset < 0.0f) return next_float_down(moved);
    return moved;
}

// The origin of a ray leaving point p (error bound `error`, unit normal n) in direction w.
// The error box around p reaches at most dot(|n|, error) along n; pushing p that far along
// +n or -n (the side w goes to) puts the whole box behind the start.
inline vec3 offset_ray_origin(const vec3& p, const vec3& error, const vec3& n, const vec3& w)
{
    const float d = glm::dot(glm::abs(n), error);
    const vec3 offset = glm::dot(w, n) < 0.0f ? -d * n : d * n;
    return {pushed(p.x, offset.x), pushed(p.y, offset.y), pushed(p.z, offset.z)};
}
//! endregion

}  // namespace raystep
