// What every ray-sphere intersection must do, as checks the fuzz target
// (tests/fuzz/fuzz_intersect.cpp) and the seeded property tests
// (tests/unit/common/shapes/test_properties.cpp) share. The reference is the robust formula
// evaluated in long double (64-bit significand: 2^11 times finer than double, 2^40 times finer than
// float).
//
// The error bound (u = unit roundoff of T: 2^-24 for float, 2^-53 for double; f = o - c):
//
//     | |o + t d - c| - r |  <=  B(t) = K u (|f| + r + |t| |d|),   K = 32.
//
// Why this form: robust's t is, to first order, the exact root for inputs perturbed by a few
// roundings each. f = o - c costs u|f|; b' = f.d costs 3u|f||d|, which moves the midpoint
// t_mid = -b'/a by 3u|f|/|d| and the point by 3u|f|; f_perp and r^2 - |f_perp|^2 cost about
// 5u(r^2 + |f_perp|^2) <= 10u r^2 on a hit, i.e. about 5u r on the radius; the near root
// c/q, with c = |f|^2 - r^2 rounded to 4u(|f|^2 + r^2), moves the point along the normal by
// at most 4u(|f|^2 + r^2) / r * (sqrt(X) / |q|) <= 8u(|f| + r) since |q| >= max(|b'|,
// |d| sqrt(X)) (X = r^2 - |f_perp|^2). The sqrt, the sum in q and the divisions add a
// rounding each, relative to |t||d|. Summed, about 20 units of u(|f| + r + |t||d|); K = 32
// leaves room, and a fuzzer finding past it would show where this analysis is wrong. Near a
// tangent the point's error along the ray is large (the root is ill-conditioned) but its
// distance from the surface is not, which is why the bound is on the residual, not on t.
// Evaluating the residual in long double adds under 8 * 2^-64 of the same scale.
//
// "Well-conditioned", where robust must also agree with the reference:
//   - in safe range (below): no overflow, no precision lost to underflow;
//   - the ray clearly hits (passes within 0.9 r of the centre) or clearly misses (beyond
//     1.1 r): then every hit crosses the surface at cos(angle) >= sqrt(1 - 0.81) > 0.43;
//   - the bound is small against the sphere: B(t) <= r / 64 at each root (a sphere far away
//     compared with its size is a few ulps wide and its hits are noise);
//   - no root within 2 B of tmin (else which root is "first" is decided by rounding).
// Then both find a hit or both miss, and |t - t_ref| |d| <= 3 B(t_ref): the residual bound
// divided by the crossing's cos(angle) > 0.43, plus the reference's own negligible error.
//
// The algebraic and the geometric forms subtract |f|^2-sized terms to get the squared half
// chord h^2 (>= 0.19 r^2 when well-conditioned), which costs them about u |f|^2 / h along
// the ray, i.e. up to 2.3 u |f|^2 / r: within 3 B only while |f| is a few r. So all three
// must agree (same hit or miss, same 3 B tolerance) when well-conditioned AND |f| <= 8 r,
// the origin within 8 radii of the centre, AND (|f| + r) |d| <= 2^60, since the algebraic
// form squares b = 2 f.d and multiplies a by c (in float, past 2^64 that overflows), AND
// tmin >= 0: the geometric form's early exit (tca < 0 outside the sphere: "moving away")
// assumes no hit behind the origin is wanted; with tmin < 0 it misses hits in (tmin, 0).
// Elsewhere only robust is held to 3 B.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "common/shapes/sphere.hpp"
#include "common/maths/vec.hpp"

