// Chapter 08's box-filtered checker (chapters/08_antialiasing/checker_filter.hpp) against the
// point checker.
#include <doctest/doctest.h>

#include <cmath>

#include "chapters/08_antialiasing/checker_filter.hpp"
#include "common/maths/random.hpp"

using namespace raystep;

TEST_CASE("the box-filtered checker: a point where the box is tiny, the even share where it is huge")
{
    CHECK(square_wave_average(0.5, 0.0) == 1.0);
    CHECK(square_wave_average(1.5, 0.0) == -1.0);
    CHECK(square_wave_average(-0.5, 0.0) == -1.0);  // floor(-0.5) = -1: odd
    CHECK(square_wave_average(0.5, 1.0) == doctest::Approx(1.0));   // [0, 1]: all of square 0
    CHECK(square_wave_average(0.25, 0.5) == doctest::Approx(1.0));
    CHECK(square_wave_average(1.0, 1.0) == doctest::Approx(0.0));   // half +1, half -1
    CHECK(square_wave_average(7.3, 200.0) == doctest::Approx(0.0).epsilon(0.01));
    CHECK(first_colour_share(0.5, 0.5, 0.0, 0.0) == 1.0);           // square (0, 0): even
    CHECK(first_colour_share(1.5, 0.5, 0.0, 0.0) == 0.0);           // square (1, 0): odd
    CHECK(first_colour_share(3.1, 8.7, 40.0, 40.0) == doctest::Approx(0.5).epsilon(0.02));
}

TEST_CASE("the filtered checker agrees with the point checker close up and averages far away")
{
    const Plane floor = make_plane({0.0f, 100.0f, 0.0f}, {0.0f, -1.0f, 0.0f});
    const Checker checker{vec3(0.0f), 120.0f};
    const vec3 colour(1.0f), eye(0.0f, 0.0f, -600.0f);
    const Camera camera{.eye = eye};
    Random random(7);
    int agree = 0, tries = 0;
    for (int i = 0; i < 200; ++i) {
        // Steeply down, near the eye (at height 0, the floor at y = 100): a pixel spans a
        // small part of a square.
        const vec3 through(random.uniform_float(-300.0f, 300.0f), 240.0f, 255.0f);
        const vec3 p = eye + (100.0f / through.y) * through;
        const vec3 point = checker_colour(checker, colour, surface_coordinates(floor, p));
        const vec3 filtered = filtered_checker(floor, checker, colour, camera, through, 1.0f, p);
        ++tries;
        agree += glm::length(point - filtered) < 0.05f ? 1 : 0;
    }
    CHECK(agree > tries * 9 / 10);  // all but the pixels a square's side crosses
    // Towards the horizon a pixel covers many squares: the average of the two colours.
    const vec3 through(40.0f, 0.3f, 255.0f);
    const vec3 p = eye + (100.0f / through.y) * through;
    const vec3 far = filtered_checker(floor, checker, colour, camera, through, 1.0f, p);
    CHECK(far.r == doctest::Approx(0.5f).epsilon(0.1));
}
