// The figures' writer: an SVG picture built as text, element by element, with every attribute
// quoted and every character of text escaped, so a figure's code says what is drawn, not how
// quotes nest. It only returns the text; writing the file is the program shell's job, like a
// PNG's. The picture uses no script, no external file and a generic font, so it shows the same
// on a repository's web page as in a browser. Introduced in chapter 03; the plots of chapters
// 03, 08 and 09 and chapter 07's traced pixel are drawn with it (common/image/plot.hpp has
// their axes and the placing of labels).
#pragma once

#include <cstdio>
#include <initializer_list>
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

}  // namespace raystep