namespace raystep::properties {

using wide = long double;
using wvec3 = vec3_t<wide>;

template <typename T>
inline constexpr wide kUnit = static_cast<wide>(std::numeric_limits<T>::epsilon()) / 2;
inline constexpr wide kK = 32;

template <typename T>
struct Input {
    vec3_t<T> origin, direction, centre;
    T radius, tmin;
};

inline wvec3 widen(const vec3& v) { return wvec3(v.x, v.y, v.z); }
inline wvec3 widen(const dvec3& v) { return wvec3(v.x, v.y, v.z); }
inline wide length(const wvec3& v) { return std::sqrt(glm::dot(v, v)); }

// Components at most 2^40, |d| and r at least 2^-20, |tmin| at most 2^60: no intermediate
// (squares up to 2^82, t up to 2^62) overflows or loses relative precision to underflow.
template <typename T>
bool in_safe_range(const Input<T>& in)
{
    const auto small_enough = [](T x) { return std::isfinite(x) && std::fabs(x) <= T(0x1p40); };
    for (int i = 0; i < 3; ++i)
        if (!small_enough(in.origin[i]) || !small_enough(in.direction[i]) ||
            !small_enough(in.centre[i]))
            return false;
    return small_enough(in.radius) && in.radius >= T(0x1p-20) && std::isfinite(in.tmin) &&
           std::fabs(in.tmin) <= T(0x1p60) && length(widen(in.direction)) >= wide(0x1p-20);
}

template <typename T>
wide bound(const Input<T>& in, wide t)
{
    const wvec3 f = widen(in.origin) - widen(in.centre);
    return kK * kUnit<T> *
           (length(f) + wide(in.radius) + std::fabs(t) * length(widen(in.direction)));
}

// How far the point at t is from the surface, in long double.
template <typename T>
wide residual(const Input<T>& in, T t)
{
    const wvec3 f = widen(in.origin) - widen(in.centre);
    const wvec3 p = f + wide(t) * widen(in.direction);
    return std::fabs(length(p) - wide(in.radius));
}

struct Reference {
    bool well_conditioned = false;
    std::optional<wide> t;
};

template <typename T>
Reference reference(const Input<T>& in)
{
    const wvec3 f = widen(in.origin) - widen(in.centre);
    const wvec3 d = widen(in.direction);
    const wide a = glm::dot(d, d);
    const wide t_mid = -glm::dot(f, d) / a;
    const wide miss_distance = length(f + t_mid * d);  // from the centre to the ray's line
    const wide r = in.radius;
    Reference ref;
    if (miss_distance >= wide(1.1) * r) {
        ref.well_conditioned = bound(in, t_mid) <= r / 64;
        return ref;
    }
    if (miss_distance > wide(0.9) * r) return ref;  // near a tangent: not well-conditioned
    const wide half_chord = std::sqrt(r * r - miss_distance * miss_distance) / std::sqrt(a);
    const wide t0 = t_mid - half_chord;
    const wide t1 = t_mid + half_chord;
    const wide d_length = std::sqrt(a);
    for (const wide t : {t0, t1})
        if (bound(in, t) > r / 64 || std::fabs(t - wide(in.tmin)) * d_length <= 2 * bound(in, t))
            return ref;
    ref.well_conditioned = true;
    ref.t = first_root_after(t0, t1, wide(in.tmin));
    return ref;
}

// How many inputs reached each property (to show the checks are not vacuous).
struct Tally {
    std::uint64_t inputs = 0, safe_range = 0, robust_hits_bounded = 0, well_conditioned = 0,
                  agreed_hits = 0, agreed_misses = 0, all_three_agreed = 0;
};

// Every property; returns an empty string when all hold, else what failed.
template <typename T>
std::string check(const Input<T>& in, Tally* tally = nullptr)
{
    Tally ignored;
    Tally& n = tally ? *tally : ignored;
    ++n.inputs;
    const auto robust =
        intersect_robust(in.origin, in.direction, in.centre, in.radius, in.tmin);
    const auto geometric =
        intersect_geometric(in.origin, in.direction, in.centre, in.radius, in.tmin);
    const auto algebraic =
        intersect_algebraic(in.origin, in.direction, in.centre, in.radius, in.tmin);
    // Any input at all: a reported hit is a finite t beyond tmin.
    for (const auto& [name, t] : {std::pair{"robust", robust}, std::pair{"geometric", geometric},
                                  std::pair{"algebraic", algebraic}})
        if (t && (!std::isfinite(*t) || !(*t > in.tmin)))
            return std::string(name) + " reported t = " + std::to_string(*t) +
                   " (not finite, or not beyond tmin)";
    if (!in_safe_range(in)) return "";
    ++n.safe_range;

    if (robust) ++n.robust_hits_bounded;
    if (robust && residual(in, *robust) > bound(in, *robust))
        return "robust's hit point is " + std::to_string(static_cast<double>(residual(in, *robust))) +
               " from the sphere, bound " + std::to_string(static_cast<double>(bound(in, *robust)));

    const Reference ref = reference(in);
    if (!ref.well_conditioned) return "";
    ++n.well_conditioned;
    if (robust.has_value() != ref.t.has_value())
        return std::string("robust ") + (robust ? "hit" : "missed") + " but the reference " +
               (ref.t ? "hit" : "missed");
    if (ref.t) {
        const wide error = std::fabs(wide(*robust) - *ref.t) * length(widen(in.direction));
        if (error > 3 * bound(in, *ref.t))
            return "robust's t differs from the reference by " +
                   std::to_string(static_cast<double>(error)) + " along the ray, bound " +
                   std::to_string(static_cast<double>(3 * bound(in, *ref.t)));
        ++n.agreed_hits;
    } else {
        ++n.agreed_misses;
    }

    const wide f_length = length(widen(in.origin) - widen(in.centre));
    if (f_length > 8 * wide(in.radius) || in.tmin < T(0) ||
        (f_length + wide(in.radius)) * length(widen(in.direction)) > wide(0x1p60))
        return "";
    for (const auto& [name, t] : {std::pair{"geometric", geometric}, std::pair{"algebraic", algebraic}}) {
        if (t.has_value() != ref.t.has_value())
            return std::string(name) + (t ? " hit" : " missed") + " but the reference " +
                   (ref.t ? "hit" : "missed") + " (well-conditioned, |f| <= 8 r)";
        if (t && std::fabs(wide(*t) - *ref.t) * length(widen(in.direction)) > 3 * bound(in, *ref.t))
            return std::string(name) + "'s t = " + std::to_string(static_cast<double>(*t)) +
                   " differs from the reference " + std::to_string(static_cast<double>(*ref.t)) +
                   " by more than 3 B (well-conditioned, |f| <= 8 r)";
    }
    ++n.all_three_agreed;
    return "";
}

template <typename T>
std::string describe(const Input<T>& in)
{
    char buffer[512];
    std::snprintf(buffer, sizeof buffer,
                  "origin (%a, %a, %a) direction (%a, %a, %a) centre (%a, %a, %a) radius %a tmin %a",
                  double(in.origin.x), double(in.origin.y), double(in.origin.z),
                  double(in.direction.x), double(in.direction.y), double(in.direction.z),
                  double(in.centre.x), double(in.centre.y), double(in.centre.z),
                  double(in.radius), double(in.tmin));
    return buffer;
}

}  // namespace raystep::properties
