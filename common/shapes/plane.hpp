// A plane: every point p with dot(p - point, normal) = 0. The normal is stored at unit length
// (make_plane normalizes it); which way it points does not matter to the intersection, only to
// the side a normal faces before shading flips it toward the ray (common/scene/normal.hpp).
#pragma once

#include <cmath>
#include <string>

#include "common/shell/errors.hpp"
#include "common/scene/validate.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

struct Plane {
    vec3 point;   // any point on the plane
    vec3 normal;  // unit length
};

// A zero or non-finite normal has no direction to normalize: that plane does not exist.
inline void validate(const Plane& plane, const std::string& name)
{
    require_finite(plane.point, name + ": point");
    require_finite(plane.normal, name + ": normal");
    const float n2 = glm::dot(plane.normal, plane.normal);
    if (!(n2 > 0.0f) || !std::isfinite(n2))
        throw UsageError(name + ": normal must have a non-zero finite length, got " +
                         describe(plane.normal));
}

// The plane through `point` with normal along `normal`, which need not be unit length.
inline Plane make_plane(const vec3& point, const vec3& normal, const std::string& name = "plane")
{
    validate(Plane{point, normal}, name);
    return {point, glm::normalize(normal)};
}

}  // namespace raystep
