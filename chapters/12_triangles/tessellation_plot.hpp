// The tessellation lab as a picture: error against render time, both on log scales, one point
// per icosphere level, joined in order of level; the RMSE over the sphere's pixels (the figure
// the verdict reads) and, lighter, over the whole image. A vertical line marks the exact
// sphere's render time (its error is 0, which a log scale cannot show) and a horizontal one the
// verdict's threshold: a mesh is as good as the sphere below that line, and costs more than
// the sphere right of the other. The times are measured, so the picture differs from run to
// run. Drawn with the book's plot writer (common/image/svg.hpp).
#pragma once

#include <string>
#include <vector>

namespace raystep {

// What the figure needs of each level (tessellation_curve in tessellation_lab.hpp fills it).
struct TessellationPoint {
    int level = 0;
    int triangles = 0;
    double render_ms = 0.0;
    double sphere_rmse = 0.0;  // sRGB levels, over the sphere's pixels
    double whole_rmse = 0.0;   // over the whole image
};

struct TessellationCurve {
    double exact_ms = 0.0;   // the exact sphere's render time
    double threshold = 0.0;  // the verdict's RMSE, in levels
    std::vector<TessellationPoint> points;
};

// The SVG text (tessellation_plot.cpp).
std::string tessellation_svg(const TessellationCurve& lab);

}  // namespace raystep
