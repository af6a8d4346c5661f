// The plot of error against run time, as SVG: one panel per case family, one point per method
// and precision at (ns per call, median relative error of t). The two families that carry the
// lesson (the chapter-02 scene, unit spheres far away) are drawn large, the others small, all
// on the same axes; a ring marks a method that gets more than 1 % of the family's rays wrong.
// The times are measured, so the plot differs from run to run.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "chapters/03_algebraic_vs_geometric/families_lab.hpp"
#include "chapters/03_algebraic_vs_geometric/judging_lab.hpp"
#include "chapters/03_algebraic_vs_geometric/methods.hpp"
#include "common/image/svg.hpp"

namespace raystep {

namespace plot {

inline constexpr std::string_view kFloatColour = "#e8731a", kDoubleColour = "#2f6db5";
inline constexpr std::string_view kWrongColour = "#d62728";

// Method k is drawn as shape k (circle, square, triangle, diamond, star, cross, then again).
inline void marker(Svg& svg, int method, double x, double y, double size, std::string_view fill,
                   std::string_view stroke)
{
    const int shape = method % 6;
    if (shape == 0) {
        svg.element("circle", {{"cx", x}, {"cy", y}, {"r", 4.2 * size}, {"fill", fill}, {"stroke", stroke}});
        return;
    }
    // The other shapes as polygons: corners at (radius, angle) around the point.
    static const std::vector<std::vector<std::pair<double, double>>> corners = {
        {},
        {{5.0, 45}, {5.0, 135}, {5.0, 225}, {5.0, 315}},
        {{5.6, 270}, {5.6, 30}, {5.6, 150}},
        {{5.4, 0}, {5.4, 90}, {5.4, 180}, {5.4, 270}},
        {{6.2, 270}, {2.6, 306}, {6.2, 342}, {2.6, 18}, {6.2, 54}, {2.6, 90}, {6.2, 126}, {2.6, 162}, {6.2, 198}, {2.6, 234}},
        {{5.8, 45}, {2.0, 90}, {5.8, 135}, {2.0, 180}, {5.8, 225}, {2.0, 270}, {5.8, 315}, {2.0, 0}},
    };
    std::string outline;
    for (const auto& [radius, degrees] : corners[static_cast<std::size_t>(shape)]) {
        const double a = degrees * 3.14159265358979 / 180.0;
        outline += Svg::number(x + radius * size * std::cos(a)) + "," + Svg::number(y + radius * size * std::sin(a)) + " ";
    }
    svg.element("polygon", {{"points", std::string_view(outline)}, {"fill", fill}, {"stroke", stroke}});
}

struct Panel {
    double x, y, w, h;  // the plotting area
    double ns_max;      // the time axis runs from 0 to this
    double size;        // markers and text: 1 small, larger for the lesson panels
};

inline constexpr double kZeroBand = 18.0;  // below the area: errors of exactly 0

inline double y_of(const Panel& p, double error)
{
    if (error == 0.0) return p.y + p.h + kZeroBand * p.size / 2 + 2;
    const double l = std::clamp(std::log10(std::max(error, 1e-300)), -17.0, 0.0);
    return p.y + p.h - (l + 17.0) / 17.0 * p.h;
}

inline void axes(Svg& svg, const Panel& p, const std::string& title, bool own_time_axis)
{
    const double font = 11 * p.size;
    svg.text(title, {{"x", p.x}, {"y", p.y - 7}, {"font-weight", "bold"}, {"font-size", font + 1}});
    if (own_time_axis)
        svg.text("its own time axis", {{"x", p.x + p.w}, {"y", p.y - 7}, {"text-anchor", "end"},
                                       {"fill", kWrongColour}, {"font-size", font}});
    svg.element("rect", {{"x", p.x}, {"y", p.y}, {"width", p.w}, {"height", p.h}, {"fill", "#f7f7f4"}, {"stroke", "#999"}});
    const double band = kZeroBand * p.size;
    svg.element("rect", {{"x", p.x}, {"y", p.y + p.h + 2}, {"width", p.w}, {"height", band - 4},
                         {"fill", "#ececec"}, {"stroke", "#999"}, {"stroke-dasharray", "3,2"}});
    svg.text("exact", {{"x", p.x - 4}, {"y", y_of(p, 0.0) + 4}, {"text-anchor", "end"}, {"font-size", font}});
    for (int e = -16; e <= 0; e += 4) {
        const double y = y_of(p, std::pow(10.0, e));
        svg.element("line", {{"x1", p.x}, {"x2", p.x + p.w}, {"y1", y}, {"y2", y}, {"stroke", "#ddd"}});
        svg.text("1e" + std::to_string(e), {{"x", p.x - 4}, {"y", y + 4}, {"text-anchor", "end"}, {"font-size", font}});
    }
    const double axis_y = p.y + p.h + band + font;
    for (int k = 0; k <= 4; ++k)
        svg.text(std::to_string(static_cast<int>(p.ns_max * k / 4)), {{"x", p.x + p.w * k / 4.0}, {"y", axis_y},
                                                 {"text-anchor", "middle"}, {"font-size", font}});
    svg.text("ns per call", {{"x", p.x + p.w}, {"y", axis_y + font + 2}, {"text-anchor", "end"}, {"font-size", font}});
}

struct Point {
    double x, y;
    int method;
    const Row* row;
    double reach;  // how far from (x, y) the marker and its ring are drawn
};

struct Label {
    std::string text;
    double x, y, font;  // the text's left end on its baseline
};

// What a panel shows: a point per method and precision, and in the large panels the names of
// points that fall on one another, placed where they cover no marker, no ring and no other name.
struct PanelLayout {
    std::vector<Point> points;
    std::vector<Label> labels;
};

// The points of `family` within `near` of each other, in the order drawn, as groups of indices.
inline std::vector<std::vector<std::size_t>> overlapping(const std::vector<Point>& points, double near)
{
    std::vector<bool> grouped(points.size(), false);
    std::vector<std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (grouped[i]) continue;
        std::vector<std::size_t> group{i};
        for (std::size_t j = i + 1; j < points.size(); ++j)
            if (!grouped[j] && std::fabs(points[j].x - points[i].x) < near && std::fabs(points[j].y - points[i].y) < near) {
                grouped[j] = true;
                group.push_back(j);
            }
        groups.push_back(group);
    }
    return groups;
}

// A group's name: its methods joined by " = " when their errors are the same, else by ", ".
inline std::string group_name(const std::vector<Point>& points, const std::vector<std::size_t>& group)
{
    bool same_error = true;
    for (std::size_t k : group) same_error &= points[k].row->median_relative == points[group[0]].row->median_relative;
    std::string name;
    for (std::size_t k : group)
        name += (name.empty() ? "" : same_error ? " = " : ", ") +
                std::string(kMethodNames[static_cast<std::size_t>(points[k].method)]);
    return name;
}

inline PanelLayout layout(const Panel& p, const std::vector<Row>& rows, const std::string& family)
{
    PanelLayout out;
    for (const Row& r : rows) {
        if (r.family != family || !r.measured) continue;
        const double reach = (r.wrong_share() > 0.01 ? 10.5 : 6.5) * p.size;
        out.points.push_back({p.x + p.w * std::min(1.0, r.ns_per_call / p.ns_max), y_of(p, r.median_relative),
                              method_index(r.method), &r, reach});
    }
    if (p.size <= 1.0) return out;
    LabelSpace space({p.x + 2, p.y + 2, p.x + p.w - 2, p.y + p.h + kZeroBand * p.size});
    for (const Point& d : out.points) space.block(around(d.x, d.y, d.reach));
    const double font = 9.0 * p.size, gap = 4.0 * p.size;
    for (const std::vector<std::size_t>& group : overlapping(out.points, 5.0 * p.size)) {
        if (group.size() < 2) continue;
        const std::string name = group_name(out.points, group);
        Box box = around(out.points[group[0]].x, out.points[group[0]].y, out.points[group[0]].reach);
        for (std::size_t k : group) box = box.united(around(out.points[k].x, out.points[k].y, out.points[k].reach));
        if (const std::optional<Point2> at = space.place_beside(name, font, box, gap))
            out.labels.push_back({name, at->x, at->y, font});
    }
    return out;
}

inline void points(Svg& svg, const Panel& p, const std::vector<Row>& rows, const std::string& family)
{
    const PanelLayout drawn = layout(p, rows, family);
    if (drawn.points.empty())
        svg.text("no hits to measure t on", {{"x", p.x + p.w / 2}, {"y", p.y + p.h / 2}, {"text-anchor", "middle"},
                                             {"fill", "#666"}, {"font-size", 11 * p.size}});
    for (const Point& d : drawn.points) {
        const std::string_view colour = d.row->precision == "float" ? kFloatColour : kDoubleColour;
        const bool exact = d.row->median_relative == 0.0;  // hollow, in the band below
        marker(svg, d.method, d.x, d.y, p.size, exact ? "white" : colour, exact ? colour : "black");
        if (d.row->wrong_share() > 0.01)
            svg.element("circle", {{"cx", d.x}, {"cy", d.y}, {"r", 9.5 * p.size}, {"fill", "none"},
                                   {"stroke", kWrongColour}, {"stroke-width", 1.5}});
    }
    for (const Label& l : drawn.labels)
        svg.text(l.text, {{"x", l.x}, {"y", l.y}, {"font-size", l.font}, {"fill", "#333"}});
}

// The largest time of each family; a family much slower than the rest (subnormal arithmetic,
// or a slow moment of the machine) gets its own time axis, so the others are not squeezed.
inline double family_max_ns(const std::vector<Row>& rows, const std::string& family)
{
    double m = 0.0;
    for (const Row& r : rows)
        if (r.family == family) m = std::max(m, r.ns_per_call);
    return m;
}

// Up to a multiple of 8 ns, so that the quarter ticks are whole numbers.
inline double round_up_to_8(double ns) { return std::max(8.0, std::ceil(ns / 8.0) * 8.0); }

inline void legend(Svg& svg, double x, double y)
{
    for (int m = 0; m < kMethodCount; ++m) {
        marker(svg, m, x + 6, y - 4, 1.0, "#bbb", "black");
        const std::string_view name = kMethodNames[static_cast<std::size_t>(m)];
        svg.text(name, {{"x", x + 16}, {"y", y}});
        x += 30 + 7.2 * static_cast<double>(name.size());
    }
    y += 22;
    x = 70;
    for (const auto& [colour, what] : {std::pair{kFloatColour, "float"}, std::pair{kDoubleColour, "double"}}) {
        svg.element("rect", {{"x", x}, {"y", y - 11}, {"width", 12}, {"height", 12}, {"fill", colour}, {"stroke", "black"}});
        svg.text(what, {{"x", x + 18}, {"y", y}});
        x += 80;
    }
    svg.element("circle", {{"cx", x + 8}, {"cy", y - 5}, {"r", 8}, {"fill", "none"}, {"stroke", kWrongColour}, {"stroke-width", 1.5}});
    svg.text("more than 1 % of the rays wrong", {{"x", x + 22}, {"y", y}});
    svg.element("circle", {{"cx", x + 272}, {"cy", y - 5}, {"r", 4.2}, {"fill", "white"}, {"stroke", kFloatColour}});
    svg.text("hollow, in the grey band: an error of exactly 0", {{"x", x + 284}, {"y", y}});
}

}  // namespace plot

