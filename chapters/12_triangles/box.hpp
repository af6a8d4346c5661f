// Introduced in chapter 12 (triangles).
// An axis-aligned box, what a bounding volume hierarchy (bvh.hpp) needs to know about boxes
// (merging, centre, area), and the test of whether a ray passes through one.
//
// Chapter 10 padded its boxes by a margin so that rounding in the ray-box test could never
// reject a ray that hits a sphere inside. Here the boxes are exact (the corners' own floats)
// and the test is made robust instead, following Ize, "Robust BVH Ray Traversal", Journal of
// Computer Graphics Techniques 2(2), 2013: the far distance of each slab is multiplied by
// 1 + 2 gamma(3), which covers every rounding the near and far distances can suffer, so a ray
// that meets the box in real numbers is never rejected in float. (And tmax is scaled by
// kTmaxScale, for rounding in the t of what is inside.)
#pragma once

#include <cmath>
#include <optional>

#include "common/maths/vec.hpp"
#include "common/shapes/mesh.hpp"
#include "common/shapes/sphere.hpp"
#include "common/shapes/triangle.hpp"

namespace raystep::triangles {

// The box itself, and is_empty, are the mesh's (common/shapes/mesh.hpp): the default box is
// empty, lo above hi on every axis, so merging it with anything gives that thing.
using raystep::BoundingBox;

inline bool is_finite(const BoundingBox& b)
{
    for (int axis = 0; axis < 3; ++axis)
        if (!std::isfinite(b.lo[axis]) || !std::isfinite(b.hi[axis])) return false;
    return true;
}

// min and max are exact in float: a merged box holds its parts bit for bit, so a parent's box
// is exactly the union of its children's.
inline BoundingBox merged(const BoundingBox& a, const BoundingBox& b)
{
    return {glm::min(a.lo, b.lo), glm::max(a.hi, b.hi)};
}
inline BoundingBox merged(const BoundingBox& a, const vec3& p) { return {glm::min(a.lo, p), glm::max(a.hi, p)}; }

inline bool contains(const BoundingBox& outer, const BoundingBox& inner)
{
    return glm::all(glm::lessThanEqual(outer.lo, inner.lo)) &&
           glm::all(glm::lessThanEqual(inner.hi, outer.hi));
}

inline int longest_axis(const BoundingBox& b)
{
    const vec3 e = b.hi - b.lo;
    return e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);  // ties: the lower axis
}

// The box's centre, which the BVH build sorts primitives by. Halving first, then adding, so
// that coordinates near float's largest do not overflow (lo + hi would), and so that a
// compiler fusing the multiply into the add (FMA) gets the same bits: each half is exact (for
// all but subnormal coordinates).
inline vec3 centroid(const BoundingBox& b) { return 0.5f * b.lo + 0.5f * b.hi; }

// Half the surface area, xy + yz + zx (the SAH uses only ratios of areas, so the factor 2 is
// dropped). Computed in double: each product of two floats is exact there, so the sum is the
// same with or without fused multiply-adds, and rounding it to float gives the same bits on
// every machine, which keeps the BVH build deterministic (bvh.hpp).
inline float half_area(const BoundingBox& b)
{
    if (is_empty(b)) return 0.0f;
    const dvec3 e(b.hi - b.lo);
    return static_cast<float>(e.x * e.y + e.y * e.z + e.z * e.x);
}

// A triangle's box is its corners' minimum and maximum: exact. An axis-aligned triangle gets a
// box of zero thickness, which the slab test below must still let rays into.
inline BoundingBox box_of(const Triangle& t) { return merged(merged(BoundingBox{t.a, t.a}, t.b), t.c); }

// A sphere's box: centre -+ radius rounds to the nearest float, which may be inside the true
// bound by half a step, so each side is moved out by one more step.
inline BoundingBox box_of(const Sphere& s)
{
    BoundingBox b{s.centre - vec3(s.radius), s.centre + vec3(s.radius)};
    for (int axis = 0; axis < 3; ++axis) {
        b.lo[axis] = next_float_down(b.lo[axis]);
        b.hi[axis] = next_float_up(b.hi[axis]);
    }
    return b;
}

