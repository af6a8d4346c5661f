// The Phong reflection model (B. T. Phong, "Illumination for computer generated pictures",
// CACM 18(6), 1975), in the form of The Ray Tracer Challenge (J. Buck, 2019), except that
// the ambient term is counted once for the surface, not once per light.
// docs/05-shading.md derives it.
// Introduced in chapter 05.
#pragma once

#include <cmath>
#include <vector>

#include "common/maths/vec.hpp"
#include "common/scene/scene.hpp"

namespace raystep {

// x to the power n. A whole n below 256 (every material in this book has one) takes at most
// 15 multiplies, by squaring, where std::pow pays for a logarithm and an exponential; the two
// differ by a few roundings.
//! region power
// The exponents power() takes by squaring.
inline bool squares_to(float n)
{
    return n >= 0.0f && n < 256.0f && n == std::floor(n);
}

inline float power(float x, float n)
{
    if (!squares_to(n)) return std::pow(x, n);
    float result = 1.0f;
    for (int bits = static_cast<int>(n); bits > 0; bits >>= 1, x *= x)
        if (bits & 1) result *= x;
    return result;
}
//! endregion

//! region phong_terms
inline vec3 ambient_term(const Material& m)
{
    return m.colour * m.ambient;
}

// What one light adds at a point it reaches: `to_light`, `normal` and `to_eye` are unit
// vectors. A light behind the surface (l.n <= 0) adds nothing, and the caller must not even
// trace a shadow ray toward it.
inline vec3 diffuse_and_specular(const Material& m, const vec3& intensity, const vec3& to_light,
                                 const vec3& normal, const vec3& to_eye)
{
    const float l_dot_n = glm::dot(to_light, normal);
    if (l_dot_n <= 0.0f) return vec3(0.0f);
    vec3 light = m.colour * intensity * (m.diffuse * l_dot_n);
    const vec3 r = glm::reflect(-to_light, normal);  // the light's mirror direction
    const float r_dot_e = glm::dot(r, to_eye);
    if (r_dot_e > 0.0f) light += intensity * (m.specular * power(r_dot_e, m.shininess));
    return light;
}
//! endregion

// The whole model with every light reaching the point (no shadows yet: chapter 05): the
// ambient term once, then each light's diffuse and specular. A light exactly at the point has
// no direction (normalize would give NaN): it adds nothing, like a light behind the surface.
//! region phong
inline vec3 phong(const Material& m, const std::vector<PointLight>& lights, const vec3& point,
                  const vec3& normal, const vec3& to_eye)
{
    vec3 light = ambient_term(m);
    for (const PointLight& l : lights) {
        const vec3 offset = l.position - point;
        if (!(glm::dot(offset, offset) > 0.0f)) continue;
        light += diffuse_and_specular(m, l.intensity, glm::normalize(offset), normal, to_eye);
    }
    return light;
}
//! endregion

}  // namespace raystep