//! region plot
inline std::string error_time_svg(const std::vector<Row>& rows, const std::vector<Family>& families)
{
    const int width = 1080, large_h = 280, small_h = 120, columns = 4;
    const int small_rows = (static_cast<int>(families.size()) - 2 + columns - 1) / columns;
    const int height = 150 + large_h + 70 + small_rows * (small_h + 75) + 10;
    Svg svg(width, height, 13);
    svg.text("Error of t against the cost of a call, per case family", {{"x", 70}, {"y", 28}, {"font-size", 19}});
    svg.text("up: median relative error of t on the rays both the method and the reference hit; "
             "across: ns per call, measured in this run",
             {{"x", 70}, {"y", 48}, {"fill", "#444"}});
    plot::legend(svg, 70, 76);

    // One time axis for every family but those more than twice as slow as the median one.
    std::vector<double> maxima;
    maxima.reserve(families.size());
    for (const Family& f : families) maxima.push_back(plot::family_max_ns(rows, f.name));
    std::vector<double> sorted = maxima;
    std::sort(sorted.begin(), sorted.end());
    const double typical = sorted.empty() ? 4.0 : sorted[sorted.size() / 2];
    double shared = 4.0;
    for (double m : maxima)
        if (m <= 2 * typical) shared = std::max(shared, m);
    shared = plot::round_up_to_8(shared);

    int small = 0;
    for (std::size_t i = 0; i < families.size(); ++i) {
        const Family& f = families[i];
        const bool own = maxima[i] > 2 * typical;
        const double ns_max = own ? plot::round_up_to_8(maxima[i]) : shared;
        plot::Panel p{};
        if (f.name == "scene" || f.name == "far_unit") {
            p = {f.name == "scene" ? 70.0 : 590.0, 130.0, 440.0, double(large_h), ns_max, 1.3};
        } else {
            const int col = small % columns, row = small / columns;
            ++small;
            p = {70.0 + col * 260, 150.0 + large_h + 95 + row * (small_h + 75.0), 190.0, double(small_h), ns_max, 1.0};
        }
        plot::axes(svg, p, p.size > 1 ? f.name + ": " + f.what : f.name, own);
        plot::points(svg, p, rows, f.name);
    }
    return svg.finish();
}
//! endregion

}  // namespace raystep
