// The table as a picture: error (RMSE in sRGB levels) against render time, both on log
// scales, where a method that converges as time^-p is a straight line of slope -p. One line
// per pattern through its sample counts; the other methods as single marked points. Drawn
// with the book's plot writer (common/image/svg.hpp).
#pragma once

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "chapters/08_antialiasing/table_lab.hpp"
#include "common/image/svg.hpp"

namespace raystep {

inline std::string_view series_colour(const std::string& label)
{
    static const std::map<std::string, std::string_view> colours{
        {"grid", "#3b6fb6"}, {"stratified", "#d0672a"}, {"halton", "#3c9a4a"},
        {"adaptive", "#8a4fb0"}, {"grid+box", "#6b6b6b"}, {"stratified+box", "#b03a48"},
        {"adaptive+box", "#111111"}};
    const auto it = colours.find(label);
    return it == colours.end() ? std::string_view("#000000") : it->second;
}

// The rows on one series' line: its own, and for stratified and Halton the grid's one-ray
// row too (one ray in the middle of the pixel is where every pattern starts).
inline bool on_line(const TableRow& r, const std::string& label)
{
    return r.method.label() == label ||
           (r.method.samples == 1 && r.method.label() == "grid" && (label == "stratified" || label == "halton"));
}

inline std::string error_time_svg(const std::vector<TableRow>& rows)
{
    double t_lo = 1e300, t_hi = 0, e_lo = 1e300, e_hi = 0;
    for (const TableRow& r : rows) {
        t_lo = std::min(t_lo, r.ms), t_hi = std::max(t_hi, r.ms);
        e_lo = std::min(e_lo, r.error.all.rmse), e_hi = std::max(e_hi, r.error.all.rmse);
    }
    const double w = 640, h = 420, left = 70, right = 170, top = 20, bottom = 50;
    const Axis x = log_axis(std::max(t_lo, 1e-6), std::max(t_hi, 1e-6), left, w - right);
    const Axis y = log_axis(std::max(e_lo, 1e-6), std::max(e_hi, 1e-6), h - bottom, top);
    Svg svg(static_cast<int>(w), static_cast<int>(h), 12);
    // The 1, 2 and 5 of each decade as light grid lines, each labelled.
    for (double v : log_ticks(x)) {
        svg.element("line", {{"x1", x.at(v)}, {"y1", top}, {"x2", x.at(v)}, {"y2", h - bottom}, {"stroke", "#e4e4e4"}});
        svg.text(tick_text(v), {{"x", x.at(v)}, {"y", h - bottom + 16}, {"text-anchor", "middle"}});
    }
    for (double v : log_ticks(y)) {
        svg.element("line", {{"x1", left}, {"y1", y.at(v)}, {"x2", w - right}, {"y2", y.at(v)}, {"stroke", "#e4e4e4"}});
        svg.text(tick_text(v), {{"x", left - 6}, {"y", y.at(v) + 4}, {"text-anchor", "end"}});
    }
    svg.text("render time, ms (log scale)", {{"x", (left + w - right) / 2}, {"y", h - 12}, {"text-anchor", "middle"}});
    const std::string turn = "translate(18," + Svg::number((top + h - bottom) / 2) + ") rotate(-90)";
    svg.text("RMSE, sRGB levels (log scale)", {{"transform", std::string_view(turn)}, {"text-anchor", "middle"}});
    // A line through each pattern's sample counts, a dot per row, and the legend at the right.
    std::vector<std::string> labels;
    for (const TableRow& r : rows)
        if (std::find(labels.begin(), labels.end(), r.method.label()) == labels.end()) labels.push_back(r.method.label());
    int legend = 0;
    for (const std::string& label : labels) {
        const std::string_view colour = series_colour(label);
        std::vector<Point2> line;
        for (const TableRow& r : rows)
            if (on_line(r, label)) line.push_back({x.at(r.ms), y.at(r.error.all.rmse)});
        const std::string corners = Svg::points(line);
        svg.element("polyline", {{"points", std::string_view(corners)}, {"fill", "none"}, {"stroke", colour},
                                 {"stroke-width", 1.5}});
        for (const TableRow& r : rows)
            if (r.method.label() == label)
                svg.element("circle", {{"cx", x.at(r.ms)}, {"cy", y.at(r.error.all.rmse)}, {"r", 4}, {"fill", colour}});
        const double ly = top + 10 + 18 * legend++;
        svg.element("circle", {{"cx", w - right + 16}, {"cy", ly}, {"r", 4}, {"fill", colour}});
        svg.text(label, {{"x", w - right + 26}, {"y", ly + 4}});
    }
    return svg.finish();
}

}  // namespace raystep