// What the slab test needs of a ray, computed once per ray and shared by every box it meets:
// the origin and 1 / direction, so each slab costs two multiplications and no division. A zero
// component gives an infinite reciprocal of the same sign as the zero (1 / -0 = -inf), which is
// what makes that slab "all of t" for a ray inside it and "no t" for one outside.
// A non-zero component below 1 / FLT_MAX (about 3e-39) also gives an infinity: the ray is
// then treated as exactly parallel to that slab, which only matters for an origin outside it
// by less than |component| * t (under 3e-39 t), a gap float has only for coordinates near 0.
struct BoxRay {
    vec3 origin;
    vec3 reciprocal;
};

inline BoxRay make_box_ray(const vec3& origin, const vec3& direction)
{
    return {origin, vec3(1.0f / direction.x, 1.0f / direction.y, 1.0f / direction.z)};
}

inline BoxRay make_box_ray(const Ray& ray) { return make_box_ray(ray.origin, ray.direction); }

// Ize 2013: each computed distance (b - o) * (1 / d) is within gamma(3) of the true one (three
// roundings: the subtraction, the reciprocal, the product), so scaling the far distance by
// 1 + 2 gamma(3) puts it above every near distance whose true value is below the true far.
inline constexpr float kFarScale = 1.0f + 2.0f * gamma(3);

// And tmax (for a BVH: the nearest hit so far) is scaled by this before it is compared with the
// entry, against rounding in the primitive's t, which the box test cannot see: the watertight
// triangle test's t is within 10 ulps of the true one on ordinary rays (the bound asserted in
// tests/unit/common/shapes/test_triangle.cpp). Without it, a triangle lying in its box's face
// (a cube's), or tied with another at a shared corner, could have a t a step or two below its
// box's computed entry, and its box would be skipped. 2^-19 is 32 roundings (2^-24 each): more
// than the 3 of the entry and the 10 ulps (20 roundings at most) of the t. It costs nothing at
// ordinary distances; from 1e6 scene sizes away, where float's steps in t are as deep as the
// scene, a BVH can then prune nothing behind the hit (measured in test_bvh.cpp's report).
inline constexpr float kTmaxScale = 1.0f + 0x1p-19f;

// Where the ray enters the box within [0, tmax * kTmaxScale], if it does: the slab method (Kay
// and Kajiya, "Ray tracing complex scenes", SIGGRAPH 1986). Each axis gives the interval of t
// between the box's two faces on that axis; the ray is in the box where all three overlap.
//
// The NaN cases: a ray with a zero direction component whose origin lies exactly in a face's
// plane computes (face - origin) * inf = 0 * inf = NaN for that face. Such a ray runs inside
// the face, and may hit a primitive whose edge lies there, so the slab must not reject it. Each
// comparison below is written "new < old ? new : old", which keeps the old bound when the new
// is NaN (every comparison with NaN is false): the NaN face constrains nothing, and the other
// face of the same slab (an infinity, or NaN too for a flat box) decides.
//! region slab_entry
inline std::optional<float> slab_entry(const BoundingBox& box, const BoxRay& ray, float tmax)
{
    float t_enter = 0.0f;
    float t_exit = tmax * kTmaxScale;
    for (int axis = 0; axis < 3; ++axis) {
        // Travelling toward -axis, the ray meets hi first.
        const bool backwards = std::signbit(ray.reciprocal[axis]);
        const float near_face = backwards ? box.hi[axis] : box.lo[axis];
        const float far_face = backwards ? box.lo[axis] : box.hi[axis];
        const float t_near = (near_face - ray.origin[axis]) * ray.reciprocal[axis];
        const float t_far = (far_face - ray.origin[axis]) * ray.reciprocal[axis] * kFarScale;
        t_enter = t_near > t_enter ? t_near : t_enter;
        t_exit = t_far < t_exit ? t_far : t_exit;
    }
    if (!(t_enter <= t_exit)) return std::nullopt;
    return t_enter;
}
//! endregion

}  // namespace raystep::triangles
