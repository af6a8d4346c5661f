// Chapter 10's packet cones (chapters/10_fast/cones.hpp): a cone skips a sphere only when no
// ray of the packet hits it.
// Built with chapter 10's own flags (-march=native), so it tests the code 10_fast runs.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "chapters/10_fast/cones.hpp"
#include "common/shapes/sphere.hpp"

using namespace raystep;

TEST_CASE("a packet's cone skips a sphere only when no ray of the packet hits it")
{
    // Packets of 16 directions close together, aimed all round spheres from 1e-3 to 1e4 in
    // radius, from 1.01 to 1e5 radii away: many graze the rim. Wherever the robust test hits
    // with any direction, the cone must keep the sphere.
    std::mt19937 gen(11);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const vec3 eye(0.0f, 0.0f, -600.0f);
    int skipped = 0, kept_hit = 0, wrong = 0;
    for (int round = 0; round < 4000; ++round) {
        const float radius = std::pow(10.0f, 3.5f * u(gen) + 0.5f);
        const float distance = radius * (round % 7 == 0 ? 1.0f + 0.01f * (u(gen) + 1.0f) : std::pow(10.0f, 2.5f * (u(gen) + 1.0f)));
        const vec3 centre = eye + distance * glm::normalize(vec3(u(gen), u(gen), u(gen)));
        // Aim near the silhouette: the centre's direction turned by about the angular radius.
        const vec3 to_centre = glm::normalize(centre - eye);
        const vec3 side = glm::normalize(glm::cross(to_centre, vec3(0.3f, 1.0f, 0.1f)));
        const float angle = std::asin(std::min(1.0f, radius / distance)) * (1.0f + 0.05f * u(gen));
        const vec3 aim = std::cos(angle) * to_centre + std::sin(angle) * side;
        float x[16], y[16], z[16];
        bool any_hit = false;
        const float spread = std::pow(10.0f, 2.0f * u(gen) - 3.0f);  // a packet 1e-5 to 1e-1 wide
        for (int l = 0; l < 16; ++l) {
            const vec3 d = glm::normalize(aim + spread * vec3(u(gen), u(gen), u(gen)));
            x[l] = d.x, y[l] = d.y, z[l] = d.z;
            any_hit |= intersect_robust(eye, d, centre, radius).has_value();
        }
        const bool keep = fast::may_hit(fast::cone_round(x, y, z, 16), fast::seen_from(eye, centre, radius));
        wrong += any_hit && !keep;
        skipped += !keep;
        kept_hit += any_hit;
    }
    INFO(skipped << " packets skipped, " << kept_hit << " with a hit");
    CHECK(wrong == 0);
    CHECK(skipped > 400);   // it does skip
    CHECK(kept_hit > 400);  // and hits near the rim were tried
    // No cone (directions wider than a right angle) and an eye inside: nothing is skipped.
    const float x[2] = {1.0f, -1.0f}, y[2] = {0.0f, 0.0f}, z[2] = {0.0f, 0.0f};
    CHECK(fast::may_hit(fast::cone_round(x, y, z, 2), fast::seen_from(eye, vec3(0.0f, 0.0f, 5000.0f), 1.0f)));
    CHECK(fast::seen_from(eye, eye + vec3(0.0f, 0.0f, 1.0f), 2.0f).surrounds);
}
