// The small SIMD wrapper chapter 08 is written against: kLanes floats (or kLanes int32 masks)
// in one value, with GCC/clang vector extensions. Why this pick (docs/08-fast.md, "Which
// SIMD"): g++ 12 and clang++ 14 both compile the same source, arithmetic reads like scalar
// code, nothing new to install. The few operations the extensions lack (square root, "any
// lane set") use an intrinsic when the target has it.
//
// kLanes is one register's width: 16 with AVX-512, 8 with AVX2 (most laptops), 4 below. A
// value twice a register wide would be split in two by the compiler, but the kernel keeps a
// few dozen values live, and AVX2's 16 registers then hold half of what it needs: the rest
// goes to memory and back, and the frame took ten times as long (docs/08-fast.md).
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

#if defined(__AVX512F__) || defined(__AVX2__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

// Every function on the packet path is inlined into the kernel that calls it: a call would pass
// its values through memory.
#define RAYSTEP_HOT [[gnu::always_inline]] inline

namespace raystep::simd {

//! region types
#if defined(__AVX512F__)
inline constexpr int kLanes = 16;
#elif defined(__AVX2__)
inline constexpr int kLanes = 8;
#else
inline constexpr int kLanes = 4;  // SSE2 (every x86-64), or NEON on ARM
#endif

typedef float floatv __attribute__((vector_size(4 * kLanes)));
typedef std::int32_t maskv __attribute__((vector_size(4 * kLanes)));  // lanes are 0 or -1
//! endregion

// Every lane's bit fits the 32-bit masks that movemask returns.
static_assert(kLanes == 4 || kLanes == 8 || kLanes == 16, "one SSE, AVX or AVX-512 register");

inline constexpr std::uint32_t kAllLanes = (1u << kLanes) - 1u;

inline floatv splat(float v) { return floatv{} + v; }

inline maskv splat_mask(std::int32_t v) { return maskv{} + v; }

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

// mask ? a : b, lane by lane. Written as the vectors' own ?: rather than as and/or on the
// lanes' bits: with AVX-512 the compiler can then blend by a comparison's mask register
// without first widening it into a vector (the kernel came out 90 instructions shorter).
inline floatv select(maskv mask, floatv a, floatv b)
{
    return mask != 0 ? a : b;
}

inline maskv select(maskv mask, maskv a, maskv b)
{
    return mask != 0 ? a : b;
}

inline floatv sqrt(floatv v)
{
#if defined(__AVX512F__)
    return reinterpret_cast<floatv>(_mm512_maskz_sqrt_ps(0xFFFF, reinterpret_cast<__m512>(v)));
#elif defined(__AVX2__)
    return reinterpret_cast<floatv>(_mm256_sqrt_ps(reinterpret_cast<__m256>(v)));
#elif defined(__SSE2__)
    return reinterpret_cast<floatv>(_mm_sqrt_ps(reinterpret_cast<__m128>(v)));
#else
    floatv r{};  // (cppcheck cannot see the loop fill every lane)
    // A negative lane (a ray that misses) is NaN without a call: sqrtf would set errno.
    for (int i = 0; i < kLanes; ++i) r[i] = v[i] >= 0.0f ? __builtin_sqrtf(v[i]) : __builtin_nanf("");
    return r;
#endif
}

// One bit per lane: bit i is set when lane i is set.
inline std::uint32_t movemask(maskv m)
{
#if defined(__AVX512F__)
    const __m512i v = reinterpret_cast<__m512i>(m);
    return static_cast<std::uint32_t>(_mm512_test_epi32_mask(v, v));
#elif defined(__AVX2__)
    // A set lane is -1, so its sign bit is set: the sign bits, one instruction.
    return static_cast<std::uint32_t>(_mm256_movemask_ps(reinterpret_cast<__m256>(m)));
#elif defined(__SSE2__)
    return static_cast<std::uint32_t>(_mm_movemask_ps(reinterpret_cast<__m128>(m)));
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
#elif defined(__AVX2__)
    return reinterpret_cast<floatv>(_mm256_i32gather_ps(base, reinterpret_cast<__m256i>(index), 4));
#else
    floatv r{};  // (cppcheck cannot see the loop fill every lane)
    for (int i = 0; i < kLanes; ++i) r[i] = base[index[i]];
    return r;
#endif
}

// a * b + c with one rounding where the target has fused multiply-adds (the compiler fuses
// nothing by itself here: -ffp-contract=off), else two.
inline floatv fma(floatv a, floatv b, floatv c)
{
#if defined(__AVX512F__)
    return reinterpret_cast<floatv>(_mm512_fmadd_ps(reinterpret_cast<__m512>(a), reinterpret_cast<__m512>(b), reinterpret_cast<__m512>(c)));
#elif defined(__AVX2__) && defined(__FMA__)
    return reinterpret_cast<floatv>(_mm256_fmadd_ps(reinterpret_cast<__m256>(a), reinterpret_cast<__m256>(b), reinterpret_cast<__m256>(c)));
#else
    return a * b + c;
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
#elif defined(__AVX2__)
    // Two permutes of eight entries each, and per lane the one its index's bit 3 picks.
    const __m256i i = reinterpret_cast<__m256i>(index);
    const __m256 upper = _mm256_castsi256_ps(_mm256_slli_epi32(i, 28));  // bit 3 -> the sign bit
    return reinterpret_cast<floatv>(_mm256_blendv_ps(_mm256_permutevar8x32_ps(_mm256_loadu_ps(table), i),
                                                     _mm256_permutevar8x32_ps(_mm256_loadu_ps(table + 8), i), upper));
#else
    floatv r{};  // (cppcheck cannot see the loop fill every lane)
    for (int i = 0; i < kLanes; ++i) r[i] = table[index[i] & 15];
    return r;
#endif
}

// The mask whose lane i is set when bit i of `bits` is.
inline maskv from_bitmask(std::uint32_t bits)
{
    maskv lane_bit{};
    for (int i = 0; i < kLanes; ++i) lane_bit[i] = 1 << i;  // folded to a constant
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
#elif defined(__AVX2__)
    // AVX's (and SSE's) estimate is coarser (relative error below 1.5 * 2^-12); one Newton
    // step still takes it to within a few units in the last place.
    const floatv y = reinterpret_cast<floatv>(_mm256_rsqrt_ps(reinterpret_cast<__m256>(v)));
    return y * (1.5f - (0.5f * v) * (y * y));
#elif defined(__SSE2__)
    const floatv y = reinterpret_cast<floatv>(_mm_rsqrt_ps(reinterpret_cast<__m128>(v)));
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

// Rounding down, lane by lane, with std::floor's bits (NaN and infinities stay as they are).
// (The masked AVX-512 form: GCC 12 warns about the unmasked one's undefined source.)
inline floatv floor(floatv v)
{
#if defined(__AVX512F__)
    return reinterpret_cast<floatv>(
        _mm512_maskz_roundscale_ps(0xFFFF, reinterpret_cast<__m512>(v), _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC));
#elif defined(__AVX2__)
    return reinterpret_cast<floatv>(_mm256_floor_ps(reinterpret_cast<__m256>(v)));
#else
    floatv r{};  // (SSE2 has no rounding instruction; cppcheck cannot see the loop fill every lane)
    for (int i = 0; i < kLanes; ++i) r[i] = __builtin_floorf(v[i]);
    return r;
#endif
}

// std::min / std::max exactly: min(a, b) = b < a ? b : a, max(a, b) = a < b ? b : a.
inline floatv std_min(floatv a, floatv b) { return select(b < a, b, a); }
inline floatv std_max(floatv a, floatv b) { return select(a < b, b, a); }

}  // namespace raystep::simd
