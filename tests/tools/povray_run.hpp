// Running POV-Ray for tests/tools/povray_compare.cpp: the runner the bench uses too
// (chapters/10_fast/bench/povray_run.hpp: the folder, the command line, the statistics), and the
// PNG it wrote, decoded.
#pragma once

#include <stb/stb_image.h>

#include <memory>
#include <string>

#include "chapters/10_fast/bench/povray_run.hpp"
#include "common/image/image.hpp"
#include "common/shell/errors.hpp"

namespace raystep {

// The PNG POV-Ray wrote, decoded to 8-bit RGB.
inline Image read_png(const std::string& path)
{
    int w = 0, h = 0, channels = 0;
    const std::unique_ptr<unsigned char, void (*)(void*)> pixels(stbi_load(path.c_str(), &w, &h, &channels, 3),
                                                                 stbi_image_free);
    if (!pixels) throw IoError("cannot decode " + path + ": " + stbi_failure_reason());
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const unsigned char* p = pixels.get() + 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                                                         static_cast<std::size_t>(x));
            image.set_bytes(x, y, p[0], p[1], p[2]);
        }
    return image;
}

}  // namespace raystep
