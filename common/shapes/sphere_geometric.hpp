// Ray-sphere intersection, the geometric way (the seed's method), completed for an origin
// inside the sphere. docs/02-closest-hit.md explains the steps; docs/03 measures them.
// Introduced in chapter 02.
#pragma once

#include <cmath>
#include <optional>

#include "common/shapes/first_root.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

// Returns the ray parameter t of the first hit beyond tmin, or nothing.
// `direction` need not be unit length: with |direction| = 1, dd = 1 and these are the
// seed's steps exactly.
//! region intersect_geometric
template <typename T>
std::optional<T> intersect_geometric(const vec3_t<T>& origin, const vec3_t<T>& direction,
                                     const vec3_t<T>& centre, T radius, T tmin = T(0))
{
    const T dd = glm::dot(direction, direction);
    if (!(dd > T(0)) || !std::isfinite(dd)) return std::nullopt;  // no direction: no ray

    const vec3_t<T> oc = centre - origin;     // from the ray's origin to the centre
    const T tca = glm::dot(oc, direction) / dd;  // closest approach along the ray
    const T loc2 = glm::dot(oc, oc);          // squared distance origin-centre
    const T r2 = radius * radius;
    if (tca < T(0) && loc2 > r2) return std::nullopt;  // outside, moving away: behind us

    const T d2 = loc2 - tca * tca * dd;  // squared distance centre-ray (Pythagoras)
    const T thc2 = (r2 - d2) / dd;       // squared half chord, as a ray parameter
    if (thc2 < T(0)) return std::nullopt;  // the ray passes outside the sphere

    const T thc = std::sqrt(thc2);
    // Outside the sphere the near point tca - thc is the hit; inside (loc2 < r2) it lies
    // behind the origin, so the far point tca + thc is.
    return first_root_after(tca - thc, tca + thc, tmin);
}
//! endregion

}  // namespace raystep
