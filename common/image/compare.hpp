// How far apart two images of one size are, in sRGB levels. A pixel's difference is the largest
// difference of its three channels; over a whole image, how many pixels differ at all and the
// largest difference, the two figures a program prints beside a shortcut's time.
// Introduced in chapter 08.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#include "common/image/image.hpp"

namespace raystep {

// The largest difference between one channel of two pixels.
inline int pixel_difference(const std::uint8_t* a, const std::uint8_t* b)
{
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int{a[c]} - int{b[c]}));
    return d;
}

struct PixelDifferences {
    std::uint64_t differing = 0;  // pixels with some channel off by a level or more
    int largest = 0;              // the largest difference of any channel, in levels
};

inline PixelDifferences compare_pixels(const Image& a, const Image& b)
{
    if (a.width() != b.width() || a.height() != b.height())
        throw std::logic_error("compare_pixels: the two images differ in size");
    PixelDifferences out;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const int d = pixel_difference(a.pixel(x, y), b.pixel(x, y));
            out.differing += d > 0 ? 1 : 0;
            out.largest = std::max(out.largest, d);
        }
    return out;
}

}  // namespace raystep
