// Which spheres a packet of primary rays cannot hit, told before any lane is tested. The
// packet's directions all lie within a small cone round their mean (a row segment of 16
// pixels spans a few pixels' angle), and from the eye a sphere covers a cone of its own,
// of angular radius asin(r / distance). If the angle between the two axes exceeds the sum
// of the two half-angles, no ray of the packet comes near the sphere: one dot product
// and a comparison per sphere, where the lanes' test costs a few dozen vector operations.
// It only skips spheres the test would have missed, so the image stays the same.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/maths/vec.hpp"

namespace raystep::fast {

// Every ray of a packet is within the angle whose cosine is cos_half of `axis` (unit).
struct Cone {
    vec3 axis{0.0f, 0.0f, 1.0f};
    float cos_half = -1.0f;  // -1: the whole sphere of directions (nothing is skipped)
    float sin_half = 0.0f;
};

// The cone round n unit directions (x[i], y[i], z[i]): their mean direction, and the widest
// angle from it, worked out in double so that the cosine is a hair low rather than high.
inline Cone cone_round(const float* x, const float* y, const float* z, int n)
{
    double sx = 0, sy = 0, sz = 0;
    for (int i = 0; i < n; ++i) sx += x[i], sy += y[i], sz += z[i];
    const double length = std::sqrt(sx * sx + sy * sy + sz * sz);
    if (!(length > 0.0)) return {};
    sx /= length, sy /= length, sz /= length;
    double cos_half = 1.0;
    for (int i = 0; i < n; ++i) {
        const double d = std::sqrt(double(x[i]) * x[i] + double(y[i]) * y[i] + double(z[i]) * z[i]);
        cos_half = std::min(cos_half, (sx * x[i] + sy * y[i] + sz * z[i]) / d);
    }
    if (!(cos_half > 0.0)) return {};  // wider than a right angle: never worth it
    return {vec3(float(sx), float(sy), float(sz)), float(cos_half), float(std::sqrt(1.0 - cos_half * cos_half))};
}

// A sphere as the eye sees it: the unit direction to its centre and the cosine and sine of
// its angular radius. `surrounds`: the eye is inside it, or so close that every direction may
// hit; such a sphere is never skipped.
struct SphereSeen {
    vec3 towards{0.0f};
    float cos_radius = 0.0f, sin_radius = 1.0f;
    bool surrounds = true;
};

inline SphereSeen seen_from(const vec3& eye, const vec3& centre, float radius)
{
    const double dx = double(centre.x) - eye.x, dy = double(centre.y) - eye.y, dz = double(centre.z) - eye.z;
    const double distance = std::sqrt(dx * dx + dy * dy + dz * dz);
    // 1e-3 of the radius: far above the rounding of the eye terms and the sphere test.
    if (!(distance > double(radius) * (1.0 + 1e-3))) return {};
    const double s = double(radius) / distance;
    return {vec3(float(dx / distance), float(dy / distance), float(dz / distance)), float(std::sqrt(1.0 - s * s)),
            float(s), false};
}

// Whether a ray within cone `c` can come near sphere `s`: the angle between their axes is at
// most the sum of their half-angles, that is the axes' cosine is at least cos(half + radius).
// Both half-angles are below a right angle, so their sum is below a half turn, where the
// cosine only falls. The margin, 1e-5 in cosine, is a thousandth of a radian or more at the
// small angles of a packet: hundreds of times the roundings of this test and the lanes'.
//! region may_hit
inline bool may_hit(const Cone& c, const SphereSeen& s)
{
    if (s.surrounds || !(c.cos_half > 0.0f)) return true;
    const float cos_sum = c.cos_half * s.cos_radius - c.sin_half * s.sin_radius;
    return glm::dot(c.axis, s.towards) >= cos_sum - 1e-5f;
}
//! endregion

}  // namespace raystep::fast
