// Ray-plane intersection: substitute the ray into the plane's equation, which is linear in t.
// docs/04-planes.md derives it.
#pragma once

#include <cmath>
#include <optional>

#include "common/maths/vec.hpp"

namespace raystep {

// The t of the hit beyond tmin, or nothing: a ray parallel to the plane (or lying in it)
// never crosses it, and a plane behind the origin gives t <= tmin. The sign of the normal does
// not matter, so the plane is hit from either side.
//! region intersect_plane
template <typename T>
std::optional<T> intersect_plane(const vec3_t<T>& origin, const vec3_t<T>& direction,
                                 const vec3_t<T>& point, const vec3_t<T>& normal, T tmin = T(0))
{
    const T denominator = glm::dot(direction, normal);  // 0: the ray runs parallel
    if (denominator == T(0)) return std::nullopt;
    const T t = glm::dot(point - origin, normal) / denominator;
    if (t > tmin && std::isfinite(t)) return t;  // NaN fails the comparison too
    return std::nullopt;
}
//! endregion

}  // namespace raystep
