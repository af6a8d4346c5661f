// Ray-sphere intersection that also survives inputs whose squares overflow or underflow:
// the steps of intersect_robust (common/shapes/sphere.hpp: Haines, Guenther and
// Akenine-Moeller, Ray Tracing Gems ch. 7) on inputs rescaled by exact powers of two.
//
// The idea is the one behind overflow-free vector norms (J. L. Blue, "A Portable Fortran
// Program to Find the Euclidean Norm of a Vector", ACM TOMS 4(1), 1978; LAPACK's xNRM2):
// multiplying by 2^k changes only the exponent, so it adds no rounding while the result stays
// a normal number. The problem allows it: scaling f = o - c and r by 2^-p and d by 2^-q turns
// the root t into t 2^(q - p). We choose p and q so that the largest of |f_i|, r and the
// largest |d_i| lie in [1, 2); every square and product then fits T easily, and the roots are
// scaled back by 2^(p - q).
//
// A sphere more than about 2^26 radii away in float (2^55 in double) needs more than scaling.
// Its half chord is then below the rounding of t, so only hit or miss is left to decide, and
// robust's f_perp = f - (b'/a) d cannot decide it: b'/a's rounding puts up to about 2^-24 |f|
// along the ray, four radii or more. The moment f x d (|f x d| = |f_perp| |d|) holds no such
// quotient: each of its components is a difference of two products of inputs.
//
// Semantics, the same as intersect_robust: a non-finite or zero-length input is a miss, a NaN
// root is a miss, and the hit is the first root beyond tmin (compared in the caller's units,
// so tmin is never rescaled). Where intersect_robust has no overflow or underflow anywhere,
// every value here is its value times a power of two: the answer has robust's bits exactly,
// unless the sphere is that far and robust's hit or miss is the wrong one.
// Introduced in chapter 03.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>

#include "common/maths/vec.hpp"
#include "common/shapes/sphere.hpp"

