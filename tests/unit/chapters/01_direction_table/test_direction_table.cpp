// Chapter 01: the direction table.
#include <doctest/doctest.h>

#include <cmath>

#include "chapters/01_direction_table/table_lab.hpp"
#include "common/camera/camera.hpp"

using namespace raystep;

TEST_CASE("the seed's table holds 640 x 480 directions of 12 bytes: 3,686,400 bytes")
{
    const DirectionTable table{Camera{}};
    CHECK(table.size() == 307200);
    CHECK(table.bytes() == 3686400);
}

TEST_CASE("every entry is of unit length within 2 ulps, and within 2 ulps of the double result")
{
    const Camera camera;
    const DirectionTable table(camera);
    const TableError error = table_error(table, camera);
    // A float near 1 has ulp 2^-23 (1.19e-7) above 1 and 2^-24 below: two ulps bound the
    // rounding of normalize's square root, division and multiplication.
    CHECK(error.max_length_error <= 2.0 * 0x1p-23);
    CHECK(error.max_component_ulps <= 2);
}

TEST_CASE("the error measure sees a table that is off: one row away from the right one")
{
    // 640 x 482 has the seed's width, so its focal distance, but its rows are centred on
    // y = 241: row y of that camera looks where row y - 1 of the seed's looks. At the centre
    // pixel the y component is off by 1/255.
    const DirectionTable table{Camera{}};
    const Camera shifted{.width = 640, .height = 482};
    const TableError error = table_error(table, shifted);
    CHECK(error.max_component_error > 1e-3);
    CHECK(error.max_component_ulps > 1000);
}

TEST_CASE("v.v is exact in float at 640 x 480: the sum of the squares is below 2^24")
{
    const Camera camera;
    for (int y = 0; y < camera.height; ++y) {
        for (int x = 0; x < camera.width; ++x) {
            const vec3 v = camera.through_pixel(x, y);
            const double exact = double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z;
            REQUIRE(exact < 0x1p24);
            REQUIRE(double(glm::dot(v, v)) == exact);
        }
    }
}

TEST_CASE("--size 320x240 gives the 640 x 480 direction at pixel (2x, 2y), bit for bit")
{
    // v at half size is exactly half of v at (2x, 2y), focal included (127.5 = 255 / 2), and
    // halving is exact in float, so normalizing gives the same floats.
    const DirectionTable half{Camera{.width = 320, .height = 240}};
    const DirectionTable seed{Camera{}};
    for (int y = 0; y < 240; ++y)
        for (int x = 0; x < 320; ++x) REQUIRE(half.at(x, y) == seed.at(2 * x, 2 * y));
}

TEST_CASE("the centre pixel looks straight ahead: exactly (0, 0, 1)")
{
    const DirectionTable table{Camera{}};
    const vec3 d = table.at(320, 240);
    CHECK(d.x == 0.0f);
    CHECK(d.y == 0.0f);
    CHECK(d.z == 1.0f);
}

TEST_CASE("the corner directions match hand-computed values")
{
    // (x - 320, y - 240, 255) / length, computed to 9 digits outside the program.
    struct Corner {
        int x, y;
        double dx, dy, dz;
    };
    const Corner corners[] = {
        {0, 0, -0.674581758, -0.505936319, 0.537557339},
        {639, 0, 0.673430535, -0.506656202, 0.538322215},
        {0, 479, -0.675300882, 0.504365346, 0.538130390},
        {639, 479, 0.674150479, 0.505084528, 0.538897718},
    };
    const DirectionTable table{Camera{}};
    for (const Corner& c : corners) {
        CAPTURE(c.x);
        CAPTURE(c.y);
        const vec3 d = table.at(c.x, c.y);
        // One float ulp at these magnitudes is 6e-8; the literals carry 5e-10.
        CHECK(std::abs(d.x - c.dx) < 1.2e-7);
        CHECK(std::abs(d.y - c.dy) < 1.2e-7);
        CHECK(std::abs(d.z - c.dz) < 1.2e-7);
    }
}

TEST_CASE("x + (y<<9) + (y<<7) is x + y*640 over the whole screen")
{
    const DirectionTable table{Camera{}};
    for (int y = 0; y < 480; ++y)
        for (int x = 0; x < 640; ++x) REQUIRE(seed_index(x, y) == table.index(x, y));
    CHECK(table.index(639, 479) == table.size() - 1);
}

TEST_CASE("other sizes keep the seed's horizontal field of view")
{
    Camera small;
    small.width = 64;
    small.height = 48;
    const Camera seed;
    // The left edge of the screen sees along the same direction at both sizes.
    const vec3 a = small.direction(0, small.height / 2);
    const vec3 b = seed.direction(0, seed.height / 2);
    CHECK(a.x == doctest::Approx(b.x).epsilon(1e-6));
    CHECK(a.z == doctest::Approx(b.z).epsilon(1e-6));
}

TEST_CASE("ulp_distance counts representable floats between two values")
{
    CHECK(ulp_distance(1.0f, 1.0f) == 0);
    CHECK(ulp_distance(1.0f, std::nextafter(1.0f, 2.0f)) == 1);
    CHECK(ulp_distance(-0.0f, 0.0f) == 0);
    CHECK(ulp_distance(std::nextafter(0.0f, -1.0f), std::nextafter(0.0f, 1.0f)) == 2);
}
