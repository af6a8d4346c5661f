// The Phong reflection model (B. T. Phong, "Illumination for computer generated pictures",
// CACM 18(6), 1975), in the form of The Ray Tracer Challenge (J. Buck, 2019), except that
// the ambient term is counted once for the surface, not once per light.
// docs/05-shading.md derives it.
#pragma once

#include <cmath>

#include "common/scene/light.hpp"
#include "common/scene/material.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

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
    if (r_dot_e > 0.0f) light += intensity * (m.specular * std::pow(r_dot_e, m.shininess));
    return light;
}
//! endregion

// The whole model for one unblocked light: ambient + diffuse + specular.
inline vec3 phong(const Material& m, const PointLight& light, const vec3& point,
                  const vec3& normal, const vec3& to_eye)
{
    const vec3 offset = light.position - point;
    // A light exactly at the point has no direction (normalize would give NaN): it adds
    // nothing, like a light behind the surface.
    if (!(glm::dot(offset, offset) > 0.0f)) return ambient_term(m);
    const vec3 to_light = glm::normalize(offset);
    return ambient_term(m) + diffuse_and_specular(m, light.intensity, to_light, normal, to_eye);
}

}  // namespace raystep
