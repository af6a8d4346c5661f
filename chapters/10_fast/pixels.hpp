// The last step of a packet: 16 linear colours to sRGB bytes, written into the image, exactly
// the bytes chapter 07 writes. The sRGB curve is worked out in SIMD arithmetic, close enough
// that a byte is certain unless the value lies within a hair of a step between two bytes;
// those few lanes take common/image/image.hpp's exact table, one at a time.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "chapters/10_fast/lanes3.hpp"
#include "common/image/image.hpp"

namespace raystep::fast {

class PixelWriter {
public:
    explicit PixelWriter(bool packed) : packed_(packed)
    {
        for (int e = -9; e <= 0; ++e) two_to_5e_12_[e + 9] = static_cast<float>(std::exp2(5.0 * e / 12.0));
    }

    // Lanes 0 .. lanes-1 of `colour` become pixels x0 .. x0+lanes-1 of row y. A NaN lane (a
    // bug upstream) goes through Image::set, which refuses it.
    RAYSTEP_HOT void write(int x0, int y, int lanes, const V3& colour, Image& image) const
    {
        const bool nan = simd::any(simd::is_nan(colour.x) | simd::is_nan(colour.y) | simd::is_nan(colour.z));
        if (!packed_ || nan || srgb_.max_span() > 1) {
            for (int l = 0; l < lanes; ++l)
                image.set(x0 + l, y, srgb_.display({colour.x[l], colour.y[l], colour.z[l]}));
            return;
        }
        // Each lane's three bytes in the low bytes of one word; the words' first three bytes
        // laid end to end are the row's RGB bytes.
        const intv rgb = bytes(colour.x) | (bytes(colour.y) << 8) | (bytes(colour.z) << 16);
        std::uint8_t* row = image.row(y) + 3 * static_cast<std::ptrdiff_t>(x0);
#if defined(__AVX512VBMI__)
        // One byte shuffle drops every fourth byte; one masked store writes 3 * lanes bytes.
        const __m512i keep3 = _mm512_set_epi8(
            0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 62, 61, 60, 58, 57, 56, 54, 53, 52, 50,
            49, 48, 46, 45, 44, 42, 41, 40, 38, 37, 36, 34, 33, 32, 30, 29, 28, 26, 25, 24, 22, 21,
            20, 18, 17, 16, 14, 13, 12, 10, 9, 8, 6, 5, 4, 2, 1, 0);
        const __m512i packed = _mm512_maskz_permutexvar_epi8(~0ull, keep3, reinterpret_cast<__m512i>(rgb));
        _mm512_mask_storeu_epi8(row, (1ull << (3 * lanes)) - 1, packed);
#else
        std::uint8_t packed[4 * kLanes];
        for (int l = 0; l < kLanes; ++l) {
            const std::int32_t word = rgb[l];  // (a vector lane has no address of its own)
            std::memcpy(packed + 3 * static_cast<std::ptrdiff_t>(l), &word, 4);
        }
        std::memcpy(row, packed, static_cast<std::size_t>(3 * lanes));
#endif
    }

    // A packet whose every lane is one colour, as write() writes it, worked out once: a packet
    // that sees nothing but the background is then a copy of these bytes (write_uniform).
    // Not usable for a NaN colour, which write() refuses, or without packed writes.
    struct Uniform {
        std::uint8_t bytes[3 * kLanes] = {};
        bool usable = false;
    };
    Uniform uniform(const vec3& colour) const
    {
        Uniform u;
        if (!packed_ || std::isnan(colour.r) || std::isnan(colour.g) || std::isnan(colour.b)) return u;
        Image scratch(kLanes, 1);
        write(0, 0, kLanes, splat(colour), scratch);
        std::memcpy(u.bytes, scratch.row(0), sizeof u.bytes);
        u.usable = true;
        return u;
    }
    void write_uniform(int x0, int y, int lanes, const Uniform& u, Image& image) const
    {
        std::memcpy(image.row(y) + 3 * static_cast<std::ptrdiff_t>(x0), u.bytes, static_cast<std::size_t>(3 * lanes));
    }

    // to_byte(encode_srgb(v)) for 16 lanes, without a table lookup per lane (two gathers per
    // channel took a sixth of a frame). Below the knee, encode_srgb's own operations: exact.
    // Above it, c = 2^e m with m in [1, 2), so c^(1/2.4) = 2^(5e/12) m^(5/12): the first factor
    // from a 09-entry table in one register (e is -9 to 0 there), the second a polynomial,
    // within 2e-6 of it. The byte's level is then known to within kMargin; a lane that close to
    // a step between two bytes takes the exact table instead (a band 0.004 of a level wide at
    // each step: a fraction of a percent of the channels).
    //! region srgb_bytes
    RAYSTEP_HOT intv bytes(floatv v) const
    {
        const floatv c = simd::select(simd::lt(v, 0.0f), simd::splat(0.0f),
                                      simd::select(simd::gt(v, 1.0f), simd::splat(1.0f), v));
        const maskv linear = simd::le(c, 0.0031308f);
        const intv low = simd::to_int((12.92f * c) * 255.0f + 0.5f);  // to_byte's steps exactly

        const intv b = simd::bits(c);
        const intv e = (b >> 23) - 127;
        const floatv t = simd::from_bits((b & 0x007fffff) | 0x3f800000) - 1.5f;  // m - 1.5, exact
        using simd::fma;
        const floatv t2 = t * t;
        const floatv m_5_12 = fma(fma(fma(simd::splat(0.00514348829f), t, simd::splat(-0.0106514301f)), t2,
                                      fma(simd::splat(0.0224526934f), t, simd::splat(-0.0638610572f))),
                                  t2, fma(simd::splat(0.32890445f), t, simd::splat(1.18405235f)));
        const floatv scale = simd::lookup16(two_to_5e_12_, simd::select(linear, simd::splat_int(9), e + 9));
        const floatv level = fma(scale * m_5_12, simd::splat(1.055f * 255.0f), simd::splat(0.5f - 0.055f * 255.0f));
        intv high = simd::to_int(level);
        const maskv unsure = ~linear & simd::ne(simd::to_int(level - kMargin), simd::to_int(level + kMargin));
        for (std::uint32_t m = simd::movemask(unsure); m != 0; m &= m - 1) {
            const int l = std::countr_zero(m);
            high[l] = srgb_.byte(c[l]);
        }
        return simd::select(linear, low, high);
    }
    //! endregion

private:
    // How far the level may be from to_byte's: the polynomial's 2e-6 of 255 levels, and a few
    // roundings, with room to spare (a test compares every float in [0, 1] with the table).
    static constexpr float kMargin = 2e-3f;

    bool packed_;
    SrgbTable srgb_;
    alignas(64) float two_to_5e_12_[16] = {};  // 2^(5e/12) at e + 9, for e = -9 .. 0
};

}  // namespace raystep::fast
