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

#include "chapters/09_antialiasing/table.hpp"
#include "common/shell/report.hpp"

namespace raystep {

namespace detail {
inline std::string svg_number(double v)
{
    char s[32];
    std::snprintf(s, sizeof s, "%.1f", v);
    return s;
}

struct LogAxis {
    double lo, hi;   // data range, powers of ten
    double from, to; // pixels
    double at(double v) const { return from + (std::log10(v) - lo) / (hi - lo) * (to - from); }
};

inline std::string series_colour(const std::string& label)
{
    static const std::map<std::string, std::string> colours{
        {"grid", "#3b6fb6"}, {"stratified", "#d0672a"}, {"halton", "#3c9a4a"},
        {"adaptive", "#8a4fb0"}, {"grid+box", "#6b6b6b"}, {"stratified+box", "#b03a48"},
        {"adaptive+box", "#111111"}};
    const auto it = colours.find(label);
    return it == colours.end() ? "#000000" : it->second;
}
}  // namespace detail

inline std::string error_time_svg(const std::vector<TableRow>& rows)
{
    using detail::svg_number;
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
    // Decades and the 2 and 5 between them, as light grid lines; labels at the decades.
    for (double d = std::floor(x.lo); d <= x.hi; ++d)
        for (double m : {1.0, 2.0, 5.0}) {
            const double v = m * std::pow(10.0, d);
            if (std::log10(v) < x.lo - 1e-9) continue;
            if (std::log10(v) > x.hi + 1e-9) break;
            const std::string px = svg_number(x.at(v));
            s += "<line x1=\"" + px + "\" y1=\"" + svg_number(top) + "\" x2=\"" + px + "\" y2=\"" +
                 svg_number(h - bottom) + "\" stroke=\"#e4e4e4\"/>\n";
            s += "<text x=\"" + px + "\" y=\"" + svg_number(h - bottom + 16) +
                 "\" text-anchor=\"middle\">" + Report::format(v, 6) + "</text>\n";
        }
    for (double d = std::floor(y.lo); d <= y.hi; ++d)
        for (double m : {1.0, 2.0, 5.0}) {
            const double v = m * std::pow(10.0, d);
            if (std::log10(v) < y.lo - 1e-9) continue;
            if (std::log10(v) > y.hi + 1e-9) break;
            const std::string py = svg_number(y.at(v));
            s += "<line x1=\"" + svg_number(left) + "\" y1=\"" + py + "\" x2=\"" + svg_number(w - right) +
                 "\" y2=\"" + py + "\" stroke=\"#e4e4e4\"/>\n";
            s += "<text x=\"" + svg_number(left - 6) + "\" y=\"" + py + "\" dy=\"4\" text-anchor=\"end\">" +
                 Report::format(v, 6) + "</text>\n";
        }
    s += "<text x=\"" + svg_number((left + w - right) / 2) + "\" y=\"" + svg_number(h - 12) +
         "\" text-anchor=\"middle\">render time, ms (log scale)</text>\n";
    s += "<text transform=\"translate(18," + svg_number((top + h - bottom) / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">RMSE, sRGB levels (log scale)</text>\n";
    // Lines through each pattern's sample counts (its one-ray row is the grid's centre).
    std::vector<std::string> labels;
    for (const TableRow& r : rows)
        if (std::find(labels.begin(), labels.end(), r.method.label()) == labels.end()) labels.push_back(r.method.label());
    int legend = 0;
    for (const std::string& label : labels) {
        const std::string colour = detail::series_colour(label);
        std::string points;
        for (const TableRow& r : rows)
            if (r.method.label() == label || (r.method.samples == 1 && r.method.label() == "grid" &&
                                               (label == "stratified" || label == "halton")))
                points += svg_number(x.at(r.ms)) + "," + svg_number(y.at(r.error.all.rmse)) + " ";
        s += "<polyline points=\"" + points + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.5\"/>\n";
        for (const TableRow& r : rows)
            if (r.method.label() == label)
                s += "<circle cx=\"" + svg_number(x.at(r.ms)) + "\" cy=\"" + svg_number(y.at(r.error.all.rmse)) +
                     "\" r=\"4\" fill=\"" + colour + "\"/>\n";
        const double ly = top + 10 + 18 * legend++;
        s += "<circle cx=\"" + svg_number(w - right + 16) + "\" cy=\"" + svg_number(ly) + "\" r=\"4\" fill=\"" +
             colour + "\"/><text x=\"" + svg_number(w - right + 26) + "\" y=\"" + svg_number(ly) +
             "\" dy=\"4\">" + label + "</text>\n";
    }
    return s + "</svg>\n";
}

}  // namespace raystep
