// Chapter 04's cheap first test, surely_misses (common/shapes/sphere.hpp): it may say
// "miss" only where intersect_robust finds no hit (tmin = 0), or the chapters' images would
// depend on it. Checked where that is hardest: rays aimed at the rim, origins just off the
// surface, scenes across float's whole range, and directions from 1e-5 to 1e5 long.
#include <doctest/doctest.h>

#include "common/shapes/sphere.hpp"
#include "tests/unit/support/extreme_rays.hpp"

using namespace raystep;

TEST_CASE("surely_misses says miss only where the robust test misses, from scenes 1e-30 across to 1e25")
{
    extreme::Rays rays(31);
    int wrong = 0, hits = 0, counted_out = 0;
    for (int i = 0; i < 1000000; ++i) {
        const extreme::Sphere s = rays.sphere();
        // Directions from 1e-5 to 1e5 long: the test takes those lengths, not only unit ones.
        const extreme::Ray r = rays.ray(s, i, 5.0f);
        const bool miss = surely_misses(r.origin, r.direction, glm::dot(r.direction, r.direction), s.centre, s.radius);
        const bool hit = intersect_robust(r.origin, r.direction, s.centre, s.radius).has_value();
        hits += hit;
        counted_out += miss;
        wrong += miss && hit;
    }
    CHECK(wrong == 0);
    CHECK(hits > 300000);
    CHECK(counted_out > 30000);  // and it does say miss
}
