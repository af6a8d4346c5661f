// The files a chapter writes beside its main image: for --out DIR/NAME.png, DIR/NAME-WHAT.EXT
// (the image test compares every docs/images/NAME-*.png too). A chapter names them before
// its work (check_outputs, common/shell/publish.hpp) and hands their bytes to publish(), which
// writes them with the main image and the JSON.
// Introduced in chapter 01.
#pragma once

#include <string>

#include "common/image/image.hpp"
#include "common/shell/png.hpp"

namespace raystep {

// DIR/NAME.png and "linear.png" -> DIR/NAME-linear.png (a --out without .png keeps its name).
inline std::string beside_out(const std::string& out, const std::string& what)
{
    const std::string png = ".png";
    const bool has_png = out.size() >= png.size() && out.compare(out.size() - png.size(), png.size(), png) == 0;
    return (has_png ? out.substr(0, out.size() - png.size()) : out) + "-" + what;
}

struct ExtraFile {
    std::string path;
    std::string bytes;
};

inline ExtraFile extra_png(const std::string& out, const std::string& what, const Image& image)
{
    const std::string path = beside_out(out, what + ".png");
    return {path, encode_png(image)};
}

}  // namespace raystep
