// Ray-sphere intersection, the algebraic way: substitute the ray into the sphere's equation
// and solve the quadratic A t^2 + B t + C = 0 with the textbook formula.
// docs/03-algebraic-vs-geometric.md derives it and shows where it loses digits.
// Introduced in chapter 03.
#pragma once

#include <cmath>
#include <optional>

#include "common/shapes/first_root.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

//! region intersect_algebraic
template <typename T>
std::optional<T> intersect_algebraic(const vec3_t<T>& origin, const vec3_t<T>& direction,
                                     const vec3_t<T>& centre, T radius, T tmin = T(0))
{
    const vec3_t<T> co = origin - centre;
    const T A = glm::dot(direction, direction);
    const T B = T(2) * glm::dot(direction, co);
    const T C = glm::dot(co, co) - radius * radius;
    if (!(A > T(0)) || !std::isfinite(A)) return std::nullopt;  // no direction: no ray

    const T discriminant = B * B - T(4) * A * C;
    if (discriminant < T(0)) return std::nullopt;  // complex roots: the ray misses

    const T root = std::sqrt(discriminant);
    return first_root_after((-B - root) / (T(2) * A), (-B + root) / (T(2) * A), tmin);
}
//! endregion

}  // namespace raystep
