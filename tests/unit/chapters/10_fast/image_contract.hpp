// What chapter 10's tests compare images with: a camera of a given size, the pixels where two
// images differ and by how much, and the contract chapter 10 keeps with the scalar renderers
// (chapters 07 and 09): at most one level, on at most 0.05 % of pixels.
#pragma once

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>

#include "common/camera/camera.hpp"
#include "common/image/image.hpp"

namespace raystep::fast_test {

inline Camera camera_of(int width, int height)
{
    Camera c;
    c.width = width;
    c.height = height;
    return c;
}

struct Diff {
    int worst = 0;        // largest difference in any channel
    std::size_t off = 0;  // pixels with any channel different
};

inline Diff compare(const Image& a, const Image& b)
{
    Diff d;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            int worst = 0;
            for (int k = 0; k < 3; ++k)
                worst = std::max(worst, std::abs(int(a.pixel(x, y)[k]) - int(b.pixel(x, y)[k])));
            d.worst = std::max(d.worst, worst);
            d.off += worst > 0 ? 1 : 0;
        }
    return d;
}

inline void check_within_contract(const Image& reference, const Image& image)
{
    const Diff d = compare(reference, image);
    INFO("pixels that differ: " << d.off << ", largest difference " << d.worst);
    CHECK(d.worst <= 1);
    CHECK(static_cast<double>(d.off) <= 0.0005 * reference.width() * reference.height());
}

}  // namespace raystep::fast_test
