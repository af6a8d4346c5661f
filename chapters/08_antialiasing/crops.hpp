// Small windows of several images side by side, magnified with each pixel drawn as an n x n
// block (nearest neighbour: nothing smoothed that the image itself did not smooth). One row
// per window (for the gallery: a sphere's edge, then the floor at the horizon); one column
// per image, in the order given, separated by a dark gap.
#pragma once

#include <algorithm>
#include <vector>

#include "common/image/image.hpp"

namespace raystep {

struct Window {
    float x, y;  // the top-left corner, as a fraction of the image's width and height
    int width, height;
};

//! region crop_windows
inline constexpr Window kEdgeWindow{285.0f / 640.0f, 268.0f / 480.0f, 40, 30};
inline constexpr Window kHorizonWindow{560.0f / 640.0f, 236.0f / 480.0f, 40, 30};
inline constexpr Window kSpecksWindow{150.0f / 320.0f, 70.0f / 240.0f, 40, 30};  // two rows of specks
//! endregion

inline Image crops(const std::vector<const Image*>& images, const std::vector<Window>& windows,
                   int magnify)
{
    const int gap = 8;
    const int cell_w = kEdgeWindow.width * magnify, cell_h = kEdgeWindow.height * magnify;
    const int columns = static_cast<int>(images.size());
    const int rows = static_cast<int>(windows.size());
    Image out(columns * cell_w + (columns - 1) * gap, rows * cell_h + (rows - 1) * gap);
    const vec3 gap_colour(0.08f);
    for (int y = 0; y < out.height(); ++y)
        for (int x = 0; x < out.width(); ++x) out.set(x, y, gap_colour);
    for (int row = 0; row < rows; ++row) {
        const Window& w = windows[static_cast<std::size_t>(row)];
        for (int column = 0; column < columns; ++column) {
            const Image& image = *images[static_cast<std::size_t>(column)];
            const int x0 = std::clamp(static_cast<int>(w.x * image.width()), 0, std::max(0, image.width() - w.width));
            const int y0 = std::clamp(static_cast<int>(w.y * image.height()), 0, std::max(0, image.height() - w.height));
            for (int y = 0; y < cell_h; ++y)
                for (int x = 0; x < cell_w; ++x) {
                    const int sx = std::min(image.width() - 1, x0 + x / magnify);
                    const int sy = std::min(image.height() - 1, y0 + y / magnify);
                    const std::uint8_t* p = image.pixel(sx, sy);
                    out.set(column * (cell_w + gap) + x, row * (cell_h + gap) + y,
                            vec3(p[0], p[1], p[2]) / 255.0f);
                }
        }
    }
    return out;
}

}  // namespace raystep
