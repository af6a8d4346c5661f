// The highlight's power, (r.e)^shininess, for 16 lanes, with chapter 07's bits
// (common/shading/phong.hpp's power()): by the same squarings where the shininess is whole and
// below 256, all lanes at once; by std::pow lane by lane elsewhere, as chapter 07 calls it,
// except far down a highlight's tail, where that power is surely 0. As a shortcut, a whole
// shininess up to kSquaredBelow is squared too: x^n by squarings rounds about n times in
// relative terms (each squaring doubles the error it is given), so below 1024 it is within
// about 6e-5 of std::pow's x^n, far less than a level of the highlight it scales.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include "chapters/10_fast/lanes3.hpp"
#include "common/shading/phong.hpp"

namespace raystep::fast {

inline constexpr float kSquaredBelow = 1024.0f;  // the squarings shortcut's bound

// common/shading/phong.hpp's squares_to, with the bound as a parameter: a whole n below it.
inline bool squares_to(float n, float below) { return n >= 0.0f && n < below && n == std::floor(n); }

// The same for 16 lanes; below 256, where chapter 07's power() squares rather than calling std::pow.
inline maskv squares_to(floatv n, float below = 256.0f)
{
    return simd::ge(n, 0.0f) & simd::lt(n, below) & simd::eq(__builtin_convertvector(simd::to_int(n), floatv), n);
}

// x^n in the `shiny` lanes (x > 0 there), 0 elsewhere. With `squarings`, whole exponents below
// `squared_below` (256, or kSquaredBelow with the shortcut) are squared for all lanes at once,
// unrolled when the whole scene has one (`one_n`, or -1). The other lanes call chapter 07's
// power(), but not where x is at or below cut(), the lanes' underflow_cut (simd_maths.hpp):
// there the power is 0, one compare for 16 lanes.
template <typename Cut>
RAYSTEP_HOT floatv highlight_power(floatv x, floatv n, maskv shiny, bool squarings, float squared_below, int one_n,
                                   Cut&& cut)
{
    floatv result = simd::splat(0.0f);
    maskv by_lane = shiny;  // the lanes left to chapter 07's power(), one at a time
    if (squarings) {
        if (one_n >= 0) {
            result = simd::pow_whole(simd::select(shiny, x, simd::splat(0.0f)), static_cast<unsigned>(one_n));
            by_lane = simd::no_lanes();
        } else {
            const maskv whole = shiny & squares_to(n, squared_below);
            result = simd::pow_whole(simd::select(whole, x, simd::splat(0.0f)),
                                     simd::select(whole, simd::to_int(n), simd::splat_int(0)));
            by_lane = shiny & ~whole;
        }
    }
    if (!simd::any(by_lane)) return result;
    const maskv tail = by_lane & simd::le(x, cut());
    result = simd::select(tail, simd::splat(0.0f), result);
    for (std::uint32_t m = simd::movemask(by_lane & ~tail); m != 0; m &= m - 1) {
        const int l = std::countr_zero(m);
        // chapter 07's, lane by lane; 0 without the call where its answer is surely 0
        result[l] = simd::surely_underflows(x[l], n[l]) ? 0.0f : raystep::power(x[l], n[l]);
    }
    return result;
}

}  // namespace raystep::fast
