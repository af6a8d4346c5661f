// Encoding an image as a PNG file's bytes (stb_image_write), in memory, so that nothing
// touches the disk until the whole file exists (common/shell/publish.hpp writes it).
// Introduced in chapter 01.
#pragma once

#include <stb/stb_image_write.h>

#include <string>

#include "common/image/image.hpp"
#include "common/shell/errors.hpp"

namespace raystep {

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

}  // namespace raystep
