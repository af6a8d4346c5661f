// A small SVG writer: elements with attributes, text with its characters escaped. Enough for
// the chapter's plot, and it keeps the plot's code about what is drawn, not about quotes.
#pragma once

#include <cstdio>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace raystep {

class Svg {
public:
    using Value = std::variant<int, double, std::string_view>;
    using Attributes = std::initializer_list<std::pair<std::string_view, Value>>;

    // The picture is drawn in a width x height box and scales to whatever shows it.
    Svg(int width, int height, int font_size)
        : out_("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + std::to_string(width) + " " +
               std::to_string(height) + "\" width=\"" + std::to_string(width) + "\" height=\"" +
               std::to_string(height) + "\" font-family=\"sans-serif\" font-size=\"" +
               std::to_string(font_size) + "\">\n")
    {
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

    std::string finish() { return out_ + "</svg>\n"; }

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
