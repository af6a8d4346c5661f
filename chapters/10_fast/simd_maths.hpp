// The arithmetic on packets that chapter 10 needs and the vector extensions lack or do slowly
// (simd.hpp has the types, the masks and the comparisons): square roots and the estimate of
// 1/sqrt, compress and expand, gathers and permutes, fused multiply-adds, whole powers and when a power surely underflows, rounding down, min and max,
// each with an intrinsic where the target has one and a plain loop elsewhere.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "chapters/10_fast/simd.hpp"

namespace raystep::simd {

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

// The lanes of v that m selects, packed to the front in lane order (stream compaction: how the
// rays a packet sends on are queued without a gap); the other lanes are 0. AVX-512 has it as one
// instruction; elsewhere, a loop.
inline floatv compress(maskv m, floatv v)
{
#if defined(__AVX512F__)
    return reinterpret_cast<floatv>(_mm512_maskz_compress_ps(m.bits, reinterpret_cast<__m512>(v)));
#else
    floatv r{};
    int k = 0;
    for (int i = 0; i < kLanes; ++i)
        if (lane_set(m, i)) r[k++] = v[i];
    return r;
#endif
}
inline intv compress(maskv m, intv v) { return bits(compress(m, from_bits(v))); }

// compress undone: the first lanes of v spread out, in lane order, to the lanes m selects; the
// other lanes are 0. AVX-512's vpexpandd; elsewhere, a loop.
inline intv expand(maskv m, intv v)
{
#if defined(__AVX512F__)
    return reinterpret_cast<intv>(_mm512_maskz_expand_epi32(m.bits, reinterpret_cast<__m512i>(v)));
#else
    intv r{};
    int k = 0;
    for (int i = 0; i < kLanes; ++i)
        if (lane_set(m, i)) r[i] = v[k++];
    return r;
#endif
}

inline floatv expand(maskv m, floatv v) { return from_bits(expand(m, bits(v))); }

// 0, 1, ..., kLanes - 1: each lane's own number.
inline intv lane_numbers()
{
    intv n;
    for (int l = 0; l < kLanes; ++l) n[l] = l;
    return n;
}

// base[index[i]] in lane i; every index must be valid.
inline floatv gather(const float* base, intv index)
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

// The same for a table of whole numbers.
inline intv gather(const std::int32_t* base, intv index)
{
#if defined(__AVX512F__)
    return reinterpret_cast<intv>(_mm512_mask_i32gather_epi32(_mm512_setzero_si512(), 0xFFFF,
                                                              reinterpret_cast<__m512i>(index), base, 4));
#elif defined(__AVX2__)
    return reinterpret_cast<intv>(_mm256_i32gather_epi32(base, reinterpret_cast<__m256i>(index), 4));
#else
    intv r{};
    for (int i = 0; i < kLanes; ++i) r[i] = base[index[i]];
    return r;
#endif
}

// base[index[i]] = v[i] in the lanes of m, which must name different entries. AVX-512's
// vscatterdps and vpscatterdd; elsewhere, a loop.
template <typename T, typename V>
inline void scatter_by_lane(T* base, intv index, maskv m, V v)
{
    for (int i = 0; i < kLanes; ++i)
        if (lane_set(m, i)) base[index[i]] = v[i];
}
inline void scatter(float* base, intv index, maskv m, floatv v)
{
#if defined(__AVX512F__)
    _mm512_mask_i32scatter_ps(base, m.bits, reinterpret_cast<__m512i>(index), reinterpret_cast<__m512>(v), 4);
#else
    scatter_by_lane(base, index, m, v);
#endif
}
inline void scatter(std::int32_t* base, intv index, maskv m, intv v)
{
#if defined(__AVX512F__)
    _mm512_mask_i32scatter_epi32(base, m.bits, reinterpret_cast<__m512i>(index), reinterpret_cast<__m512i>(v), 4);
#else
    scatter_by_lane(base, index, m, v);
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
inline intv to_int(floatv v) { return __builtin_convertvector(v, intv); }

// table[index[i]] in lane i, for a table of at most 16 entries held in one register (a
// permute: far cheaper than a gather from memory). Indices must be in 0..15.
inline floatv lookup16(const float* table, intv index)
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

// table[index[i]] in lane i, from a table of `entries` floats: a permute (lookup16) where the
// table is padded to exactly 16 entries, a gather where it is longer.
inline floatv look_up(const float* table, std::size_t entries, intv index)
{
    return entries == 16 ? lookup16(table, index) : gather(table, index);
}

// copysign(magnitude, sign): the bits of |magnitude| with the sign bit of `sign`.
inline floatv copysign(floatv magnitude, floatv sign)
{
    const intv sign_bit = splat_int(static_cast<std::int32_t>(0x80000000u));
    return from_bits((bits(magnitude) & ~sign_bit) | (bits(sign) & sign_bit));
}

// 1 / sqrt(v) to about float precision without a division or a square root: the hardware's
// estimate (relative error below 2^-14) and one Newton step y (3 - v y^2) / 2, which squares
// the error. It is not the correctly rounded value, so an image using it may differ from
// chapter 07's by a level here and there (docs/10-fast.md counts the pixels).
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

//! region surely_underflows
// Whether x^n (0 < x < 1, n > 0) is so small that std::pow returns 0: a float rounds anything
// below 2^-150 to 0, so n log2(x) <= -151 is enough, with room for pow's own rounding. With
// x = m 2^e (m in [0.5, 1)), log2(x) <= e + 2 (m - 1) / ((m + 1) ln 2), since ln(m) <=
// 2 (m - 1) / (m + 1) for m <= 1 (the two are equal at 1, and ln grows faster below it). A
// shininess of 300 puts the cut at x ~ 0.705: a highlight's tail, where pow takes its slow path
// for results that underflow.
inline bool surely_underflows(float x, float n)
{
    if (!(x > 0.0f && x < 1.0f && n > 0.0f)) return false;
    int e = 0;
    const double m = std::frexp(static_cast<double>(x), &e);
    const double log2_above = e + 2.0 * (m - 1.0) / ((m + 1.0) * 0.69314718055994530942);
    return static_cast<double>(n) * log2_above <= -151.0;
}

// The same question for 16 lanes at once, as one compare: x^n (n > 0) is at most 2^-152, so
// std::pow's 0 by surely_underflows's reasoning, for every x at or below this cut, the largest
// float not above 2^(-152 / n). 0 (no x in (0, 1) is cut) for n <= 0 or a NaN.
inline float underflow_cut(float n)
{
    if (!(n > 0.0f)) return 0.0f;
    const double cut = std::exp2(-152.0 / static_cast<double>(n));
    const float rounded = static_cast<float>(cut);
    return static_cast<double>(rounded) > cut ? std::nextafter(rounded, 0.0f) : rounded;
}
//! endregion

// x^n for a whole number n >= 0 per lane, by squaring: x^32 is five multiplies where std::pow
// works through a logarithm and an exponential. Its rounding differs from std::pow's by a few
// units in the last place.
inline floatv pow_whole(floatv x, intv n)
{
    floatv result = splat(1.0f);
    while (any(ne(n, 0))) {
        result = select(ne(n & 1, 0), result * x, result);
        x = x * x;
        n = n >> 1;
    }
    return result;
}

// The same when every lane has the same n: no per-lane choice at all (the bits are the same).
// The first eight bits are unrolled into one step each: n is the same for every packet, so
// each step's branches go the same way every time, where a loop would count and exit per
// call (3 % of the bench frame). Bits above those (no material here has one) take a loop.
RAYSTEP_HOT floatv pow_whole(floatv x, unsigned n)
{
    floatv result = splat(1.0f);
#pragma GCC unroll 8
    for (int bit = 0; bit < 8; ++bit) {
        if ((n >> bit) & 1u) result = result * x;
        if ((n >> bit) > 1u) x = x * x;  // squared only while a higher bit is left
    }
    for (unsigned rest = n >> 8; rest != 0; rest >>= 1) {
        if (rest & 1u) result = result * x;
        if (rest > 1u) x = x * x;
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

// std::min / std::max exactly: min(a, b) = b < a ? b : a, max(a, b) = a < b ? b : a. (Written
// with the vectors' own < and ?:, which the compiler turns into x86's min and max.)
inline floatv std_min(floatv a, floatv b) { return b < a ? b : a; }
inline floatv std_max(floatv a, floatv b) { return a < b ? b : a; }

}  // namespace raystep::simd
