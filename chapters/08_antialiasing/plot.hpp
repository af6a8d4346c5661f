// The table as a picture: error (RMSE in sRGB levels) against render time, both on log
// scales, where a method that converges as time^-p is a straight line of slope -p. One line
// per pattern through its sample counts; the other methods as single marked points.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "chapters/08_antialiasing/table.hpp"

namespace raystep {

namespace detail {
template <typename... Values>
void append(std::string& s, const char* format, Values... values)
{
    char buffer[512];
    std::snprintf(buffer, sizeof buffer, format, values...);
    s += buffer;
}

struct LogAxis {
    double lo, hi;   // data range, in log10 units
    double from, to; // pixels
    double at(double v) const { return from + (std::log10(v) - lo) / (hi - lo) * (to - from); }
};

inline const char* series_colour(const std::string& label)
{
    static const std::map<std::string, const char*> colours{
        {"grid", "#3b6fb6"}, {"stratified", "#d0672a"}, {"halton", "#3c9a4a"},
        {"adaptive", "#8a4fb0"}, {"grid+box", "#6b6b6b"}, {"stratified+box", "#b03a48"},
        {"adaptive+box", "#111111"}};
    const auto it = colours.find(label);
    return it == colours.end() ? "#000000" : it->second;
}
}  // namespace detail

// The values 1, 2 and 5 times a power of ten that lie on the axis.
inline std::vector<double> ticks(const detail::LogAxis& axis)
{
    std::vector<double> values;
    for (int d = static_cast<int>(std::floor(axis.lo)); d <= static_cast<int>(std::ceil(axis.hi)); ++d)
        for (double m : {1.0, 2.0, 5.0}) {
            const double v = m * std::pow(10.0, d);
            if (std::log10(v) >= axis.lo - 1e-9 && std::log10(v) <= axis.hi + 1e-9) values.push_back(v);
        }
    return values;
}

inline std::string error_time_svg(const std::vector<TableRow>& rows)
{
    double t_lo = 1e300, t_hi = 0, e_lo = 1e300, e_hi = 0;
    for (const TableRow& r : rows) {
        t_lo = std::min(t_lo, r.ms), t_hi = std::max(t_hi, r.ms);
        e_lo = std::min(e_lo, r.error.all.rmse), e_hi = std::max(e_hi, r.error.all.rmse);
    }
    // The axes run between the 1-2-5 ticks just outside the data (in log10 units).
    const auto floor10 = [](double v) {
        const double d = std::floor(std::log10(std::max(v, 1e-6)));
        double tick = std::pow(10.0, d);
        for (double m : {2.0, 5.0})
            if (m * std::pow(10.0, d) <= v) tick = m * std::pow(10.0, d);
        return std::log10(tick);
    };
    const auto ceil10 = [](double v) {
        const double d = std::floor(std::log10(std::max(v, 1e-6)));
        for (double m : {1.0, 2.0, 5.0})
            if (m * std::pow(10.0, d) >= v) return std::log10(m * std::pow(10.0, d));
        return d + 1.0;
    };
    const double w = 640, h = 420, left = 70, right = 170, top = 20, bottom = 50;
    const detail::LogAxis x{floor10(t_lo), std::max(ceil10(t_hi), floor10(t_lo) + 0.3), left, w - right};
    const detail::LogAxis y{floor10(e_lo), std::max(ceil10(e_hi), floor10(e_lo) + 0.3), h - bottom, top};
    std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\" height=\"420\" "
                    "viewBox=\"0 0 640 420\" font-family=\"sans-serif\" font-size=\"12\">\n"
                    "<rect width=\"640\" height=\"420\" fill=\"white\"/>\n";
    // The 1, 2 and 5 of each decade as light grid lines, each labelled.
    for (double v : ticks(x)) {
        detail::append(s, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#e4e4e4\"/>\n", x.at(v), top, x.at(v), h - bottom);
        detail::append(s, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%g</text>\n", x.at(v), h - bottom + 16, v);
    }
    for (double v : ticks(y)) {
        detail::append(s, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#e4e4e4\"/>\n", left, y.at(v), w - right, y.at(v));
        detail::append(s, "<text x=\"%.1f\" y=\"%.1f\" dy=\"4\" text-anchor=\"end\">%g</text>\n", left - 6, y.at(v), v);
    }
    detail::append(s, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">render time, ms (log scale)</text>\n",
                   (left + w - right) / 2, h - 12);
    detail::append(s, "<text transform=\"translate(18,%.1f) rotate(-90)\" text-anchor=\"middle\">RMSE, sRGB levels (log scale)</text>\n",
                   (top + h - bottom) / 2);
    // Lines through each pattern's sample counts (its one-ray row is the grid's centre).
    std::vector<std::string> labels;
    for (const TableRow& r : rows)
        if (std::find(labels.begin(), labels.end(), r.method.label()) == labels.end()) labels.push_back(r.method.label());
    int legend = 0;
    for (const std::string& label : labels) {
        const char* colour = detail::series_colour(label);
        s += "<polyline points=\"";
        for (const TableRow& r : rows)
            if (r.method.label() == label || (r.method.samples == 1 && r.method.label() == "grid" &&
                                               (label == "stratified" || label == "halton")))
                detail::append(s, "%.1f,%.1f ", x.at(r.ms), y.at(r.error.all.rmse));
        detail::append(s, "\" fill=\"none\" stroke=\"%s\" stroke-width=\"1.5\"/>\n", colour);
        for (const TableRow& r : rows)
            if (r.method.label() == label)
                detail::append(s, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"%s\"/>\n", x.at(r.ms),
                               y.at(r.error.all.rmse), colour);
        const double ly = top + 10 + 18 * legend++;
        detail::append(s, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"%s\"/><text x=\"%.1f\" y=\"%.1f\" dy=\"4\">%s</text>\n",
                       w - right + 16, ly, colour, w - right + 26, ly, label.c_str());
    }
    return s + "</svg>\n";
}

}  // namespace raystep
