// Where adaptive sampling spent its rays: one pixel of the map per pixel of the image, dark
// blue where a pixel kept its one ray, through red and orange, to pale yellow where it got the
// most (the colour steps with the rounds of refinement, chapters/08_antialiasing/adaptive.hpp).
// Its legend, drawn into the top-left corner (the sky, where every pixel keeps its one ray),
// gives each colour's number of rays.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "chapters/08_antialiasing/adaptive.hpp"
#include "common/image/image.hpp"
#include "common/image/label.hpp"

namespace raystep {

inline vec3 heat_colour(int round)
{
    static const std::array<vec3, 5> ramp{vec3(0.05f, 0.06f, 0.22f), vec3(0.55f, 0.10f, 0.45f),
                                          vec3(0.90f, 0.30f, 0.12f), vec3(0.98f, 0.70f, 0.15f),
                                          vec3(1.00f, 0.97f, 0.75f)};
    return ramp[static_cast<std::size_t>(round < 0 ? 0 : round > 4 ? 4 : round)];
}

inline Image heat_map(const AdaptiveStats& stats, int width, int height, int rounds)
{
    Image map(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int rays = stats.rays[static_cast<std::size_t>(y * width + x)];
            int round = 0;
            while (round < rounds && rays >= rays_after_round(round + 1)) ++round;
            map.set(x, y, heat_colour(round));
        }
    std::vector<LegendEntry> legend;
    for (int round = 0; round <= rounds; ++round)
        legend.push_back({heat_colour(round), std::to_string(rays_after_round(round))});
    const int scale = label_scale(width);
    draw_legend(map, 4 * scale, 4 * scale, "camera rays a pixel:", legend, scale, vec3(0.95f), vec3(0.32f));
    return map;
}

}  // namespace raystep