namespace raystep {

namespace scaling {

template <typename T>
using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;

template <typename T>
inline constexpr int kMantissaBits = std::numeric_limits<T>::digits - 1;  // 23, 52
template <typename T>
inline constexpr int kBias = std::numeric_limits<T>::max_exponent - 1;  // 127, 1023

// 2^e, exactly, for e in T's normal exponents [1 - bias, bias]: built from its bits, which is
// cheaper than std::ldexp and needs no range checks.
template <typename T>
T power_of_two(int e)
{
    return std::bit_cast<T>(static_cast<Bits<T>>(e + kBias<T>) << kMantissaBits<T>);
}

// floor(log2 x) for x >= 0, read from the exponent bits and clamped to [1 - bias, bias - 1]
// so that 2^-e is a normal number too (zero and subnormals give 1 - bias; infinity and NaN
// give bias - 1, and stay what they are when scaled).
template <typename T>
int exponent_of(T x)
{
    const auto biased = static_cast<int>((std::bit_cast<Bits<T>>(x) >> kMantissaBits<T>) &
                                         ((Bits<T>{1} << (sizeof(T) * 8 - 1 - kMantissaBits<T>)) - 1));
    constexpr int bias = kBias<T>;
    return std::clamp(biased - bias, 1 - bias, bias - 1);
}

template <typename T>
T largest_magnitude(const vec3_t<T>& v)
{
    return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
}

// The bits of |x|: for numbers that are not NaN, their order is the order of the magnitudes,
// so a range check is two integer comparisons.
template <typename T>
Bits<T> magnitude_bits(T x)
{
    return std::bit_cast<Bits<T>>(x) & ~(Bits<T>{1} << (sizeof(T) * 8 - 1));
}

template <typename T>
Bits<T> largest_magnitude_bits(const vec3_t<T>& v)
{
    return std::max({magnitude_bits(v.x), magnitude_bits(v.y), magnitude_bits(v.z)});
}

// Inputs whose largest magnitudes lie in [2^-kSafe, 2^kSafe) need no scaling: the largest
// product robust forms, |f|^2 |d|^2, stays far from overflow, the smallest, a r^2, far from
// underflow.
inline constexpr int kSafe = 30;

// A sphere is "far" when r < 2^-kFar max |f_i|: its half chord, at most r |d|, is then below
// half an ulp of |b'| (nearly |f| |d| on a hit), so q = -b' whatever the discriminant.
template <typename T>
inline constexpr int kFar = std::numeric_limits<T>::digits + 2;  // 26, 55

// Whether the ray's line passes within r of the centre, |f x d| <= r |d|, for a far sphere.
// In double, where float's products and their squares all fit; f, r and d are scaled to [1, 2)
// as below, and |f x d| and r |d| to their own size before squaring (both may be 2^-100 or less).
// Out of line and cold: a call among the rescaled steps makes GCC keep their values in memory,
// which cost chapter 03's extreme family 40 % more time per call.
//! region line_within_radius
template <typename T>
[[gnu::cold, gnu::noinline]] bool line_within_radius(const vec3_t<T>& origin, const vec3_t<T>& direction,
                                                     const vec3_t<T>& centre, T radius)
{
    using W = double;
    const vec3_t<W> o(origin), c(centre), d(direction);
    const int pre = exponent_of(std::max(largest_magnitude(o), largest_magnitude(c))) >=
                    std::numeric_limits<W>::max_exponent - 2 ? 2 : 0;  // o - c overflows: quarters
    const vec3_t<W> f = (o - c) * power_of_two<W>(-pre);
    const int p = exponent_of(largest_magnitude(f)), q = exponent_of(largest_magnitude(d));
    const vec3_t<W> fs = f * power_of_two<W>(-p), ds = d * power_of_two<W>(-q);
    const W rs = W(radius) * power_of_two<W>(-pre) * power_of_two<W>(-p);
    const vec3_t<W> moment = glm::cross(fs, ds);
    const int s = exponent_of(std::max(largest_magnitude(moment), std::fabs(rs)));
    const vec3_t<W> m = moment * power_of_two<W>(-s);
    const W r = rs * power_of_two<W>(-s);
    return glm::dot(m, m) <= glm::dot(ds, ds) * (r * r);
}
//! endregion

// The rescaled computation, for inputs outside that range (kept out of line: it is rare).
template <typename T>
[[gnu::noinline]] std::optional<T> intersect_rescaled(const vec3_t<T>& origin, const vec3_t<T>& direction,
                                                      const vec3_t<T>& centre, T radius, T tmin)
{
    // o - c can overflow only if |o| or |c| is 2^(bias - 1) or more: then subtract quarters.
    constexpr int top = std::numeric_limits<T>::max_exponent - 2;  // bias - 1
    const int pre = exponent_of(std::max(largest_magnitude(origin), largest_magnitude(centre))) >= top ? 2 : 0;
    const T quarter = power_of_two<T>(-pre);
    const vec3_t<T> f_pre = origin * quarter - centre * quarter;  // (o - c) 2^-pre
    const T r_pre = radius * quarter;

    // The exponents p (positions) and q (direction), and the inputs scaled to [1, 2).
    const int p = exponent_of(std::max(largest_magnitude(f_pre), std::fabs(r_pre)));
    const int q = exponent_of(largest_magnitude(direction));
    const vec3_t<T> f = f_pre * power_of_two<T>(-p);
    const T r = r_pre * power_of_two<T>(-p);
    const vec3_t<T> d = direction * power_of_two<T>(-q);

    // intersect_robust's steps: nothing here can overflow, since every input is below 2, and
    // no square that decides hit or miss underflows, but a far sphere's: the moment decides it.
    const T a = glm::dot(d, d);
    if (!(a > T(0)) || !std::isfinite(a)) return std::nullopt;  // no direction: no ray
    const T b_half = glm::dot(f, d);
    const T r2 = r * r;
    T root_q = -b_half;  // a far sphere's: the half chord is below b's rounding
    if (std::fabs(r) < power_of_two<T>(-kFar<T>)) {  // far (r < 2^-kFar max |f_i|, within 2x)
        // A non-finite input makes b' infinite or NaN: a miss, without the moment.
        if (!std::isfinite(b_half) || !line_within_radius(origin, direction, centre, radius))
            return std::nullopt;
    } else {
        const vec3_t<T> f_perp = f - (b_half / a) * d;
        const T discriminant = a * (r2 - glm::dot(f_perp, f_perp));
        if (discriminant < T(0)) return std::nullopt;
        root_q = -(b_half + std::copysign(std::sqrt(discriminant), b_half));
    }
    T t0 = T(0), t1 = T(0);  // q = 0: the origin on the surface, the ray tangent there
    if (root_q != T(0)) {
        t0 = (glm::dot(f, f) - r2) / root_q;
        t1 = root_q / a;
    }

    // Back to the caller's units, t 2^(p + pre - q). The exponent can reach twice T's range,
    // so in two exact steps; only a result that is itself subnormal rounds twice.
    const int back = p + pre - q;
    const T up = power_of_two<T>(back / 2), rest = power_of_two<T>(back - back / 2);
    t0 = t0 * up * rest;
    t1 = t1 * up * rest;
    return t0 < t1 ? first_root_after(t0, t1, tmin) : first_root_after(t1, t0, tmin);
}

}  // namespace scaling

//! region intersect_robust_scaled
template <typename T>
std::optional<T> intersect_robust_scaled(const vec3_t<T>& origin, const vec3_t<T>& direction,
                                         const vec3_t<T>& centre, T radius, T tmin = T(0))
{
    using namespace scaling;
    const Bits<T> low = std::bit_cast<Bits<T>>(power_of_two<T>(-kSafe));
    const Bits<T> high = std::bit_cast<Bits<T>>(power_of_two<T>(kSafe));
    const Bits<T> ends = std::max(largest_magnitude_bits(origin), largest_magnitude_bits(centre));
    const vec3_t<T> f = origin - centre;
    const Bits<T> position = std::max(largest_magnitude_bits(f), magnitude_bits(radius));
    const Bits<T> along = largest_magnitude_bits(direction);
    // The usual case: the inputs as they are (NaN's bits are above `high`: rescaled, a miss), for
    // a sphere that is not far and has r >= 2^-kSafe (so that a r^2 >= 2^-120), both tested at
    // once: max(|f_i|, 2^(kFar - kSafe)) <= r 2^kFar.
    const T least = std::max(largest_magnitude(f), power_of_two<T>(kFar<T> - kSafe));
    if (ends < high && position < high && along >= low && along < high &&
        least <= std::fabs(radius) * power_of_two<T>(kFar<T>))
        return intersect_robust(origin, direction, centre, radius, tmin);
    return intersect_rescaled(origin, direction, centre, radius, tmin);
}
//! endregion

}  // namespace raystep
