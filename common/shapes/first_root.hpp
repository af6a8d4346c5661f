// Choosing the hit from the two roots of a ray-sphere quadratic.
#pragma once

#include <cmath>
#include <optional>

namespace raystep {

// The hit is the smaller root beyond tmin; if the near root is at or before tmin (the origin
// is inside, or on the surface) the far root is the hit. A root that is NaN or infinite is
// never a hit. A NaN root means the arithmetic broke down (an overflow, or a NaN input): then
// we cannot tell which root comes first, so it is a miss, not "the other root".
//! region first_root_after
template <typename T>
std::optional<T> first_root_after(T t_near, T t_far, T tmin)
{
    if (std::isnan(t_near) || std::isnan(t_far)) return std::nullopt;
    if (t_near > tmin) return std::isfinite(t_near) ? std::optional<T>(t_near) : std::nullopt;
    if (t_far > tmin && std::isfinite(t_far)) return t_far;
    return std::nullopt;
}
//! endregion

}  // namespace raystep
