// Choosing the hit from the two roots of a ray-sphere quadratic.
#pragma once

#include <cmath>
#include <optional>

namespace raystep {

// The hit is the smaller root beyond tmin; if the near root is at or before tmin (the origin
// is inside, or on the surface) the far root is the hit. A root that is NaN or infinite is
// never a hit: NaN fails every comparison, and the isfinite test catches infinity.
template <typename T>
std::optional<T> first_root_after(T t_near, T t_far, T tmin)
{
    if (t_near > tmin && std::isfinite(t_near)) return t_near;
    if (t_far > tmin && std::isfinite(t_far)) return t_far;
    return std::nullopt;
}

}  // namespace raystep
