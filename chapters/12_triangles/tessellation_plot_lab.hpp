// The tessellation lab as a picture: error against render time, both on log scales, one point
// per icosphere level, joined in order of level; the RMSE over the sphere's pixels (the figure
// the verdict reads) and, lighter, over the whole image. A vertical line marks the exact
// sphere's render time (its error is 0, which a log scale cannot show) and a horizontal one the
// verdict's threshold: a mesh is as good as the sphere below that line, and costs more than
// the sphere right of the other. The times are measured, so the picture differs from run to
// run. Drawn with the book's plot writer (common/image/svg.hpp).
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/image/svg.hpp"
#include "common/shell/report.hpp"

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

namespace tessellation_plot_detail {

constexpr std::string_view kSphereColour = "#b03a2e", kWholeColour = "#8fa9c8",
                           kExactColour = "#3c9a4a";

struct Frame {
    Axis x, y;
    double w, h, left, right, top, bottom;
};

// Axes wide enough for every point, the exact sphere's time and the threshold.
inline Frame frame_for(const TessellationCurve& lab)
{
    double t_lo = lab.exact_ms;
    double t_hi = t_lo;
    double e_lo = lab.threshold;
    double e_hi = e_lo;
    for (const TessellationPoint& r : lab.points) {
        t_lo = std::min(t_lo, r.render_ms), t_hi = std::max(t_hi, r.render_ms);
        for (const double e : {r.sphere_rmse, r.whole_rmse})
            if (e > 0) e_lo = std::min(e_lo, e), e_hi = std::max(e_hi, e);
    }
    Frame f{{}, {}, 640, 440, 70, 30, 40, 50};
    f.x = log_axis(std::max(t_lo, 1e-3), std::max(t_hi, 1e-3), f.left, f.w - f.right);
    f.y = log_axis(e_lo, e_hi, f.h - f.bottom, f.top);
    return f;
}

inline void draw_axes(Svg& svg, const Frame& f)
{
    for (const double v : log_ticks(f.x)) {
        svg.element("line", {{"x1", f.x.at(v)},
                             {"y1", f.top},
                             {"x2", f.x.at(v)},
                             {"y2", f.h - f.bottom},
                             {"stroke", "#e4e4e4"}});
        svg.text(tick_text(v),
                 {{"x", f.x.at(v)}, {"y", f.h - f.bottom + 16}, {"text-anchor", "middle"}});
    }
    for (const double v : log_ticks(f.y)) {
        svg.element("line", {{"x1", f.left},
                             {"y1", f.y.at(v)},
                             {"x2", f.w - f.right},
                             {"y2", f.y.at(v)},
                             {"stroke", "#e4e4e4"}});
        svg.text(tick_text(v), {{"x", f.left - 6}, {"y", f.y.at(v) + 4}, {"text-anchor", "end"}});
    }
    svg.text("render time of one frame, ms (log scale; the tree's build not counted)",
             {{"x", (f.left + f.w - f.right) / 2}, {"y", f.h - 12}, {"text-anchor", "middle"}});
    const std::string turn =
        "translate(18," + Svg::number((f.top + f.h - f.bottom) / 2) + ") rotate(-90)";
    svg.text("RMSE against the exact sphere, sRGB levels (log)",
             {{"transform", std::string_view(turn)}, {"text-anchor", "middle"}});
}

// The exact sphere's time and the threshold, each labelled at its end.
inline void draw_marks(Svg& svg, const Frame& f, const TessellationCurve& lab, LabelSpace& space)
{
    const double tx = f.x.at(lab.exact_ms), ty = f.y.at(lab.threshold);
    svg.element("line", {{"x1", tx},
                         {"y1", f.top},
                         {"x2", tx},
                         {"y2", f.h - f.bottom},
                         {"stroke", kExactColour},
                         {"stroke-width", 1.5},
                         {"stroke-dasharray", "5,4"}});
    svg.element("line", {{"x1", f.left},
                         {"y1", ty},
                         {"x2", f.w - f.right},
                         {"y2", ty},
                         {"stroke", "#555555"},
                         {"stroke-dasharray", "2,3"}});
    const std::string exact = "exact sphere, ~" + Report::format(lab.exact_ms, 3) + " ms";
    // Low on the line first: no mesh is both that fast and that close, so the corner is empty.
    const double low = f.h - f.bottom - 8, high = f.top + 12,
                 before = tx - 5 - 0.55 * 12 * double(exact.size());
    if (const std::optional<Point2> at =
            space.place(exact, 12, {{tx + 5, low}, {before, low}, {tx + 5, high}, {before, high}}))
        svg.text(exact, {{"x", at->x}, {"y", at->y}, {"fill", kExactColour}});
    const std::string line = Report::format(lab.threshold, 3) + " level: the verdict's threshold";
    const double end =
        f.w - f.right - 0.55 * 11 * double(line.size()) - 4;  // flush with the right end
    if (const std::optional<Point2> at = space.place(
            line, 11, {{end, ty - 5}, {end, ty + 14}, {f.left + 4, ty - 5}, {f.left + 4, ty + 14}}))
        svg.text(line, {{"x", at->x}, {"y", at->y}, {"font-size", 11}, {"fill", "#555555"}});
}

// One series: a line through the levels in order and a dot per level (an error of 0 is left
// out: a log scale has no place for it).
template <typename Error>
std::vector<Point2> draw_series(Svg& svg, const Frame& f, const TessellationCurve& lab, Error error,
                                std::string_view colour)
{
    std::vector<Point2> points;
    for (const TessellationPoint& r : lab.points)
        if (error(r) > 0) points.push_back({f.x.at(r.render_ms), f.y.at(error(r))});
    const std::string corners = Svg::points(points);
    svg.element("polyline", {{"points", std::string_view(corners)},
                             {"fill", "none"},
                             {"stroke", colour},
                             {"stroke-width", 1.5}});
    for (const Point2& p : points)
        svg.element("circle", {{"cx", p.x}, {"cy", p.y}, {"r", 4}, {"fill", colour}});
    return points;
}

}  // namespace tessellation_plot_detail

