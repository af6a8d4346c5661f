// How far an image is from the reference, in the units a viewer sees: sRGB levels, the 256
// steps of an 8-bit channel after the display encode. Three figures over all pixels, the
// same three over the edge pixels alone (where aliasing lives):
//   rmse        root mean square difference over every channel of every pixel
//   max         the largest difference of any channel
//   share_off   the share of pixels with some channel off by more than one level
// An edge pixel is one whose reference value differs from a neighbour's (left, right, above,
// below) by more than kEdgeLevels in some channel.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "common/image/compare.hpp"
#include "common/image/image.hpp"

namespace raystep {

inline constexpr int kEdgeLevels = 24;

struct ErrorFigures {
    double rmse = 0.0;
    int max = 0;
    double share_off = 0.0;
    std::uint64_t pixels = 0;
};

struct ImageError {
    ErrorFigures all;
    ErrorFigures edges;
};

//! region edge_mask
inline std::vector<bool> edge_mask(const Image& reference)
{
    const int w = reference.width(), h = reference.height();
    std::vector<bool> edge(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), false);
    auto differs = [&](int x, int y, int nx, int ny) {
        return nx >= 0 && ny >= 0 && nx < w && ny < h &&
               pixel_difference(reference.pixel(x, y), reference.pixel(nx, ny)) > kEdgeLevels;
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            edge[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] =
                differs(x, y, x - 1, y) || differs(x, y, x + 1, y) || differs(x, y, x, y - 1) ||
                differs(x, y, x, y + 1);
    return edge;
}
//! endregion

namespace detail {
struct ErrorSums {
    double squares = 0.0;
    int max = 0;
    std::uint64_t off = 0;
    std::uint64_t pixels = 0;

    void add(const std::uint8_t* a, const std::uint8_t* b)
    {
        for (int c = 0; c < 3; ++c) {
            const double d = int{a[c]} - int{b[c]};
            squares += d * d;
        }
        const int largest = pixel_difference(a, b);
        max = std::max(max, largest);
        off += largest > 1 ? 1 : 0;
        ++pixels;
    }
    ErrorFigures figures() const
    {
        if (pixels == 0) return {};
        const double n = static_cast<double>(pixels);
        return {std::sqrt(squares / (3.0 * n)), max, static_cast<double>(off) / n, pixels};
    }
};
}  // namespace detail

//! region image_error
inline ImageError image_error(const Image& image, const Image& reference,
                              const std::vector<bool>& edges)
{
    if (image.width() != reference.width() || image.height() != reference.height())
        throw std::logic_error("image_error: the image and the reference differ in size");
    detail::ErrorSums all, on_edges;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            all.add(image.pixel(x, y), reference.pixel(x, y));
            const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width()) +
                                  static_cast<std::size_t>(x);
            if (edges[i]) on_edges.add(image.pixel(x, y), reference.pixel(x, y));
        }
    }
    return {all.figures(), on_edges.figures()};
}
//! endregion

//! region horizon_mask
// The floor just below the horizon (the screen's middle row, where the floor's plane meets
// the sky at infinity), in the left and right fifths of the image where no sphere stands in
// front of it: where the checker's squares shrink below a pixel.
inline std::vector<bool> horizon_mask(int width, int height)
{
    std::vector<bool> mask(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), false);
    for (int y = height / 2; y < height / 2 + height / 16; ++y)
        for (int x = 0; x < width; ++x)
            mask[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] =
                5 * x < width || 5 * x >= 4 * width;
    return mask;
}
//! endregion

inline ImageError image_error(const Image& image, const Image& reference)
{
    return image_error(image, reference, edge_mask(reference));
}

}  // namespace raystep
