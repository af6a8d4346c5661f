// Small windows of several images side by side, magnified with each pixel drawn as an n x n
// block (nearest neighbour: nothing smoothed that the image itself did not smooth). One row
// per window (for the gallery: a sphere's edge, then the floor at the horizon); one column
// per image, in the order given, separated by a dark gap. Each column's name is written above
// it and each row's in its first window, so the picture says which method is which. A row can
// be brightened by a stated factor (the specks, which are faint), and its name says so.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "common/image/image.hpp"
#include "common/image/label.hpp"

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

struct CropColumn {
    const Image* image;
    std::string name;
};

struct CropRow {
    Window window;
    std::string name;
    float gain = 1.0f;  // every value multiplied by this (and clamped), to show faint detail
};

namespace crops_detail {

inline constexpr vec3 kGap{0.08f}, kText{0.92f, 0.92f, 0.88f};

// One window of `image`, magnified, into `out` with its top-left corner at (left, top).
inline void copy_window(Image& out, int left, int top, const Image& image, const CropRow& row, int magnify)
{
    const Window& w = row.window;
    const int x0 = std::clamp(static_cast<int>(w.x * image.width()), 0, std::max(0, image.width() - w.width));
    const int y0 = std::clamp(static_cast<int>(w.y * image.height()), 0, std::max(0, image.height() - w.height));
    for (int y = 0; y < w.height * magnify; ++y)
        for (int x = 0; x < w.width * magnify; ++x) {
            const int sx = std::min(image.width() - 1, x0 + x / magnify);
            const int sy = std::min(image.height() - 1, y0 + y / magnify);
            const std::uint8_t* p = image.pixel(sx, sy);
            out.set(left + x, top + y, vec3(p[0], p[1], p[2]) * (row.gain / 255.0f));
        }
}

}  // namespace crops_detail

inline Image crops(const std::vector<CropColumn>& columns, const std::vector<CropRow>& rows, int magnify)
{
    using namespace crops_detail;
    const int gap = 8;
    const int cell_w = kEdgeWindow.width * magnify, cell_h = kEdgeWindow.height * magnify;
    const int scale = std::max(1, cell_w / 160);
    const int header = (kLabelLineHeight + 2) * scale;
    const int n = static_cast<int>(columns.size()), m = static_cast<int>(rows.size());
    Image out(n * cell_w + (n - 1) * gap, header + m * cell_h + (m - 1) * gap);
    fill_rect(out, 0, 0, out.width(), out.height(), kGap);
    for (int c = 0; c < n; ++c) {
        const std::string& name = columns[static_cast<std::size_t>(c)].name;
        draw_label(out, c * (cell_w + gap) + (cell_w - label_width(name, scale)) / 2, 3 * scale, name, scale, kText);
    }
    for (int r = 0; r < m; ++r) {
        const CropRow& row = rows[static_cast<std::size_t>(r)];
        const int top = header + r * (cell_h + gap);
        for (int c = 0; c < n; ++c)
            copy_window(out, c * (cell_w + gap), top, *columns[static_cast<std::size_t>(c)].image, row, magnify);
        draw_plated_label(out, 4 * scale, top + 4 * scale, row.name, scale, kText, vec3(0.06f, 0.07f, 0.09f));
    }
    return out;
}

}  // namespace raystep