// The SVG text.
inline std::string tessellation_svg(const TessellationCurve& lab)
{
    using namespace tessellation_plot_detail;
    const Frame f = frame_for(lab);
    Svg svg(static_cast<int>(f.w), static_cast<int>(f.h), 12);
    svg.title("Icospheres of level " +
              std::to_string(lab.points.empty() ? 0 : lab.points.front().level) + " to " +
              std::to_string(lab.points.empty() ? 0 : lab.points.back().level) +
              " against the exact sphere: error against render time");
    draw_axes(svg, f);
    const std::vector<Point2> whole = draw_series(
        svg, f, lab, [](const TessellationPoint& r) { return r.whole_rmse; }, kWholeColour);
    const std::vector<Point2> sphere = draw_series(
        svg, f, lab, [](const TessellationPoint& r) { return r.sphere_rmse; }, kSphereColour);
    // Labels go where no dot and no legend is: block those first, then place the level names.
    LabelSpace space({f.left + 2, f.top + 2, f.w - f.right - 2, f.h - f.bottom - 2});
    for (const std::vector<Point2>* series : {&whole, &sphere})
        for (const Point2& p : *series) space.block(around(p.x, p.y, 5));
    const double lx = f.w - f.right - 200, ly = f.top + 30;
    space.block({lx - 6, ly - 10, lx + 160, ly + 28});
    draw_marks(svg, f, lab, space);
    for (const TessellationPoint& r : lab.points) {
        if (!(r.sphere_rmse > 0)) continue;
        // Appended piece by piece: "L" + a string makes g++ 12 warn falsely (-Wrestrict,
        // GCC bug 105651).
        std::string name = "L";
        name += std::to_string(r.level);
        name += " (" + Report::grouped(std::uint64_t(r.triangles)) + ")";
        const Box dot = around(f.x.at(r.render_ms), f.y.at(r.sphere_rmse), 5);
        if (const std::optional<Point2> at = space.place_beside(name, 11, dot, 4))
            svg.text(name, {{"x", at->x}, {"y", at->y}, {"font-size", 11}});
    }
    // The legend, top right: the sphere's error is the one the verdict reads.
    svg.element("circle", {{"cx", lx}, {"cy", ly}, {"r", 4}, {"fill", kSphereColour}});
    svg.text("over the sphere's pixels", {{"x", lx + 10}, {"y", ly + 4}});
    svg.element("circle", {{"cx", lx}, {"cy", ly + 18}, {"r", 4}, {"fill", kWholeColour}});
    svg.text("over the whole image", {{"x", lx + 10}, {"y", ly + 22}});
    return svg.finish();
}

}  // namespace raystep
