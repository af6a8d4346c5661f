// Progressive refinement: while the camera rests, frame k is drawn through a different point
// of every pixel and the frames are averaged, so a still view converges to the anti-aliased
// picture of chapter 08 and any motion starts again from one sample.
//
// The points are chapter 08's stratified pattern (chapters/08_antialiasing/patterns.hpp) of
// 4 x 4 cells, one offset per frame for the whole picture; its cells are visited in the order
// of Bayer's 4 x 4 dither matrix (B. E. Bayer, "An optimum method for two-level rendition of
// continuous-tone pictures", 1973), so that every prefix of a cycle is spread over the pixel.
// Frame 0 takes the pixel's corner, chapter 10's ray, and draws chapter 10's image.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "chapters/08_antialiasing/patterns.hpp"
#include "chapters/10_fast/renderer.hpp"
#include "chapters/11_live/look_camera.hpp"
#include "common/image/image.hpp"

namespace raystep::live {

inline constexpr int kCells = 16;  // one cycle of the pattern: 4 x 4 cells

//! region pass_offset
// Where in the pixel pass k's ray goes.
inline Offset pass_offset(int pass)
{
    if (pass == 0) return {0.0f, 0.0f};
    static constexpr std::array<int, kCells> kBayer{0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5};
    const int cycle = (pass - 1) / kCells, step = (pass - 1) % kCells;
    int cell = 0;
    while (kBayer[static_cast<std::size_t>(cell)] != step) ++cell;
    std::vector<Offset> cells;
    Random random = pixel_random(0, 0, cycle);  // the same offsets for every pixel of a frame
    pixel_offsets(Pattern::stratified, kCells, random, cells);
    return cells[static_cast<std::size_t>(cell)];
}
//! endregion

// The focal length in pixels for a screen `width` wide: the seed's 255 scales with the width,
// as common/camera/camera.hpp's focal() does.
inline float focal_pixels(float focal, int width) { return focal * static_cast<float>(width) / 640.0f; }

//! region camera_table
// The camera-space table for rays through `offset` of every pixel, normalised once here: a
// unit direction plus an offset is no longer unit length. At offset (0, 0) and the seed's
// focal length it is chapter 10's table, bit for bit.
inline fast::DirectionTableSoA camera_table(int width, int height, float focal, Offset offset)
{
    fast::DirectionTableSoA table(Camera{.width = 1, .height = 1});  // one entry, refilled below
    table.stride = (width + fast::kLanes - 1) / fast::kLanes * fast::kLanes;
    const std::size_t n = static_cast<std::size_t>(table.stride) * static_cast<std::size_t>(height);
    table.x.assign(n, 0.0f);
    table.y.assign(n, 0.0f);
    table.z.assign(n, 1.0f);
    const float f = focal_pixels(focal, width);
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const vec3 through{static_cast<float>(i - width / 2), static_cast<float>(j - height / 2), f};
            const vec3 d = glm::normalize(through + vec3(offset.u, offset.v, 0.0f));  // + 0 changes no bit
            const std::size_t k = static_cast<std::size_t>(j * table.stride + i);
            table.x[k] = d.x;
            table.y[k] = d.y;
            table.z[k] = d.z;
        }
    return table;
}
//! endregion

//! region accumulator
// The running average of the frames drawn since the camera last moved, in linear light. The
// renderer hands over sRGB bytes, so each byte is decoded back to the light it stands for
// (the sRGB curve's inverse, IEC 61966-2-1:1999, one entry of a 256-entry table), the light
// is summed, and the average is encoded again with the bytes chapter 07 writes. Averaging the
// bytes themselves would darken every edge between bright and dark: docs/11-live.md
// measures by how much.
class Accumulator {
public:
    Accumulator(int width, int height)
        : sums_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3, 0.0f)
    {
        for (int b = 0; b < 256; ++b) light_[static_cast<std::size_t>(b)] = static_cast<float>(decode_srgb(b));
    }

    static double decode_srgb(int byte)
    {
        const double c = byte / 255.0;
        return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    }

    // Motion starts again at every frame, so these two are cheap: clear() only forgets, and
    // the first frame is kept as bytes, a copy, and turned into light only when a second frame
    // comes to be averaged with it. (Clearing and summing a moving view's every frame cost about
    // half a millisecond of a 640x480 frame.)
    void clear() { frames_ = 0; }

    void add(const Image& frame)
    {
        const std::vector<std::uint8_t>& bytes = frame.bytes();
        if (frames_ == 0) {
            first_ = bytes;
        } else {
            if (frames_ == 1)
                for (std::size_t i = 0; i < sums_.size(); ++i) sums_[i] = light_[first_[i]];
            for (std::size_t i = 0; i < sums_.size(); ++i) sums_[i] += light_[bytes[i]];
        }
        ++frames_;
    }

    int frames() const { return frames_; }

    // The average, encoded, into `out` (of the same size).
    void develop(Image& out) const
    {
        const float scale = 1.0f / static_cast<float>(frames_);
        for (int y = 0; y < out.height(); ++y) {
            std::uint8_t* row = out.row(y);
            const std::size_t at = static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width()) * 3;
            for (std::size_t i = 0; i < static_cast<std::size_t>(out.width()) * 3; ++i) {
                const float sum = frames_ == 1 ? light_[first_[at + i]] : sums_[at + i];
                row[i] = static_cast<std::uint8_t>(srgb_.byte(sum * scale));
            }
        }
    }

private:
    std::vector<float> sums_;          // valid from the second frame on
    std::vector<std::uint8_t> first_;  // the first frame's bytes
    std::array<float, 256> light_{};
    SrgbTable srgb_;
    int frames_ = 0;
};
//! endregion

}  // namespace raystep::live
