// encode_srgb (common/srgb.hpp) costs a std::pow per channel, the most expensive step of a
// cheap pixel. Its 8-bit result only changes at 255 linear values, so we find those once and
// look each channel up with eight comparisons instead. The bytes are exactly those of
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
    }

    static int byte_of(float linear) { return to_byte(encode_srgb(linear)); }

    // The byte of one linear channel: how many steps it has reached. A binary search whose
    // steps add 0 or `half` without a branch, since neighbouring pixels rarely agree on them.
    std::uint8_t byte(float linear) const
    {
        std::size_t i = 0;
        for (std::size_t half = 128; half > 0; half /= 2)
            i += static_cast<std::size_t>(steps_[i + half] <= linear) * half;
        return static_cast<std::uint8_t>(i);
    }

    // What Image::set takes: the byte as a display value (to_byte(k / 255) is k again). NaN
    // passes through, so that Image::set still stops on it.
    vec3 display(const vec3& linear) const
    {
        if (std::isnan(linear.r) || std::isnan(linear.g) || std::isnan(linear.b)) return linear;
        return vec3(byte(linear.r), byte(linear.g), byte(linear.b)) * (1.0f / 255.0f);
    }

private:
    std::array<float, 256> steps_{};
};

}  // namespace raystep
