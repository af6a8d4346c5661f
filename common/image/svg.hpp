// The figures' writer: an SVG picture built as text, element by element, with every attribute
// quoted and every character of text escaped, so a figure's code says what is drawn, not how
// quotes nest. It only returns the text; writing the file is the program shell's job, like a
// PNG's. The picture uses no script, no external file and a generic font, so it shows the same
// on a repository's web page as in a browser. Introduced in chapter 03; the plots of chapters
// 03, 08 and 09 and chapter 07's traced pixel are drawn with it. The log-log plot with its
// axes and the placing of labels is the second part of this file.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace raystep {

struct Point2 {
    double x, y;
};

class Svg {
public:
    using Value = std::variant<int, double, std::string_view>;
    using Attributes = std::initializer_list<std::pair<std::string_view, Value>>;

    // The picture is drawn in a width x height box, on white, and scales to whatever shows it.
    Svg(int width, int height, int font_size)
        : out_("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + std::to_string(width) + " " +
               std::to_string(height) + "\" width=\"" + std::to_string(width) + "\" height=\"" +
               std::to_string(height) + "\" font-family=\"sans-serif\" font-size=\"" +
               std::to_string(font_size) + "\">\n")
    {
        element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "white"}});
    }

    // <name a="v" .../>
    void element(std::string_view name, Attributes attributes)
    {
        open(name, attributes);
        out_ += "/>\n";
    }

    // <text a="v" ...>text</text>
    void text(std::string_view text, Attributes attributes)
    {
        open("text", attributes);
        out_ += '>';
        out_ += escaped(text);
        out_ += "</text>\n";
    }

    // A title, which a reader's screen reader and a browser's tooltip show.
    void title(std::string_view text)
    {
        out_ += "<title>" + escaped(text) + "</title>\n";
    }

    // An arrow head for line ends (marker-end="url(#arrow-ID)"), in the line's own colour.
    void arrow_marker(std::string_view id, std::string_view colour)
    {
        out_ += "<defs><marker id=\"arrow-" + escaped(id) +
                "\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" markerHeight=\"7\" "
                "orient=\"auto-start-reverse\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"" +
                escaped(colour) + "\"/></marker></defs>\n";
    }

    // A rectangle that a group can be cut to (clip-path="url(#ID)").
    void clip_rect(std::string_view id, double x, double y, double w, double h)
    {
        out_ += "<defs><clipPath id=\"" + escaped(id) + "\">";
        element("rect", {{"x", x}, {"y", y}, {"width", w}, {"height", h}});
        out_ += "</clipPath></defs>\n";
    }

    // <g a="v" ...> ... </g>: what is drawn in between shares the group's attributes.
    void open_group(Attributes attributes)
    {
        open("g", attributes);
        out_ += ">\n";
    }
    void close_group() { out_ += "</g>\n"; }

    // The corners of a polyline or polygon, as its "points" attribute wants them.
    static std::string points(const std::vector<Point2>& corners)
    {
        std::string s;
        for (const Point2& p : corners) {
            if (!s.empty()) s += ' ';
            s += number(p.x);
            s += ',';
            s += number(p.y);
        }
        return s;
    }

    std::string finish() const { return out_ + "</svg>\n"; }

    // One decimal: a tenth of a unit is finer than any screen shows, and keeps the files short.
    static std::string number(double v)
    {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.1f", v);
        return buffer;
    }

private:
    void open(std::string_view name, Attributes attributes)
    {
        out_ += '<';
        out_ += name;
        for (const auto& [key, value] : attributes) {
            out_ += ' ';
            out_ += key;
            out_ += "=\"";
            if (const int* i = std::get_if<int>(&value)) out_ += std::to_string(*i);
            else if (const double* v = std::get_if<double>(&value)) out_ += number(*v);
            else out_ += escaped(std::get<std::string_view>(value));
            out_ += '"';
        }
    }

    static std::string escaped(std::string_view text)
    {
        std::string s;
        for (char c : text) {
            switch (c) {
            case '<': s += "&lt;"; break;
            case '>': s += "&gt;"; break;
            case '&': s += "&amp;"; break;
            case '"': s += "&quot;"; break;
            default: s += c;
            }
        }
        return s;
    }

    std::string out_;
};

// What the book's plots share, around the SVG writer (common/image/svg.hpp): axes that map a
// value to a position, linear or on a log scale with ticks at 1, 2 and 5 times each power of
// ten, and the placing of labels so that no label is drawn over a marker, a line's end or
// another label. Chapter 03 plots error against time per family (a log error axis), chapter 08
// error against time on log-log axes, chapter 09 an error against an angle on log-log axes.

// Values from lo to hi drawn from pixel `from` to pixel `to` (to < from for an upward axis).
// On a log axis lo and hi are log10 of the values, and a value must be positive.
struct Axis {
    double lo, hi;
    double from, to;
    bool log = false;

    double at(double value) const
    {
        const double v = log ? std::log10(value) : value;
        return from + (v - lo) / (hi - lo) * (to - from);
    }
};

