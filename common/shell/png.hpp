// Encoding an image as a PNG file's bytes (stb_image_write), in memory, so that nothing
// touches the disk until the whole file exists (common/shell/publish.hpp writes it).
// Introduced in chapter 01.
#pragma once

#include <stb/stb_image_write.h>

#include <new>
#include <string>

#include "common/image/image.hpp"

namespace raystep {

// The PNG file's bytes, encoded in memory, so nothing touches the disk until the whole file
// exists.
inline std::string encode_png(const Image& image)
{
    std::string png;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                                   static_cast<std::size_t>(size));
    };
    // The arguments are always valid here, so stb fails only when an allocation does: out
    // of memory, which run_program (common/shell/program.hpp) names as such.
    if (!stbi_write_png_to_func(append, &png, image.width(), image.height(), 3,
                                image.bytes().data(), image.width() * 3))
        throw std::bad_alloc();
    return png;
}

}  // namespace raystep
