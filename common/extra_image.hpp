// Where a chapter writes an extra image beside its main one: for --out DIR/NAME.png it is
// DIR/NAME-WHAT.png (the image test compares every docs/images/NAME-*.png too).
#pragma once

#include <string>

namespace raystep {

inline std::string extra_image_path(const std::string& out, const std::string& what)
{
    const std::string png = ".png";
    const bool has_png = out.size() >= png.size() && out.compare(out.size() - png.size(), png.size(), png) == 0;
    const std::string stem = has_png ? out.substr(0, out.size() - png.size()) : out;
    return stem + "-" + what + ".png";
}

}  // namespace raystep
