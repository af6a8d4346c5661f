// Ray-sphere intersection that keeps its digits: the form of Haines, Guenther and
// Akenine-Moeller, "Precision Improvements for Ray/Sphere Intersection", Ray Tracing Gems,
// ch. 7 (2019). Two fixes to the textbook quadratic:
//   1. the discriminant from the perpendicular vector, r^2 - |f - (f.d/d.d) d|^2, which
//      does not subtract two huge nearly equal numbers when the sphere is far away;
//   2. the roots as C/q and q/A with q = -(b' + sign(b') sqrt(...)): the two terms of q have
//      the same sign, so the sum never cancels.
// This is the intersection every chapter after 03 uses.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/first_root.hpp"
#include "common/vec.hpp"

namespace raystep {

//! region intersect_robust
template <typename T>
std::optional<T> intersect_robust(const vec3_t<T>& origin, const vec3_t<T>& direction,
                                  const vec3_t<T>& center, T radius, T tmin = T(0))
{
    const T a = glm::dot(direction, direction);
    if (!(a > T(0)) || !std::isfinite(a)) return std::nullopt;  // no direction: no ray

    const vec3_t<T> f = origin - center;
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

    // sign(0) must be +1 here: std::copysign keeps the sign of -0 too, which is harmless
    // since then b' = 0 and q is just -sqrt(discriminant).
    const T q = -(b_half + std::copysign(root, b_half));
    if (q == T(0)) return std::nullopt;  // tangent at t = 0: the origin grazes the surface
    const T c = glm::dot(f, f) - r2;
    const T t0 = c / q;
    const T t1 = q / a;
    // std::min/max, not fmin/fmax: a NaN root must stay NaN, never be replaced by the other.
    return first_root_after(std::min(t0, t1), std::max(t0, t1), tmin);
}
//! endregion

}  // namespace raystep
