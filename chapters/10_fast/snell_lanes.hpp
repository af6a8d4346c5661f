// Chapter 09's split at a glass surface (refraction.hpp's split_at, snell.hpp's refract and
// fresnel_exact) for 16 lanes at once, operation for operation, so that each lane gets the
// scalar functions' bits: cos^2(theta_t) in double, as cos_t_squared computes it, the
// transmitted direction, and Fresnel's reflectance (1 under total internal reflection).
#pragma once

#include "chapters/10_fast/lanes3.hpp"

namespace raystep::fast {

// snell.hpp's cos_t_squared: (1 - eta^2) + eta^2 cos_i^2, in double (two doubles per float lane).
inline floatv cos_t_squared_lanes(floatv eta, floatv cos_i)
{
    typedef double doublev __attribute__((vector_size(8 * kLanes)));
    const doublev e = __builtin_convertvector(eta, doublev),
                  c = __builtin_convertvector(cos_i, doublev);
    const doublev one = doublev{} + 1.0;
    return __builtin_convertvector((one - e * e) + (e * e) * (c * c), floatv);
}

struct SplitLanes {
    maskv transmitted;   // refract's ray exists: not past the critical angle
    V3 direction;        // its direction, in those lanes
    floatv reflectance;  // Fresnel's share reflected; 1 where nothing is transmitted
};

//! region split_lanes
// split_at's refract(d, n, n1 / n2) and fresnel_exact(n1, n2, -d.n), for rays in direction d
// meeting surfaces with facing unit normals n, from indices n1 into n2.
inline SplitLanes split_lanes(const V3& d, const V3& n, floatv n1, floatv n2)
{
    const floatv cos_i = -dot(d, n);
    const floatv eta = n1 / n2;
    // refract: cos_i at most 1, then cos_t from the clamped cosine.
    const floatv clamped =
        simd::select(simd::lt(simd::splat(1.0f), cos_i), simd::splat(1.0f), cos_i);
    const floatv k = cos_t_squared_lanes(eta, clamped);
    SplitLanes split;
    split.transmitted = simd::ge(k, 0.0f);
    const floatv cos_t = simd::sqrt(simd::select(split.transmitted, k, simd::splat(0.0f)));
    split.direction = eta * d + (eta * clamped - cos_t) * n;
    // fresnel_exact, from the unclamped cosine: no surface to the light where n1 = n2.
    const floatv kf = cos_t_squared_lanes(eta, cos_i);
    const floatv cf = simd::sqrt(simd::select(simd::ge(kf, 0.0f), kf, simd::splat(0.0f)));
    const floatv r_s = (n1 * cos_i - n2 * cf) / (n1 * cos_i + n2 * cf);
    const floatv r_p = (n1 * cf - n2 * cos_i) / (n1 * cf + n2 * cos_i);
    floatv reflected = 0.5f * (r_s * r_s + r_p * r_p);
    reflected = simd::select(simd::lt(kf, 0.0f), simd::splat(1.0f), reflected);
    reflected = simd::select(simd::eq(n1, n2), simd::splat(0.0f), reflected);
    split.reflectance = simd::select(split.transmitted, reflected, simd::splat(1.0f));
    return split;
}
//! endregion

}  // namespace raystep::fast
