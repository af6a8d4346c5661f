// encode_srgb (common/srgb.hpp) costs a std::pow per channel, the most expensive step of a
// cheap pixel. Its 8-bit result only changes at 255 linear values, so we find those once and
// look each channel up in a small table instead. The bytes are exactly those of
// to_byte(encode_srgb(c)), which only assumes that this function never decreases as c grows
// (tests/test_reflections.cpp checks it around every step and at random values).
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "common/image.hpp"
#include "common/srgb.hpp"
#include "common/vec.hpp"

namespace raystep {

class SrgbTable {
public:
    SrgbTable()
    {
        // steps_[k] (k = 1..255): the smallest float c >= 0 whose byte is at least k, found by
        // bisection on the bit patterns (ordered like the values for c >= 0).
        steps_[0] = -INFINITY;
        for (int k = 1; k < 256; ++k) {
            std::uint32_t lo = 0, hi = std::bit_cast<std::uint32_t>(1.0f);
            while (lo < hi) {
                const std::uint32_t mid = lo + (hi - lo) / 2;
                if (byte_of(std::bit_cast<float>(mid)) >= k) hi = mid;
                else lo = mid + 1;
            }
            steps_[static_cast<std::size_t>(k)] = std::bit_cast<float>(lo);
        }
        for (std::size_t i = 0; i < bucket_start_.size(); ++i) {
            const float first = std::bit_cast<float>(static_cast<std::uint32_t>(
                (i + (std::bit_cast<std::uint32_t>(kSmallest) >> 16)) << 16));
            int b = 0;
            while (b < 255 && steps_[static_cast<std::size_t>(b) + 1] <= first) ++b;
            bucket_start_[i] = static_cast<std::uint8_t>(b);
        }
    }

    static int byte_of(float linear) { return to_byte(encode_srgb(linear)); }

    // The byte of one linear channel: how many steps it has reached. The float's top bits (its
    // exponent and 7 bits of mantissa) pick a bucket less than 1 % wide, whose first byte is
    // stored; at most a step or two lie inside a bucket, and a comparison or two settle them.
    std::uint8_t byte(float linear) const
    {
        if (!(linear >= kSmallest)) return 0;  // below the first step, negative or NaN
        if (linear >= 1.0f) return 255;
        int b = bucket_start_[bucket(linear)];
        while (b < 255 && steps_[static_cast<std::size_t>(b) + 1] <= linear) ++b;
        return static_cast<std::uint8_t>(b);
    }

    // What Image::set takes: the byte as a display value (to_byte(k / 255) is k again). NaN
    // passes through, so that Image::set still stops on it.
    vec3 display(const vec3& linear) const
    {
        if (std::isnan(linear.r) || std::isnan(linear.g) || std::isnan(linear.b)) return linear;
        return vec3(byte(linear.r), byte(linear.g), byte(linear.b)) * (1.0f / 255.0f);
    }

private:
    // 2^-13: every linear value below it is byte 0 (the first step is near 1.5e-4).
    static constexpr float kSmallest = 0x1p-13f;
    static constexpr std::size_t kBuckets = std::size_t{13} * 128;  // [2^-13, 1): 13 octaves, 128 buckets each

    static std::size_t bucket(float linear)
    {
        return (std::bit_cast<std::uint32_t>(linear) >> 16) - (std::bit_cast<std::uint32_t>(kSmallest) >> 16);
    }

    std::array<float, 256> steps_{};
    std::array<std::uint8_t, kBuckets> bucket_start_{};
};

}  // namespace raystep
