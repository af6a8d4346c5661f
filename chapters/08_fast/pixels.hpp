// The last step of a packet: 16 linear colours to sRGB bytes, written into the image. The
// bytes come from common/image/srgb_table.hpp's table, for 16 lanes at once (a bucket and one
// comparison per channel), so they are exactly the bytes chapter 07 writes.
#pragma once

#include <cstdint>
#include <cstring>

#include "chapters/08_fast/lanes3.hpp"
#include "common/image/image.hpp"
#include "common/image/srgb_table.hpp"

namespace raystep::fast {

class PixelWriter {
public:
    explicit PixelWriter(bool packed) : packed_(packed) {}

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
        const maskv rgb = bytes(colour.x) | (bytes(colour.y) << 8) | (bytes(colour.z) << 16);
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
            std::memcpy(packed + 3 * l, &word, 4);
        }
        std::memcpy(row, packed, static_cast<std::size_t>(3 * lanes));
#endif
    }

private:
    // SrgbTable::byte for 16 lanes: clamp, bucket, one comparison.
    RAYSTEP_HOT maskv bytes(floatv v) const
    {
        const floatv c = simd::select(v < 0.0f, simd::splat(0.0f), simd::select(v > 1.0f, simd::splat(1.0f), v));
        const maskv bucket = simd::to_int(c * static_cast<float>(SrgbTable::kBuckets));
        const maskv k = simd::gather(srgb_.first_table(), bucket);
        return k - (simd::gather(srgb_.step_table(), k + 1) <= c);  // a true mask is -1
    }

    bool packed_;
    SrgbTable srgb_;
};

}  // namespace raystep::fast
