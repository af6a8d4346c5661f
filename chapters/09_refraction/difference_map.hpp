// Where two renders of one scene differ, as a picture: the first image in dim grey, and every
// pixel that differs in a colour for how much, from yellow (one sRGB level) to red (six or
// more), with its legend in the top-left corner. Chapter 09 draws it for Fresnel's exact form
// against Schlick's.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "common/image/compare.hpp"
#include "common/image/image.hpp"
#include "common/image/label.hpp"

namespace raystep {

// The colour of a pixel that differs by d >= 1 sRGB levels: yellow at 1, red at 6 and more.
inline void difference_bytes(int d, std::uint8_t* rgb)
{
    const int step = std::min(d, 6) - 1;  // 0 .. 5
    rgb[0] = 255;
    rgb[1] = static_cast<std::uint8_t>(230 - 46 * step);
    rgb[2] = 40;
}

// "same" in the image's grey, then 1 .. 6+ levels.
inline void draw_difference_legend(Image& map)
{
    std::vector<LegendEntry> legend{{vec3(0.33f), "same"}};
    for (int d = 1; d <= 6; ++d) {
        std::uint8_t rgb[3];
        difference_bytes(d, rgb);
        legend.push_back({vec3(rgb[0], rgb[1], rgb[2]) / 255.0f, d == 6 ? "6+" : std::to_string(d)});
    }
    const int scale = label_scale(map.width());
    draw_legend(map, 4 * scale, 4 * scale, "sRGB levels apart:", legend, scale);
}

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
            std::uint8_t rgb[3];
            difference_bytes(d, rgb);
            map.set_bytes(x, y, rgb[0], rgb[1], rgb[2]);
        }
    draw_difference_legend(map);
    return map;
}

}  // namespace raystep
