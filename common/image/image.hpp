// An 8-bit RGB image in memory: the buffer every chapter draws into. Encoding it as a PNG
// file is the program shell's job (common/shell/publish.hpp).
// Introduced in chapter 01.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/maths/vec.hpp"

namespace raystep {

// A colour channel in [0, 1] to a byte, rounding to nearest.
inline std::uint8_t to_byte(float channel)
{
    const float clamped = channel < 0.0f ? 0.0f : (channel > 1.0f ? 1.0f : channel);
    // clamped >= 0, so adding 0.5 and truncating rounds to nearest (the check warns about
    // negative values, which cannot occur here).
    return static_cast<std::uint8_t>(clamped * 255.0f + 0.5f);  // NOLINT(bugprone-incorrect-roundings)
}

// A NaN colour is a bug upstream, and a silent black pixel would hide it, so it stops the
// program.
inline void refuse_nan(int x, int y, const vec3& colour)
{
    if (std::isnan(colour.r) || std::isnan(colour.g) || std::isnan(colour.b))
        throw std::logic_error("NaN colour at pixel (" + std::to_string(x) + ", " +
                               std::to_string(y) + ")");
}

class Image {
public:
    Image(int width, int height)
        : width_(width), height_(height),
          rgb_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3, 0)
    {
    }

    // Colours are display values in [0, 1], clamped; NaN is refused.
    void set(int x, int y, vec3 colour)
    {
        refuse_nan(x, y, colour);
        set_bytes(x, y, to_byte(colour.r), to_byte(colour.g), to_byte(colour.b));
    }

    // The same with the bytes already worked out (chapter 07 reads them from a table).
    void set_bytes(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b)
    {
        std::uint8_t* p = &rgb_[offset(x, y)];
        p[0] = r;
        p[1] = g;
        p[2] = b;
    }

    const std::uint8_t* pixel(int x, int y) const { return &rgb_[offset(x, y)]; }
    int width() const { return width_; }
    int height() const { return height_; }
    const std::vector<std::uint8_t>& bytes() const { return rgb_; }
    // Row y's bytes, RGB RGB ..., for a renderer that writes whole runs of pixels at once
    // (chapter 10): the caller keeps within the row and writes only bytes, so no NaN can land.
    std::uint8_t* row(int y) { return &rgb_[offset(0, y)]; }

private:
    std::size_t offset(int x, int y) const
    {
        return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                static_cast<std::size_t>(x)) * 3;
    }

    int width_;
    int height_;
    std::vector<std::uint8_t> rgb_;
};

}  // namespace raystep
