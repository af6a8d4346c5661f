// The labels drawn into the chapters' extra pictures: chapter 08's crops name their columns and
// rows, its samples map carries its legend, chapter 09's difference map its scale.
#include <doctest/doctest.h>

#include <cstdint>
#include <vector>

#include "chapters/08_antialiasing/crops.hpp"
#include "chapters/08_antialiasing/heat_map.hpp"
#include "chapters/09_refraction/difference_map.hpp"

using namespace raystep;

namespace {

// Pixels of `image` inside [x0, x1) x [y0, y1) with exactly this colour.
int count_colour(const Image& image, int x0, int y0, int x1, int y1, const std::uint8_t rgb[3])
{
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            n += p[0] == rgb[0] && p[1] == rgb[1] && p[2] == rgb[2];
        }
    return n;
}

std::array<std::uint8_t, 3> bytes_of(const vec3& colour)
{
    return {to_byte(colour.r), to_byte(colour.g), to_byte(colour.b)};
}

Image flat(int w, int h, float v)
{
    Image image(w, h);
    fill_rect(image, 0, 0, w, h, vec3(v));
    return image;
}

}  // namespace

TEST_CASE("picture labels: the samples map shows every round's colour and its rays in its legend")
{
    AdaptiveStats stats;
    stats.rays.assign(640 * 480, 1);  // every pixel kept its one ray: the map alone has one colour
    const Image map = heat_map(stats, 640, 480, 2);
    for (int round = 0; round <= 2; ++round) {
        const auto rgb = bytes_of(heat_colour(round));
        CAPTURE(round);
        // A swatch of cap-height squares (scale 2 at 640 wide) in the legend's strip, top left.
        CHECK(count_colour(map, 0, 0, 640, 40, rgb.data()) >= (round == 0 ? 0 : 14 * 14));
    }
    const auto text = bytes_of(vec3(0.95f));
    CHECK(count_colour(map, 0, 0, 640, 40, text.data()) > 100);  // the words
    CHECK(count_colour(map, 0, 40, 640, 480, bytes_of(heat_colour(0)).data()) == 640 * 440);  // the rest: the map
}

TEST_CASE("picture labels: the difference map's scale has each level's colour")
{
    const Image a = flat(320, 240, 0.5f), b = flat(320, 240, 0.5f);
    const Image map = difference_map(a, b);
    for (int d = 1; d <= 6; ++d) {
        std::uint8_t rgb[3];
        difference_bytes(d, rgb);
        CAPTURE(d);
        CHECK(count_colour(map, 0, 0, 320, 20, rgb) == kLabelCapHeight * kLabelCapHeight);  // no pixel differs
    }
    std::uint8_t grey[3] = {42, 42, 42};  // (127 * 3) / 9: the same pixels in dim grey
    CHECK(count_colour(map, 0, 20, 320, 240, grey) == 320 * 220);
}

TEST_CASE("picture labels: the crops name each column above it and each row in its first window")
{
    const Image dark = flat(640, 480, 0.0f), light = flat(640, 480, 1.0f);
    const Image out = crops({{&dark, "one"}, {&light, "two"}},
                            {{kEdgeWindow, "edge"}, {kHorizonWindow, "horizon, brightness x2", 2.0f}}, 8);
    const int cell_w = 320, gap = 8, scale = 2, header = (kLabelLineHeight + 2) * scale;
    CHECK(out.width() == 2 * cell_w + gap);
    CHECK(out.height() == header + 2 * 240 + gap);
    const auto text = bytes_of(vec3(0.92f, 0.92f, 0.88f));
    for (int column = 0; column < 2; ++column)
        CHECK(count_colour(out, column * (cell_w + gap), 0, column * (cell_w + gap) + cell_w, header, text.data()) > 20);
    for (int row = 0; row < 2; ++row) {
        const int top = header + row * (240 + gap);
        CHECK(count_colour(out, 0, top, cell_w, top + 30, text.data()) > 20);
    }
    const std::uint8_t white[3] = {255, 255, 255};
    CHECK(count_colour(out, cell_w + gap, header, out.width(), header + 240, white) == cell_w * 240);
}
