// common/image/label.hpp: text from stb's bitmap font, drawn into an Image.
#include <doctest/doctest.h>

#include <string>

#include "common/image/image.hpp"
#include "common/image/label.hpp"

using namespace raystep;

namespace {

int lit_pixels(const Image& image)
{
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) n += image.pixel(x, y)[0] != 0;
    return n;
}

// The columns [first, last] that have a lit pixel (-1, -1 if none).
std::pair<int, int> lit_columns(const Image& image)
{
    int first = -1, last = -1;
    for (int x = 0; x < image.width(); ++x)
        for (int y = 0; y < image.height(); ++y)
            if (image.pixel(x, y)[0] != 0) {
                if (first < 0) first = x;
                last = x;
            }
    return {first, last};
}

}  // namespace

TEST_CASE("labels: upper and lower case draw different pixels, within the measured width")
{
    Image upper(60, 20), lower(60, 20);
    draw_label(upper, 2, 2, "ABC", 1, vec3(1.0f));
    draw_label(lower, 2, 2, "abc", 1, vec3(1.0f));
    CHECK(lit_pixels(upper) > 20);
    CHECK(lit_pixels(lower) > 20);
    CHECK(upper.bytes() != lower.bytes());
    const auto [first, last] = lit_columns(upper);
    CHECK(first >= 2);
    CHECK(last < 2 + label_width("ABC", 1));
}

TEST_CASE("labels: scale 2 doubles every font pixel; the width scales with it")
{
    Image one(100, 40), two(100, 40);
    draw_label(one, 0, 0, "Hi 42", 1, vec3(1.0f));
    draw_label(two, 0, 0, "Hi 42", 2, vec3(1.0f));
    CHECK(lit_pixels(two) == 4 * lit_pixels(one));
    CHECK(label_width("Hi 42", 2) == 2 * label_width("Hi 42", 1));
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 50; ++x) CHECK(two.pixel(2 * x, 2 * y)[0] == one.pixel(x, y)[0]);
}

TEST_CASE("labels: text running off any edge is clipped; other bytes become '?'")
{
    Image image(8, 8);
    draw_label(image, -5, -5, "WWWWWWWW", 3, vec3(1.0f));
    draw_label(image, 6, 6, "far off", 2, vec3(1.0f));
    draw_label(image, 0, 0, std::string("\x01\xff\n\x7f", 4), 1, vec3(1.0f));
    CHECK(lit_pixels(image) > 0);
    CHECK(label_width(std::string("\xc3\xa9"), 1) == label_width("??", 1));
}

TEST_CASE("labels: a legend draws each swatch in its colour, on its plate, and returns its right edge")
{
    Image image(200, 30);
    const vec3 red(1.0f, 0.0f, 0.0f), green(0.0f, 1.0f, 0.0f);
    const int right = draw_legend(image, 4, 4, "rays:", {{red, "1"}, {green, "5"}}, 1);
    int reds = 0, greens = 0, beyond = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            reds += p[0] == 255 && p[1] == 0 && p[2] == 0;
            greens += p[0] == 0 && p[1] == 255 && p[2] == 0;
            beyond += x >= right && (p[0] | p[1] | p[2]) != 0;
        }
    CHECK(reds == kLabelCapHeight * kLabelCapHeight);
    CHECK(greens == kLabelCapHeight * kLabelCapHeight);
    CHECK(beyond == 0);
    CHECK(right > 4 + label_width("rays: 1 5", 1));
}

TEST_CASE("labels: a plated label covers what is under it, and nothing past its plate")
{
    Image image(100, 30);
    fill_rect(image, 0, 0, 100, 30, vec3(1.0f));
    const int right = draw_plated_label(image, 10, 10, "Hi", 1, vec3(1.0f, 1.0f, 0.0f), vec3(0.0f));
    CHECK(image.pixel(9, 9)[0] == 0);                 // the plate, around the text
    CHECK(image.pixel(right, 12)[0] == 255);         // past it: the picture
    CHECK(image.pixel(5, 12)[0] == 255);
    CHECK(label_scale(320) == 1);
    CHECK(label_scale(1280) == 4);
    CHECK(label_scale(1) == 1);
}
