// An 8-bit RGB image in memory: the buffer every chapter draws into, and how a linear colour
// becomes its bytes (to_byte; from chapter 05 on through the sRGB curve, encode_srgb, and
// SrgbTable, its exact table). Encoding the image as a PNG file is the program shell's job
// (common/shell/publish.hpp).
// Introduced in chapter 01.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/maths/vec.hpp"

namespace raystep {

// A colour channel in [0, 1] to a byte, rounding to nearest.
inline std::uint8_t to_byte(float channel)
{
    const float clamped = channel < 0.0f ? 0.0f : (channel > 1.0f ? 1.0f : channel);
    // clamped >= 0, so adding 0.5 and truncating rounds to nearest (the check warns about
    // negative values, which cannot occur here).
    return static_cast<std::uint8_t>(clamped * 255.0f + 0.5f);  // NOLINT(bugprone-incorrect-roundings)
}

// A NaN colour is a bug upstream, and a silent black pixel would hide it, so it stops the
// program.
inline void refuse_nan(int x, int y, const vec3& colour)
{
    if (std::isnan(colour.r) || std::isnan(colour.g) || std::isnan(colour.b))
        throw std::logic_error("NaN colour at pixel (" + std::to_string(x) + ", " +
                               std::to_string(y) + ")");
}

class Image {
public:
    Image(int width, int height)
        : width_(width), height_(height),
          rgb_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3, 0)
    {
    }

    // Colours are display values in [0, 1], clamped; NaN is refused.
    void set(int x, int y, vec3 colour)
    {
        refuse_nan(x, y, colour);
        set_bytes(x, y, to_byte(colour.r), to_byte(colour.g), to_byte(colour.b));
    }

    // The same with the bytes already worked out (chapter 07 reads them from a table).
    void set_bytes(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b)
    {
        std::uint8_t* p = &rgb_[offset(x, y)];
        p[0] = r;
        p[1] = g;
        p[2] = b;
    }

    const std::uint8_t* pixel(int x, int y) const { return &rgb_[offset(x, y)]; }
    int width() const { return width_; }
    int height() const { return height_; }
    const std::vector<std::uint8_t>& bytes() const { return rgb_; }
    // Row y's bytes, RGB RGB ..., for a renderer that writes whole runs of pixels at once
    // (chapter 10): the caller keeps within the row and writes only bytes, so no NaN can land.
    std::uint8_t* row(int y) { return &rgb_[offset(0, y)]; }

private:
    std::size_t offset(int x, int y) const
    {
        return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                static_cast<std::size_t>(x)) * 3;
    }

    int width_;
    int height_;
    std::vector<std::uint8_t> rgb_;
};

// ---- Encoding linear light for the screen (chapter 05). The renderer adds light linearly; a PNG's 8 bits
// are meant to be read through the sRGB curve (IEC 61966-2-1:1999), which spends more codes
// on dark tones, where the eye tells them apart. docs/05-shading.md shows the difference.
//
// SrgbTable (chapter 07): the last step of every pixel, linear colour -> sRGB -> 8 bits,
// without a std::pow per channel (the most expensive step of a cheap pixel).
// to_byte(encode_srgb(c)) is a staircase of 256 steps: this table holds, for each byte k, the
// smallest linear value that gives at least k, found once by bisection over the float bit
// patterns of [0, 1] with the very functions every chapter uses, so its bytes are exactly
// theirs (it only assumes that the curve never decreases). A channel's byte is then read from a
// bucket of [0, 1] and at most one comparison. Chapter 07 uses it one pixel at a time; chapter
// 10 for the few lanes its arithmetic cannot be sure of (chapters/10_fast/pixels.hpp);
// tests/unit/common/image/test_srgb_table.cpp and
// tests/unit/chapters/10_fast/test_srgb_bytes.cpp check it around every step.

//! region encode_srgb
inline float encode_srgb(float linear)
{
    const float c = linear < 0.0f ? 0.0f : (linear > 1.0f ? 1.0f : linear);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}
//! endregion

inline vec3 encode_srgb(const vec3& linear)
{
    return {encode_srgb(linear.r), encode_srgb(linear.g), encode_srgb(linear.b)};
}

class SrgbTable {
public:
    SrgbTable()
    {
        step_[0] = -INFINITY;
        for (int k = 1; k < 256; ++k) {
            std::uint32_t lo = 0, hi = std::bit_cast<std::uint32_t>(1.0f);  // byte(hi) = 255
            while (lo < hi) {
                const std::uint32_t mid = lo + (hi - lo) / 2;
                if (byte_of(std::bit_cast<float>(mid)) >= k) hi = mid;
                else lo = mid + 1;
            }
            step_[k] = std::bit_cast<float>(lo);
        }
        step_[256] = INFINITY;
        // first_[b]: the byte of the smallest value in bucket b = [b, b+1) / kBuckets.
        for (int b = 0; b <= kBuckets; ++b) first_[b] = static_cast<std::uint8_t>(search(static_cast<float>(b) / kBuckets));
        // The curve is steepest at the knee (c = 0.0031308), ~3300 bytes per unit there: a
        // bucket of 1/4096 spans at most one step, so one comparison finishes the lookup.
        for (int b = 0; b < kBuckets; ++b) max_span_ = std::max(max_span_, first_[b + 1] - first_[b]);
    }

    static int byte_of(float linear) { return to_byte(encode_srgb(linear)); }

    // What byte_of() returns, for any linear value (clamped like encode_srgb; NaN gives 0):
    // the bucket gives the byte at its start, and a bucket holds at most a step or two.
    int byte(float linear) const
    {
        const float c = linear > 0.0f ? (linear < 1.0f ? linear : 1.0f) : 0.0f;
        int k = first_[static_cast<int>(c * static_cast<float>(kBuckets))];
        k += static_cast<int>(step_[k + 1] <= c);  // no branch: which way it goes is a coin toss
        if (max_span_ > 1)                          // never, for this curve (see the constructor)
            while (step_[k + 1] <= c) ++k;
        return k;
    }

    // The same by bisection over all 256 steps, for the table's own construction and tests.
    int search(float linear) const
    {
        int k = 0;
        for (int half = 128; half > 0; half /= 2)
            if (step_[k + half] <= linear) k += half;
        return k;
    }

    float step(int k) const { return step_[k]; }
    int max_span() const { return max_span_; }  // most steps in one bucket

    // The value Image::set turns back into byte k: k/255 lands within a rounding of k.
    static float display_of(int k) { return static_cast<float>(k) / 255.0f; }

    static constexpr int kBuckets = 4096;

    // Image::set's input for a linear colour; NaN stays NaN so Image::set still refuses it.
    vec3 display(const vec3& linear) const
    {
        auto one = [&](float c) { return std::isnan(c) ? c : display_of(byte(c)); };
        return {one(linear.r), one(linear.g), one(linear.b)};
    }

    // Pixel (x, y) of `image` set to what image.set(x, y, display(linear)) writes, without
    // the trip from byte to float and back; NaN is refused the same way.
    void set_pixel(Image& image, int x, int y, const vec3& linear) const
    {
        refuse_nan(x, y, linear);
        const auto b = [&](float c) { return static_cast<std::uint8_t>(byte(c)); };
        image.set_bytes(x, y, b(linear.r), b(linear.g), b(linear.b));
    }

private:
    float step_[257];
    std::uint8_t first_[kBuckets + 1];
    int max_span_ = 0;
};

}  // namespace raystep
