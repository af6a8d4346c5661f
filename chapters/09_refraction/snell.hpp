// Chapter 09: the bending of light at a surface between two media. Snell's law gives the
// transmitted direction, or none past the critical angle (total internal reflection); the
// Fresnel equations say how much of the light is reflected rather than transmitted, exactly
// or by Schlick's approximation. docs/09-refraction.md derives all three.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/maths/vec.hpp"

namespace raystep {

//! region cos_t_squared
// cos^2(theta_t) = 1 - eta^2 (1 - cos^2(theta_i)), with eta = n1 / n2. Near the critical angle
// the result is tiny and every float form of it is the difference of two numbers near 1:
// their rounding errors, a few units in the last place of 1, swamp it (docs/09-refraction.md
// measures four forms). Here it is computed in double: a product of two floats is exact in
// double, so the only roundings left are two of double's, 2^29 times finer than float's.
inline float cos_t_squared(float eta, float cos_i)
{
    const double e = eta, c = cos_i;
    return static_cast<float>((1.0 - e * e) + (e * e) * (c * c));
}
//! endregion

//! region refract
// The transmitted direction of a ray arriving in unit direction d at a surface whose unit
// normal n faces the ray (d . n < 0), from a medium of index n1 into one of n2, eta = n1 / n2:
//     t = eta d + (eta cos_i - cos_t) n,   cos_i = -d . n
// It is a unit vector. None past the critical angle: the light is all reflected.
inline std::optional<vec3> refract(const vec3& d, const vec3& n, float eta)
{
    const float cos_i = std::min(-glm::dot(d, n), 1.0f);
    const float k = cos_t_squared(eta, cos_i);
    if (k < 0.0f) return std::nullopt;  // total internal reflection
    const float cos_t = std::sqrt(k);
    return eta * d + (eta * cos_i - cos_t) * n;
}
//! endregion

//! region fresnel
// The share of unpolarised light reflected at a smooth surface between indices n1 and n2,
// for a ray meeting it at cos_i (Fresnel's equations: the mean of the reflectances of the two
// polarisations). 1 past the critical angle.
inline float fresnel_exact(float n1, float n2, float cos_i)
{
    if (n1 == n2) return 0.0f;  // no surface to the light (and 0 / 0 for a tangent ray)
    const float k = cos_t_squared(n1 / n2, cos_i);
    if (k < 0.0f) return 1.0f;
    const float cos_t = std::sqrt(k);
    const float r_s = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);  // perpendicular
    const float r_p = (n1 * cos_t - n2 * cos_i) / (n1 * cos_t + n2 * cos_i);  // parallel
    return 0.5f * (r_s * r_s + r_p * r_p);
}

// Schlick's approximation (C. Schlick, "An Inexpensive BRDF Model for Physically-based
// Rendering", Eurographics 1994): R0 + (1 - R0) (1 - cos)^5, R0 the reflectance head on. The
// cosine is the one on the side of the lower index: cos_t when light leaves for a thinner
// medium, where past the critical angle there is none and everything is reflected.
inline float fresnel_schlick(float n1, float n2, float cos_i)
{
    if (n1 == n2) return 0.0f;  // the power term would still rise to 1 toward grazing
    float cos = cos_i;
    if (n1 > n2) {
        const float k = cos_t_squared(n1 / n2, cos_i);
        if (k < 0.0f) return 1.0f;
        cos = std::sqrt(k);
    }
    const float r0 = ((n1 - n2) / (n1 + n2)) * ((n1 - n2) / (n1 + n2));
    const float m = 1.0f - cos;
    return r0 + (1.0f - r0) * (m * m * m * m * m);
}
//! endregion

enum class FresnelModel { exact, schlick };

inline float fresnel(FresnelModel model, float n1, float n2, float cos_i)
{
    return model == FresnelModel::exact ? fresnel_exact(n1, n2, cos_i)
                                        : fresnel_schlick(n1, n2, cos_i);
}

}  // namespace raystep
