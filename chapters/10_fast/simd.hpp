// The small SIMD wrapper chapter 10 is written against: kLanes floats (or int32s) in one
// value, with GCC/clang vector extensions, and a mask of kLanes lanes. Why this pick
// (docs/10-fast.md, "Which SIMD"): g++ 12 and clang++ 14 both compile the same source,
// arithmetic reads like scalar code, nothing new to install. This file has the types, the
// masks ("any lane set" and the like), the comparisons that make them (an intrinsic with
// AVX-512, where the extensions' own form is slow) and the blend that reads them;
// simd_maths.hpp has the rest of what the extensions lack.
//
// kLanes is one register's width: 16 with AVX-512, 8 with AVX2 (most laptops), 4 below. A
// value twice a register wide would be split in two by the compiler, but the kernel keeps a
// few dozen values live, and AVX2's 16 registers then hold half of what it needs: the rest
// goes to memory and back, and the frame took ten times as long (docs/10-fast.md).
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
typedef std::int32_t intv __attribute__((vector_size(4 * kLanes)));  // object numbers, bit patterns

// Which lanes a test holds for. AVX-512 keeps that as one bit per lane in a mask register:
// its comparisons write one, its blends and masked instructions read one. Elsewhere it is a
// vector whose lanes are 0 or -1, the form SSE's and AVX's comparisons give.
#if defined(__AVX512F__)
struct maskv {
    __mmask16 bits;
};
#else
struct maskv {
    intv lanes;
};
#endif
//! endregion

// Every lane's bit fits the 32-bit masks that movemask returns.
static_assert(kLanes == 4 || kLanes == 8 || kLanes == 16, "one SSE, AVX or AVX-512 register");

inline constexpr std::uint32_t kAllLanes = (1u << kLanes) - 1u;

// v in every lane. Written v - 0, which is v itself for every v: then the compiler broadcasts
// v straight from memory. (0 + v would not do: 0 + -0 is +0, so that addition has to be done
// before the broadcast.)
inline floatv splat(float v) { return v - floatv{}; }

inline intv splat_int(std::int32_t v) { return intv{} + v; }

inline intv bits(floatv v)
{
    intv r{};
    std::memcpy(&r, &v, sizeof r);
    return r;
}

// Bit patterns plus k, lane by lane, wrapping like unsigned integers: one float step up or
// down when k = +-1. (Signed lanes would overflow at -0.0f's pattern, 0x80000000: undefined.)
typedef std::uint32_t bitsv __attribute__((vector_size(4 * kLanes)));
inline intv add_bits(intv b, intv k)
{
    return std::bit_cast<intv>(std::bit_cast<bitsv>(b) + std::bit_cast<bitsv>(k));
}

inline floatv from_bits(intv v)
{
    floatv r{};  // (cppcheck cannot see the loop fill every lane)
    std::memcpy(&r, &v, sizeof r);
    return r;
}

// ---- Masks. and, or and not, lane by lane; one bit per lane (bit i: lane i) and back; and the
// masks with every lane or none.
#if defined(__AVX512F__)
inline maskv operator&(maskv a, maskv b) { return {static_cast<__mmask16>(a.bits & b.bits)}; }
inline maskv operator|(maskv a, maskv b) { return {static_cast<__mmask16>(a.bits | b.bits)}; }
inline maskv operator~(maskv a) { return {static_cast<__mmask16>(~a.bits)}; }
inline std::uint32_t movemask(maskv m) { return m.bits; }
inline maskv from_bitmask(std::uint32_t bits) { return {static_cast<__mmask16>(bits)}; }
#else
inline maskv operator&(maskv a, maskv b) { return {a.lanes & b.lanes}; }
inline maskv operator|(maskv a, maskv b) { return {a.lanes | b.lanes}; }
inline maskv operator~(maskv a) { return {~a.lanes}; }
inline std::uint32_t movemask(maskv m)
{
#if defined(__AVX2__)
    // A set lane is -1, so its sign bit is set: the sign bits, one instruction.
    return static_cast<std::uint32_t>(_mm256_movemask_ps(reinterpret_cast<__m256>(m.lanes)));
#elif defined(__SSE2__)
    return static_cast<std::uint32_t>(_mm_movemask_ps(reinterpret_cast<__m128>(m.lanes)));
#else
    std::uint32_t r = 0;
    for (int i = 0; i < kLanes; ++i) r |= (m.lanes[i] != 0 ? 1u : 0u) << i;
    return r;
#endif
}
inline maskv from_bitmask(std::uint32_t bits)
{
    intv lane_bit{};
    for (int i = 0; i < kLanes; ++i) lane_bit[i] = 1 << i;  // folded to a constant
    return {(splat_int(static_cast<std::int32_t>(bits)) & lane_bit) != 0};
}
#endif
inline maskv& operator&=(maskv& a, maskv b) { return a = a & b; }
inline maskv& operator|=(maskv& a, maskv b) { return a = a | b; }
inline bool any(maskv m) { return movemask(m) != 0; }
inline bool lane_set(maskv m, int lane) { return ((movemask(m) >> lane) & 1u) != 0; }
inline maskv no_lanes() { return from_bitmask(0); }
inline maskv all_lanes() { return from_bitmask(kAllLanes); }

