// The small SIMD wrapper chapter 08 is written against: 16 floats (or 16 int32 masks) in one
// value, with GCC/clang vector extensions. Why this pick (docs/08-fast.md, "Which SIMD"):
// g++ 12 and clang++ 14 both compile the same source, arithmetic reads like scalar code,
// nothing new to install, and on a CPU without 512-bit registers the compiler splits each
// value into two AVX (or four SSE) registers by itself. The few operations the extensions
// lack (square root, "any lane set") use an intrinsic when the target has it.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

#if defined(__AVX512F__) || defined(__AVX__)
#include <immintrin.h>
#endif

// Every function on the packet path is inlined into the kernel that calls it: a call would pass
// its 64-byte values through memory.
#define RAYSTEP_HOT [[gnu::always_inline]] inline

namespace raystep::simd {

//! region types
inline constexpr int kLanes = 16;

typedef float floatv __attribute__((vector_size(4 * kLanes)));
typedef std::int32_t maskv __attribute__((vector_size(4 * kLanes)));  // lanes are 0 or -1
//! endregion

static_assert(kLanes == 16, "splat and gather below are written for 16 lanes");

inline floatv splat(float v) { return floatv{v, v, v, v, v, v, v, v, v, v, v, v, v, v, v, v}; }

inline maskv splat_mask(std::int32_t v)
{
    return maskv{v, v, v, v, v, v, v, v, v, v, v, v, v, v, v, v};
}

inline maskv bits(floatv v)
{
    maskv r{};
    std::memcpy(&r, &v, sizeof r);
    return r;
}

// Bit patterns plus k, lane by lane, wrapping like unsigned integers: one float step up or
// down when k = +-1. (Signed lanes would overflow at -0.0f's pattern, 0x80000000: undefined.)
typedef std::uint32_t bitsv __attribute__((vector_size(4 * kLanes)));
inline maskv add_bits(maskv b, maskv k)
{
    return std::bit_cast<maskv>(std::bit_cast<bitsv>(b) + std::bit_cast<bitsv>(k));
}

inline floatv from_bits(maskv v)
{
    floatv r{};  // (cppcheck cannot see the loop fill every lane)
    std::memcpy(&r, &v, sizeof r);
    return r;
}

// mask ? a : b, lane by lane.
inline floatv select(maskv mask, floatv a, floatv b)
{
    return from_bits((mask & bits(a)) | (~mask & bits(b)));
}

inline maskv select(maskv mask, maskv a, maskv b)
{
    return (mask & a) | (~mask & b);
}

inline floatv sqrt(floatv v)
{
#if defined(__AVX512F__)
    return reinterpret_cast<floatv>(_mm512_maskz_sqrt_ps(0xFFFF, reinterpret_cast<__m512>(v)));
#else
    floatv r{};  // (cppcheck cannot see the loop fill every lane)
    for (int i = 0; i < kLanes; ++i) r[i] = __builtin_sqrtf(v[i]);
    return r;
#endif
}

// One bit per lane: bit i is set when lane i is set.
inline std::uint32_t movemask(maskv m)
{
#if defined(__AVX512F__)
    const __m512i v = reinterpret_cast<__m512i>(m);
    return static_cast<std::uint32_t>(_mm512_test_epi32_mask(v, v));
#else
    std::uint32_t r = 0;
    for (int i = 0; i < kLanes; ++i) r |= (m[i] != 0 ? 1u : 0u) << i;
    return r;
#endif
}

// base[index[i]] in lane i; every index must be valid.
inline floatv gather(const float* base, maskv index)
{
#if defined(__AVX512F__)
    return reinterpret_cast<floatv>(
        _mm512_mask_i32gather_ps(_mm512_setzero_ps(), 0xFFFF, reinterpret_cast<__m512i>(index), base, 4));
#else
    floatv r{};  // (cppcheck cannot see the loop fill every lane)
    for (int i = 0; i < kLanes; ++i) r[i] = base[index[i]];
    return r;
#endif
}

inline maskv gather(const std::int32_t* base, maskv index)
{
#if defined(__AVX512F__)
    return reinterpret_cast<maskv>(_mm512_mask_i32gather_epi32(
        _mm512_setzero_si512(), 0xFFFF, reinterpret_cast<__m512i>(index), base, 4));
#else
    maskv r{};
    for (int i = 0; i < kLanes; ++i) r[i] = base[index[i]];
    return r;
#endif
}

// Truncation toward zero, lane by lane (static_cast<int>).
inline maskv to_int(floatv v) { return __builtin_convertvector(v, maskv); }

// table[index[i]] in lane i, for a table of at most 16 entries held in one register (a
// permute: far cheaper than a gather from memory). Indices must be in 0..15.
inline floatv lookup16(const float* table, maskv index)
{
#if defined(__AVX512F__)
    return reinterpret_cast<floatv>(
        _mm512_maskz_permutexvar_ps(0xFFFF, reinterpret_cast<__m512i>(index), _mm512_loadu_ps(table)));
#else
    floatv r{};  // (cppcheck cannot see the loop fill every lane)
    for (int i = 0; i < kLanes; ++i) r[i] = table[index[i] & 15];
    return r;
#endif
}

// The mask whose lane i is set when bit i of `bits` is.
inline maskv from_bitmask(std::uint32_t bits)
{
    const maskv lane_bit{1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024, 2048, 4096, 8192, 16384, 32768};
    return (splat_mask(static_cast<std::int32_t>(bits)) & lane_bit) != 0;
}

inline bool any(maskv m) { return movemask(m) != 0; }

// copysign(magnitude, sign): the bits of |magnitude| with the sign bit of `sign`.
inline floatv copysign(floatv magnitude, floatv sign)
{
    const maskv sign_bit = splat_mask(static_cast<std::int32_t>(0x80000000u));
    return from_bits((bits(magnitude) & ~sign_bit) | (bits(sign) & sign_bit));
}

// Lanes holding NaN, the one value that is not equal to itself.
inline maskv is_nan(floatv v)
{
    return v != v;  // NOLINT(misc-redundant-expression): the comparison is the test
}

inline maskv is_finite(floatv v)
{
    const maskv exponent = splat_mask(0x7f800000);
    return (bits(v) & exponent) != exponent;
}

// 1 / sqrt(v) to about float precision without a division or a square root: the hardware's
// estimate (relative error below 2^-14) and one Newton step y (3 - v y^2) / 2, which squares
// the error. It is not the correctly rounded value, so an image using it may differ from
// chapter 07's by a level here and there (docs/08-fast.md counts the pixels).
inline floatv rsqrt(floatv v)
{
#if defined(__AVX512F__)
    const floatv y = reinterpret_cast<floatv>(_mm512_maskz_rsqrt14_ps(0xFFFF, reinterpret_cast<__m512>(v)));
    return y * (1.5f - (0.5f * v) * (y * y));
#else
    return 1.0f / sqrt(v);
#endif
}

// x^n for a whole number n >= 0 per lane, by squaring: x^32 is five multiplies where std::pow
// works through a logarithm and an exponential. Its rounding differs from std::pow's by a few
// units in the last place.
inline floatv pow_whole(floatv x, maskv n)
{
    floatv result = splat(1.0f);
    while (any(n != 0)) {
        result = select((n & 1) != 0, result * x, result);
        x = x * x;
        n = n >> 1;
    }
    return result;
}

// The same when every lane has the same n: no per-lane choice at all (the bits are the same).
RAYSTEP_HOT floatv pow_whole(floatv x, unsigned n)
{
    floatv result = splat(1.0f);
    for (; n != 0; n >>= 1) {
        if (n & 1u) result = result * x;
        x = x * x;
    }
    return result;
}

// std::min / std::max exactly: min(a, b) = b < a ? b : a, max(a, b) = a < b ? b : a.
inline floatv std_min(floatv a, floatv b) { return select(b < a, b, a); }
inline floatv std_max(floatv a, floatv b) { return select(a < b, b, a); }

}  // namespace raystep::simd
