// Ray-sphere intersection that keeps its digits: the form of Haines, Guenther and
// Akenine-Moeller, "Precision Improvements for Ray/Sphere Intersection", Ray Tracing Gems,
// ch. 7 (2019). Two fixes to the textbook quadratic:
//   1. the discriminant from the perpendicular vector, r^2 - |f - (f.d/d.d) d|^2, which
//      does not subtract two huge nearly equal numbers when the sphere is far away;
//   2. the roots as C/q and q/A with q = -(b' + sign(b') sqrt(...)): the two terms of q have
//      the same sign, so the sum never cancels.
// This is the intersection every chapter after 03 uses.
// Introduced in chapter 03.
#pragma once

#include <cmath>
#include <optional>

#include "common/shapes/first_root.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

//! region intersect_robust
template <typename T>
std::optional<T> intersect_robust(const vec3_t<T>& origin, const vec3_t<T>& direction,
                                  const vec3_t<T>& centre, T radius, T tmin = T(0))
{
    const T a = glm::dot(direction, direction);
    if (!(a > T(0)) || !std::isfinite(a)) return std::nullopt;  // no direction: no ray

    const vec3_t<T> f = origin - centre;
    const T b_half = glm::dot(f, direction);          // b' = b / 2
    const vec3_t<T> f_perp = f - (b_half / a) * direction;  // f minus its part along d
    const T r2 = radius * radius;
    const T half_chord2 = r2 - glm::dot(f_perp, f_perp);  // (half the chord's length)^2
    const T discriminant = a * half_chord2;  // = b'^2 - a c, kept exact-ish
    if (discriminant < T(0)) return std::nullopt;
    // The product overflows where neither factor does (|d| r > 2^64 in float): then take the
    // square root factor by factor, or q would be infinite and c / q a false hit at t = 0.
    const T root = std::isfinite(discriminant) ? std::sqrt(discriminant)
                                               : std::sqrt(a) * std::sqrt(half_chord2);

    // sign(b'): copysign gives b' = +0 the sign +1 and b' = -0 the sign -1; either is right,
    // since then q = -(0 +- sqrt(...)) and the two roots are +-root/a, sorted below.
    const T q = -(b_half + std::copysign(root, b_half));
    // q = 0 only when b' = 0 and the discriminant is 0: the origin on the surface, the ray
    // tangent there; both roots are 0 (c / q would be 0 / 0).
    if (q == T(0)) return first_root_after(T(0), T(0), tmin);
    const T c = glm::dot(f, f) - r2;
    const T t0 = c / q;
    const T t1 = q / a;
    // first_root_after turns a NaN root (an overflow upstream) into a miss.
    return t0 < t1 ? first_root_after(t0, t1, tmin) : first_root_after(t1, t0, tmin);
}
//! endregion

}  // namespace raystep
