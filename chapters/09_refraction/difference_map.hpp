// Where two renders of one scene differ, as a picture: the first image in dim grey, and every
// pixel that differs in a colour for how much, from yellow (one sRGB level) to red (six or
// more). Chapter 09 draws it for Fresnel's exact form against Schlick's.
#pragma once

#include <algorithm>
#include <cstdint>

#include "common/image/compare.hpp"
#include "common/image/image.hpp"

namespace raystep {

inline Image difference_map(const Image& a, const Image& b)
{
    Image map(a.width(), a.height());
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const std::uint8_t* p = a.pixel(x, y);
            const int d = pixel_difference(p, b.pixel(x, y));
            if (d == 0) {
                const auto grey = static_cast<std::uint8_t>((int{p[0]} + int{p[1]} + int{p[2]}) / 9);
                map.set_bytes(x, y, grey, grey, grey);
                continue;
            }
            const int step = std::min(d, 6) - 1;  // 0 .. 5
            map.set_bytes(x, y, 255, static_cast<std::uint8_t>(230 - 46 * step), 40);
        }
    return map;
}

}  // namespace raystep
