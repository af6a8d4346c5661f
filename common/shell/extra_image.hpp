// The files a chapter writes beside its main image: for --out DIR/NAME.png, DIR/NAME-WHAT.EXT
// (the image test compares every docs/images/NAME-*.png too). They are handed to publish()
// (common/shell/publish.hpp), which stages them with the main image and the JSON and puts them in
// place together, so a failed write leaves none of them behind.
#pragma once

#include <string>

#include "common/image/image.hpp"

namespace raystep {

inline std::string extra_image_path(const std::string& out, const std::string& what,
                                    const std::string& extension = "png")
{
    const std::string png = ".png";
    const bool has_png = out.size() >= png.size() && out.compare(out.size() - png.size(), png.size(), png) == 0;
    const std::string stem = has_png ? out.substr(0, out.size() - png.size()) : out;
    return stem + "-" + what + "." + extension;
}

struct ExtraFile {
    std::string path;
    std::string bytes;
};

inline ExtraFile extra_png(const std::string& out, const std::string& what, const Image& image)
{
    const std::string path = extra_image_path(out, what);
    return {path, encode_png(image, path)};
}

}  // namespace raystep
