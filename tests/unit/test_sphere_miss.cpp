// Chapter 04's cheap first test, surely_misses (common/shapes/sphere_miss.hpp): it may say
// "miss" only where intersect_robust finds no hit (tmin = 0), or the chapters' images would
// depend on it. Checked where that is hardest: rays aimed at the rim, origins just off the
// surface, scenes across float's whole range, and directions from 1e-5 to 1e5 long.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "common/shapes/sphere_miss.hpp"
#include "common/shapes/sphere_robust.hpp"

using namespace raystep;

TEST_CASE("surely_misses says miss only where the robust test misses, from scenes 1e-30 across to 1e25")
{
    std::mt19937 gen(31);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    auto unit = [&] {
        const vec3 v(u(gen), u(gen), u(gen));
        return v / (glm::length(v) + 1e-30f);
    };
    int wrong = 0, hits = 0, counted_out = 0;
    for (int i = 0; i < 1000000; ++i) {
        const float scale = std::pow(10.0f, 27.5f * u(gen) - 2.5f);
        const float radius = scale * std::pow(10.0f, 3.0f * u(gen));
        const vec3 centre = 10.0f * scale * vec3(u(gen), u(gen), u(gen));
        const vec3 origin = i % 4 == 1 ? centre + radius * (1.0f + 1e-6f * u(gen)) * unit()
                                       : 20.0f * scale * vec3(u(gen), u(gen), u(gen));
        const vec3 rim = centre + radius * (1.0f + (i % 2 == 1 ? 1e-3f : 1e-6f) * u(gen)) * unit();
        const vec3 aim = i % 8 == 7 ? unit() : rim - origin;
        const float length = glm::length(aim);
        // Directions from 1e-5 to 1e5 long: the test takes those lengths, not only unit ones.
        const vec3 d = (length > 0.0f && std::isfinite(length) ? aim / length : unit()) * std::pow(10.0f, 5.0f * u(gen));
        const bool miss = surely_misses(origin, d, glm::dot(d, d), centre, radius);
        const bool hit = intersect_robust(origin, d, centre, radius).has_value();
        hits += hit;
        counted_out += miss;
        wrong += miss && hit;
    }
    CHECK(wrong == 0);
    CHECK(hits > 300000);
    CHECK(counted_out > 30000);  // and it does say miss
}
