// Two steps between the textbook quadratic and the robust form, each changing one thing, so
// the table can show which change buys what:
//   half_b:            the textbook formula with b' = b/2 (a factor 2 is exact in binary
//                      floating point, so this changes the cost, not the digits);
//   perp_discriminant: the robust form's discriminant, but the textbook root formula.
#pragma once

#include <cmath>
#include <optional>

#include "common/maths/vec.hpp"
#include "common/shapes/sphere.hpp"

namespace raystep {

//! region intersect_half_b
template <typename T>
std::optional<T> intersect_half_b(const vec3_t<T>& origin, const vec3_t<T>& direction,
                                  const vec3_t<T>& centre, T radius, T tmin = T(0))
{
    const T a = glm::dot(direction, direction);
    if (!(a > T(0)) || !std::isfinite(a)) return std::nullopt;
    const vec3_t<T> f = origin - centre;
    const T b_half = glm::dot(f, direction);
    const T c = glm::dot(f, f) - radius * radius;
    const T discriminant = b_half * b_half - a * c;  // (B^2 - 4AC) / 4
    if (discriminant < T(0)) return std::nullopt;
    const T root = std::sqrt(discriminant);
    return first_root_after((-b_half - root) / a, (-b_half + root) / a, tmin);
}
//! endregion

//! region intersect_perp_discriminant
template <typename T>
std::optional<T> intersect_perp_discriminant(const vec3_t<T>& origin, const vec3_t<T>& direction,
                                             const vec3_t<T>& centre, T radius, T tmin = T(0))
{
    const T a = glm::dot(direction, direction);
    if (!(a > T(0)) || !std::isfinite(a)) return std::nullopt;
    const vec3_t<T> f = origin - centre;
    const T b_half = glm::dot(f, direction);
    const vec3_t<T> f_perp = f - (b_half / a) * direction;
    const T discriminant = a * (radius * radius - glm::dot(f_perp, f_perp));
    if (discriminant < T(0)) return std::nullopt;
    const T root = std::sqrt(discriminant);
    return first_root_after((-b_half - root) / a, (-b_half + root) / a, tmin);
}
//! endregion

}  // namespace raystep