// ---- Comparisons, lane by lane: lt(a, b) is a < b in every lane, and so on (a comparison
// with a NaN holds only for ne). Named functions rather than the vectors' own < and ==: those
// give a vector of 0 and -1, and with AVX-512 GCC then moves every result from a mask register
// into a vector and back (docs/10-fast.md, "Masks"). Each name is defined for floats and for
// whole numbers, and against one number in every lane (lt(t, 0.0f)), from the operator it
// stands for and AVX-512's predicates for that operator.
#if defined(__AVX512F__)
#define RAYSTEP_COMPARE_LANES(name, op, float_predicate, int_predicate)                        \
    inline maskv name(floatv a, floatv b)                                                      \
    {                                                                                          \
        return {_mm512_cmp_ps_mask(reinterpret_cast<__m512>(a), reinterpret_cast<__m512>(b),  \
                                   float_predicate)};                                          \
    }                                                                                          \
    inline maskv name(intv a, intv b)                                                          \
    {                                                                                          \
        return {_mm512_cmp_epi32_mask(reinterpret_cast<__m512i>(a), reinterpret_cast<__m512i>(b), \
                                      int_predicate)};                                         \
    }
#else
#define RAYSTEP_COMPARE_LANES(name, op, float_predicate, int_predicate) \
    inline maskv name(floatv a, floatv b) { return {a op b}; }          \
    inline maskv name(intv a, intv b) { return {a op b}; }
#endif
#define RAYSTEP_COMPARISON(name, op, float_predicate, int_predicate)                      \
    RAYSTEP_COMPARE_LANES(name, op, float_predicate, int_predicate)                        \
    inline maskv name(floatv a, float b) { return name(a, splat(b)); }                     \
    inline maskv name(intv a, std::int32_t b) { return name(a, splat_int(b)); }
RAYSTEP_COMPARISON(lt, <, _CMP_LT_OQ, _MM_CMPINT_LT)
RAYSTEP_COMPARISON(le, <=, _CMP_LE_OQ, _MM_CMPINT_LE)
RAYSTEP_COMPARISON(gt, >, _CMP_GT_OQ, _MM_CMPINT_NLE)
RAYSTEP_COMPARISON(ge, >=, _CMP_GE_OQ, _MM_CMPINT_NLT)
RAYSTEP_COMPARISON(eq, ==, _CMP_EQ_OQ, _MM_CMPINT_EQ)
RAYSTEP_COMPARISON(ne, !=, _CMP_NEQ_UQ, _MM_CMPINT_NE)
#undef RAYSTEP_COMPARISON
#undef RAYSTEP_COMPARE_LANES

// mask ? a : b, lane by lane: one blend.
inline floatv select(maskv mask, floatv a, floatv b)
{
#if defined(__AVX512F__)
    return reinterpret_cast<floatv>(
        _mm512_mask_blend_ps(mask.bits, reinterpret_cast<__m512>(b), reinterpret_cast<__m512>(a)));
#else
    return mask.lanes != 0 ? a : b;
#endif
}

// The same for whole numbers: a blend moves bits, whatever they stand for.
inline intv select(maskv mask, intv a, intv b) { return bits(select(mask, from_bits(a), from_bits(b))); }

// Lanes holding NaN, the one value that is not equal to itself.
inline maskv is_nan(floatv v)
{
    return ne(v, v);
}

inline maskv is_finite(floatv v)
{
    const intv exponent = splat_int(0x7f800000);
    return ne(bits(v) & exponent, exponent);
}

}  // namespace raystep::simd