namespace plot_detail {
// log10 of the largest of 1, 2 and 5 times a power of ten at or below v (down), or of the
// smallest at or above it (1 times v's decade is always at or below v, 10 times it above).
inline double tick_log10(double v, bool down)
{
    const double decade = std::floor(std::log10(v));
    double below = decade;
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        const double tick = m * std::pow(10.0, decade);
        if (down && tick <= v * (1 + 1e-12)) below = std::log10(tick);
        if (!down && tick >= v * (1 - 1e-12)) return std::log10(tick);
    }
    return below;
}
}  // namespace plot_detail

// A log axis from the 1-2-5 tick at or below `smallest` to the one at or above `largest`,
// at least `min_decades` long so that one value alone still gets an axis.
inline Axis log_axis(double smallest, double largest, double from, double to, double min_decades = 0.3)
{
    const double lo = plot_detail::tick_log10(std::max(smallest, 1e-300), true);
    const double hi = plot_detail::tick_log10(std::max(largest, 1e-300), false);
    return {lo, std::max(hi, lo + min_decades), from, to, true};
}

// The ticks of a log axis: 1, 2 and 5 times each power of ten inside it (`only_decades`: 1 alone).
inline std::vector<double> log_ticks(const Axis& axis, bool only_decades = false)
{
    std::vector<double> values;
    for (int d = static_cast<int>(std::floor(axis.lo)); d <= static_cast<int>(std::ceil(axis.hi)); ++d)
        for (double m : {1.0, 2.0, 5.0}) {
            if (only_decades && m != 1.0) continue;
            const double v = m * std::pow(10.0, d);
            if (std::log10(v) >= axis.lo - 1e-9 && std::log10(v) <= axis.hi + 1e-9) values.push_back(v);
        }
    return values;
}

// A tick's text: "0.5", "20", "1e-05" (printf's %g).
inline std::string tick_text(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return buffer;
}

// A power of ten's tick as its exponent: "1e-6", "1e0", "1e7".
inline std::string decade_text(double v) { return "1e" + std::to_string(static_cast<int>(std::lround(std::log10(v)))); }

// An area of the picture: x0 <= x1, y0 <= y1.
struct Box {
    double x0, y0, x1, y1;
    bool overlaps(const Box& b) const { return x0 < b.x1 && b.x0 < x1 && y0 < b.y1 && b.y0 < y1; }
    bool inside(const Box& b) const { return x0 >= b.x0 && x1 <= b.x1 && y0 >= b.y0 && y1 <= b.y1; }
    Box united(const Box& b) const { return {std::min(x0, b.x0), std::min(y0, b.y0), std::max(x1, b.x1), std::max(y1, b.y1)}; }
};

// The box around a marker of radius r at (x, y).
inline Box around(double x, double y, double r) { return {x - r, y - r, x + r, y + r}; }

// The box a line of sans-serif text takes, starting at x on baseline y: about 0.55 of the font
// size per character (a generous average for the labels here: names, digits and commas), from
// 0.8 of the size above the baseline to 0.25 below.
inline Box text_box(double x, double baseline, std::string_view text, double font)
{
    return {x, baseline - 0.8 * font, x + 0.55 * font * static_cast<double>(text.size()), baseline + 0.25 * font};
}

// Where labels may go: inside `bounds`, over nothing blocked so far. Block every marker first,
// then place each label; a placed label blocks the space it takes.
class LabelSpace {
public:
    explicit LabelSpace(const Box& bounds) : bounds_(bounds) {}

    void block(const Box& b) { taken_.push_back(b); }

    bool free(const Box& b) const
    {
        if (!b.inside(bounds_)) return false;
        return std::none_of(taken_.begin(), taken_.end(), [&](const Box& t) { return t.overlaps(b); });
    }

    // The first of `starts` (the text's left end on its baseline) where the text fits, which it
    // then takes; none if no start fits.
    std::optional<Point2> place(std::string_view text, double font, const std::vector<Point2>& starts)
    {
        for (const Point2& s : starts) {
            const Box b = text_box(s.x, s.y, text, font);
            if (!free(b)) continue;
            block(b);
            return s;
        }
        return std::nullopt;
    }

    // Beside `group` (the box its markers take), `gap` away: on its level first, right of it,
    // left of it, or as near as the bounds allow when the text is too long for either side; then
    // a line further up or down each time, up to `lines` lines away.
    std::optional<Point2> place_beside(std::string_view text, double font, const Box& group, double gap,
                                       int lines = 8)
    {
        const double width = text_box(0, 0, text, font).x1;
        const double y = (group.y0 + group.y1) / 2 + 0.3 * font;
        const double right = group.x1 + gap, left = group.x0 - gap - width;
        std::vector<Point2> starts;
        for (int step = 0; step <= 2 * lines; ++step) {
            const double dy = (step + 1) / 2 * (font + 2) * (step % 2 == 1 ? -1.0 : 1.0);  // 0, up, down, ...
            for (double x : {right, left, std::min(right, bounds_.x1 - width), std::max(left, bounds_.x0)})
                starts.push_back({x, y + dy});
        }
        return place(text, font, starts);
    }

    const std::vector<Box>& taken() const { return taken_; }

private:
    Box bounds_;
    std::vector<Box> taken_;
};

}  // namespace raystep
