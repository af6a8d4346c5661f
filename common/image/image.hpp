// An 8-bit RGB image and its PNG output (stb_image_write, written atomically).
#pragma once

#include <stb/stb_image_write.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/shell/atomic_file.hpp"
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

class Image {
public:
    Image(int width, int height)
        : width_(width), height_(height),
          rgb_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3, 0)
    {
    }

    // Colours are display values in [0, 1], clamped. A NaN colour is a bug upstream, and
    // a silent black pixel would hide it, so it stops the program.
    void set(int x, int y, vec3 colour)
    {
        if (std::isnan(colour.r) || std::isnan(colour.g) || std::isnan(colour.b))
            throw std::logic_error("NaN colour at pixel (" + std::to_string(x) + ", " +
                                   std::to_string(y) + ")");
        std::uint8_t* p = &rgb_[offset(x, y)];
        p[0] = to_byte(colour.r);
        p[1] = to_byte(colour.g);
        p[2] = to_byte(colour.b);
    }

    const std::uint8_t* pixel(int x, int y) const { return &rgb_[offset(x, y)]; }
    int width() const { return width_; }
    int height() const { return height_; }
    const std::vector<std::uint8_t>& bytes() const { return rgb_; }
    // Row y's bytes, RGB RGB ..., for a renderer that writes whole runs of pixels at once
    // (chapter 08): the caller keeps within the row and writes only bytes, so no NaN can land.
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

// The PNG file's bytes, encoded in memory, so nothing touches the disk until the whole file
// exists. `path` only names the file in the error message.
inline std::string encode_png(const Image& image, const std::string& path)
{
    std::string png;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                                   static_cast<std::size_t>(size));
    };
    if (!stbi_write_png_to_func(append, &png, image.width(), image.height(), 3,
                                image.bytes().data(), image.width() * 3))
        throw IoError("cannot encode " + printable(path) + " as PNG");
    return png;
}

inline void write_png(const Image& image, const std::string& path)
{
    write_file_atomically(path, encode_png(image, path));
}

}  // namespace raystep
