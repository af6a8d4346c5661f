// The sRGB byte table (common/image/image.hpp): the bytes of to_byte(encode_srgb(c)), at every
// step and anywhere, and set_pixel's bytes the same as Image::set's.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "common/image/image.hpp"
#include "common/maths/random.hpp"

using namespace raystep;

TEST_CASE("the sRGB table gives exactly the bytes of to_byte(encode_srgb(c))")
{
    const SrgbTable table;
    // Around every step, float by float...
    for (int k = 0; k < 256; ++k) {
        const float centre = k == 0 ? 0.0f : std::pow((float(k) - 0.5f) / 255.0f, 2.2f);
        float c = centre;
        for (int i = 0; i < 200; ++i) c = std::nextafter(c, -INFINITY);
        for (int i = 0; i < 400; ++i, c = std::nextafter(c, INFINITY))
            REQUIRE(int(table.byte(c)) == SrgbTable::byte_of(c));
    }
    // ... and anywhere, out of range too.
    Random rng(9);
    for (int i = 0; i < 200000; ++i) {
        const float c = static_cast<float>(rng.uniform(-0.2, 1.3));
        REQUIRE(int(table.byte(c)) == SrgbTable::byte_of(c));
    }
    CHECK(table.byte(INFINITY) == 255);
    CHECK(table.byte(-INFINITY) == 0);
    for (int k = 0; k < 256; ++k) REQUIRE(int(to_byte(float(k) * (1.0f / 255.0f))) == k);
    CHECK(std::isnan(table.display(vec3(NAN, 0, 0)).r));
}

TEST_CASE("set_pixel writes the bytes Image::set writes for display(), and refuses NaN")
{
    const SrgbTable table;
    Image direct(64, 1), through_float(64, 1);
    Random rng(10);
    for (int i = 0; i < 20000; ++i) {
        const float r = static_cast<float>(rng.uniform(-0.2, 1.3));
        const float g = static_cast<float>(rng.uniform(0.0, 0.01));
        const float b = static_cast<float>(rng.uniform(0.0, 3.0));
        const int x = i % 64;
        table.set_pixel(direct, x, 0, {r, g, b});
        through_float.set(x, 0, table.display({r, g, b}));
        REQUIRE(direct.pixel(x, 0)[0] == through_float.pixel(x, 0)[0]);
        REQUIRE(direct.pixel(x, 0)[1] == through_float.pixel(x, 0)[1]);
        REQUIRE(direct.pixel(x, 0)[2] == through_float.pixel(x, 0)[2]);
    }
    CHECK_THROWS_AS(table.set_pixel(direct, 0, 0, vec3(0.5f, NAN, 0.5f)), std::logic_error);
}
