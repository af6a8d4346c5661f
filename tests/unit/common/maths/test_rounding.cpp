// The float steps of common/maths/vec.hpp: next_float_up and next_float_down.
#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>

#include "common/maths/random.hpp"
#include "common/maths/vec.hpp"

using namespace raystep;

TEST_CASE("next_float_up and next_float_down are std::nextafter toward plus and minus infinity")
{
    Random rng(4);
    for (const float v : {0.0f, -0.0f, 1.0f, -1.0f, 1e-40f, -1e-40f, 3e38f, -3e38f}) {
        CHECK(next_float_up(v) == std::nextafter(v, INFINITY));
        CHECK(next_float_down(v) == std::nextafter(v, -INFINITY));
    }
    for (int i = 0; i < 10000; ++i) {
        const double sign_and_size = rng.uniform(-1.0, 1.0);
        const float v = static_cast<float>(sign_and_size * rng.log_uniform(1e-30, 1e30));
        REQUIRE(next_float_up(v) == std::nextafter(v, INFINITY));
        REQUIRE(next_float_down(v) == std::nextafter(v, -INFINITY));
    }
}
