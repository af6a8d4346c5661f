// A checker pattern on a plane: squares of side `size`, alternating two colours, laid out in
// two directions along the plane. It gives the eye a sense of depth and of where the plane is.
#pragma once

#include <cmath>

#include "common/shapes/plane.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

struct Checker {
    vec3 other_colour;    // the second colour (the first is the material's)
    float size = 0.0f;    // side of a square; 0: no pattern, the plane is plain
};

// Two unit directions in the plane, at right angles: any vector not along the normal, crossed
// with it, lies in the plane.
inline void plane_axes(const vec3& normal, vec3& u, vec3& v)
{
    const vec3 helper = std::abs(normal.x) < 0.9f ? vec3(1, 0, 0) : vec3(0, 0, 1);
    u = glm::normalize(glm::cross(helper, normal));
    v = glm::cross(normal, u);
}

//! region checker
inline vec3 checker_colour(const Plane& plane, const Checker& checker, const vec3& colour,
                           const vec3& p)
{
    if (!(checker.size > 0.0f)) return colour;
    vec3 u, v;
    plane_axes(plane.normal, u, v);
    const vec3 local = p - plane.point;
    const float a = std::floor(glm::dot(local, u) / checker.size);
    const float b = std::floor(glm::dot(local, v) / checker.size);
    const bool odd = std::fmod(a + b, 2.0f) != 0.0f;  // fmod keeps the sign: -1 is odd too
    return odd ? checker.other_colour : colour;
}
//! endregion

}  // namespace raystep
