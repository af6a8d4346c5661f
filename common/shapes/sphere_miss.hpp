// Introduced in chapter 07: a cheap first test that a ray misses a sphere, so that the robust
// intersection (common/shapes/sphere_robust.hpp), with its divisions and square root, runs
// only where a hit is possible. Most tests in a scene are misses: spheres behind a secondary
// ray's origin, or well to one side of the ray. It answers "miss" only where intersect_robust
// would (tmin >= 0), so the image is the same with or without it.
// Introduced in chapter 04.
#pragma once

#include "common/maths/vec.hpp"

namespace raystep {

//! region surely_misses
// `a` is the ray's direction squared, dot(direction, direction), the same for every sphere.
inline bool surely_misses(const vec3& origin, const vec3& direction, float a, const vec3& centre,
                          float radius)
{
    const vec3 f = origin - centre;
    const float b_half = glm::dot(f, direction);
    const float f2 = glm::dot(f, f);
    const float r2 = radius * radius;
    // Behind: the origin outside (f.f > r^2) and the centre behind it (f.d > 0). These are the
    // very values intersect_robust computes, and with them both its roots come out negative.
    if (f2 > r2 && b_half > 0.0f) return true;
    // To one side: b'^2 - a c < 0, with c = f.f - r^2, by a margin of 1e-4 of the terms, far
    // above the few roundings by which either way of computing it can be off. The 1e-26 keeps
    // products too small to carry their digits (scenes 1e-15 across and less) from saying
    // anything, for directions from 1e-5 to 1e5 long (every chapter's are unit). A NaN or an
    // infinity compares false: then intersect_robust decides.
    return a * (f2 - r2) - b_half * b_half > 1e-4f * a * (f2 + r2 + 1e-26f);
}
//! endregion

}  // namespace raystep
