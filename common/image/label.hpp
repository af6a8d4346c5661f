// Text labels drawn into an Image with stb's bitmap font (stb_easy_font.h, in libstb-dev):
// the font turns a string into axis-aligned quads on a pixel grid, and we fill each quad,
// `scale` image pixels per font pixel. Printable ASCII, upper and lower case; a line is 12
// font pixels high, capitals 7.
// Introduced in chapter 03.
#pragma once

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/image/image.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

inline constexpr int kLabelCapHeight = 7;    // font pixels from the top of a capital to its base
inline constexpr int kLabelLineHeight = 12;  // font pixels from one line to the next

// Pixels outside the image are skipped, so a label may run off an edge.
inline void fill_rect(Image& image, int x0, int y0, int x1, int y1, vec3 colour)
{
    for (int y = std::max(0, y0); y < std::min(image.height(), y1); ++y)
        for (int x = std::max(0, x0); x < std::min(image.width(), x1); ++x) image.set(x, y, colour);
}

namespace label_detail {

// The font knows printable ASCII only (it indexes a table by the character), and wants a
// writable, NUL-terminated string: anything else becomes '?'.
inline std::string font_text(std::string_view text)
{
    std::string s(text);
    for (char& c : s)
        if (c != '\n' && (c < ' ' || c > '~')) c = '?';
    return s;
}

}  // namespace label_detail

// Width in image pixels of the longest line of `text`.
inline int label_width(std::string_view text, int scale)
{
    std::string s = label_detail::font_text(text);
    return stb_easy_font_width(s.data()) * scale;
}

// Draws `text` with its top-left corner at (x, y); '\n' starts a new line.
inline void draw_label(Image& image, int x, int y, std::string_view text, int scale, vec3 colour)
{
    std::string s = label_detail::font_text(text);
    // Each quad is four vertices of 16 bytes (x, y, z as floats, then a colour); a glyph has
    // at most a dozen quads, so 1 KiB per character never truncates.
    std::vector<char> vertices(1024 * (s.size() + 1));
    const int quads = stb_easy_font_print(0.0f, 0.0f, s.data(), nullptr, vertices.data(),
                                          static_cast<int>(vertices.size()));
    for (std::size_t q = 0; q < static_cast<std::size_t>(quads); ++q) {
        float corner[2][2];  // vertex 0 (top left) and vertex 2 (bottom right) of the quad
        std::memcpy(corner[0], vertices.data() + q * 64, sizeof corner[0]);
        std::memcpy(corner[1], vertices.data() + q * 64 + 32, sizeof corner[1]);
        // The font's coordinates are whole numbers: the quads tile its pixel grid.
        fill_rect(image, x + static_cast<int>(corner[0][0]) * scale, y + static_cast<int>(corner[0][1]) * scale,
                  x + static_cast<int>(corner[1][0]) * scale, y + static_cast<int>(corner[1][1]) * scale,
                  colour);
    }
}

// The scale for labels in a picture `width` pixels wide: one font pixel per image pixel up
// to 320, then larger, so that a label keeps its size relative to the picture.
inline int label_scale(int width) { return std::max(1, width / 320); }

// `text` on a plate of `plate` colour reaching `scale` * 2 pixels around it, so that it reads
// over any picture; (x, y) is the text's top-left corner. Returns the plate's right edge.
inline int draw_plated_label(Image& image, int x, int y, std::string_view text, int scale, vec3 colour,
                             vec3 plate)
{
    const int pad = 2 * scale;
    const int right = x + label_width(text, scale) + pad;
    fill_rect(image, x - pad, y - pad, right, y + (kLabelCapHeight + 2) * scale + pad, plate);
    draw_label(image, x, y, text, scale, colour);
    return right;
}

// One swatch of a legend: its colour and what it stands for.
struct LegendEntry {
    vec3 colour;
    std::string text;
};

// A legend on one line, top-left corner at (x, y): `title`, then each entry as a square of
// its colour and its text, all on a dark plate. Returns the plate's right edge.
inline int draw_legend(Image& image, int x, int y, std::string_view title, const std::vector<LegendEntry>& entries,
                       int scale, vec3 text_colour = vec3(0.92f, 0.92f, 0.88f), vec3 plate = vec3(0.06f, 0.07f, 0.09f))
{
    const int box = kLabelCapHeight * scale, gap = 4 * scale;
    int width = label_width(title, scale);
    for (const LegendEntry& e : entries) width += gap + box + scale * 2 + label_width(e.text, scale);
    const int pad = 2 * scale;
    fill_rect(image, x - pad, y - pad, x + width + pad, y + (kLabelCapHeight + 2) * scale + pad, plate);
    draw_label(image, x, y, title, scale, text_colour);
    int at = x + label_width(title, scale);
    for (const LegendEntry& e : entries) {
        at += gap;
        fill_rect(image, at, y, at + box, y + box, e.colour);
        at += box + scale * 2;
        draw_label(image, at, y, e.text, scale, text_colour);
        at += label_width(e.text, scale);
    }
    return x + width + pad;
}

}  // namespace raystep
