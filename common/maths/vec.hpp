// Vector maths: GLM's types and functions, plus the few names raystep adds.
#pragma once

#include <glm/glm.hpp>

namespace raystep {

using glm::dvec3;
using glm::vec3;

// A 3-vector of any scalar (float, double, __float128 is not supported by GLM).
// Chapter 03 writes each intersection once, as a template on T.
template <typename T>
using vec3_t = glm::vec<3, T, glm::defaultp>;

// |v|^2 without the square root: most tests compare squared lengths.
template <typename T>
constexpr T length_squared(const vec3_t<T>& v)
{
    return glm::dot(v, v);
}

}  // namespace raystep
