// Vector maths: GLM's types and functions, the few names raystep adds, and the ray.
// Introduced in chapter 01.
#pragma once

#include <glm/glm.hpp>

namespace raystep {

using glm::dvec3;
using glm::vec3;

// A 3-vector of any scalar (float, double, __float128 is not supported by GLM).
// Chapter 03 writes each intersection once, as a template on T.
template <typename T>
using vec3_t = glm::vec<3, T, glm::defaultp>;

// A ray: an origin and a direction; the point at parameter t is origin + t * direction.
struct Ray {
    vec3 origin;
    vec3 direction;  // unit length for camera rays; the intersections accept any length

    vec3 at(float t) const { return origin + t * direction; }
};

}  // namespace raystep
