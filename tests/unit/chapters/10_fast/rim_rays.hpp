// What chapter 10's sphere tests in lanes aim at: a packet of rays near the rim of a sphere,
// some grazing, some missing by a hair, the last lane with no direction at all; centres from 1
// to 1e6 away, radii from 1e-3 to 1e4 (chapter 03's stiff cases). Shared by
// test_sphere_lanes.cpp and test_shadow_lanes.cpp.
#pragma once

#include <cmath>
#include <random>

#include "chapters/10_fast/packet.hpp"

namespace raystep::lanes_test {

using simd::floatv;

struct RimRays {
    vec3 centre;
    float radius;
    vec3 o[simd::kLanes], d[simd::kLanes];
    fast::Packet p;

    explicit RimRays(std::mt19937& gen)
    {
        std::uniform_real_distribution<float> u(-1.0f, 1.0f);
        const float distance = std::pow(10.0f, 3.0f * (u(gen) + 1.0f));
        centre = distance * glm::normalize(vec3(u(gen), u(gen), u(gen)) + vec3(0, 0, 1.5f));
        radius = std::pow(10.0f, 3.5f * u(gen) + 0.5f);
        for (int l = 0; l < simd::kLanes; ++l) {
            o[l] = vec3(u(gen), u(gen), u(gen)) * (l % 4 == 0 ? radius * 2.0f : 1.0f);
            const vec3 aim = centre + radius * (1.0f + 1e-3f * u(gen)) * glm::normalize(vec3(u(gen), u(gen), u(gen)));
            d[l] = l == simd::kLanes - 1 ? vec3(0.0f) : glm::normalize(aim - o[l]);
            p.ox[l] = o[l].x, p.oy[l] = o[l].y, p.oz[l] = o[l].z;
            p.dx[l] = d[l].x, p.dy[l] = d[l].y, p.dz[l] = d[l].z;
        }
        p.finish<false>();
    }
    fast::Offset offset() const { return fast::offset_from(p, centre.x, centre.y, centre.z); }

    // A light's distance for each lane: up to twice the distance to the centre, so that the
    // sphere is before the light for some lanes and beyond it for others.
    floatv light_distances(std::mt19937& gen) const
    {
        std::uniform_real_distribution<float> share(0.0f, 2.0f);
        floatv distance;
        for (int l = 0; l < simd::kLanes; ++l) distance[l] = share(gen) * glm::length(centre - o[l]);
        return distance;
    }
};

// 6400 rays in all, whatever the packet width.
inline constexpr int kRounds = 6400 / simd::kLanes;

}  // namespace raystep::lanes_test
