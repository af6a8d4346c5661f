// Rays for holding a cheap first test to intersect_robust where that is hardest: a sphere in
// a scene anywhere from 1e-30 to 1e25 across, ray origins anywhere in the scene or just off
// the surface, aimed within 1e-3 or 1e-6 of the rim, with directions of many lengths. There
// |f|^2, b'^2 and a c overflow or underflow, and a test that trusts them says "miss" wrongly.
// Shared by common/shapes/test_sphere_miss.cpp (chapter 04's surely_misses) and
// chapters/10_fast/test_shadow_lanes.cpp (chapter 10's surely_missed).
#pragma once

#include <cmath>
#include <random>

#include "common/maths/vec.hpp"

namespace raystep::extreme {

struct Sphere {
    vec3 centre;
    float radius;
    float scale;  // the size of its scene
};

struct Ray {
    vec3 origin, direction;
};

class Rays {
public:
    explicit Rays(unsigned seed) : gen_(seed) {}

    float uniform() { return u_(gen_); }  // in [-1, 1]

    // A scene 10^-30 to 10^25 across, and a sphere in it 10^-3 to 10^3 times that size.
    Sphere sphere()
    {
        const float scale = std::pow(10.0f, 27.5f * uniform() - 2.5f);
        const float radius = scale * std::pow(10.0f, 3.0f * uniform());
        return {10.0f * scale * vec3(uniform(), uniform(), uniform()), radius, scale};
    }

    // Ray number `ray` toward s, `decades` being how far its direction's length strays from
    // 1 (10^-decades to 10^decades). The kinds take turns by number: every fourth starts just
    // off the surface, every other one is aimed within 1e-3 of the rim (the rest within
    // 1e-6), and every eighth has a random direction.
    Ray ray(const Sphere& s, int ray, float decades)
    {
        const vec3 o = ray % 4 == 1 ? s.centre + s.radius * (1.0f + 1e-6f * uniform()) * unit()
                                    : 20.0f * s.scale * vec3(uniform(), uniform(), uniform());
        const vec3 rim = s.centre + s.radius * (1.0f + (ray % 2 == 1 ? 1e-3f : 1e-6f) * uniform()) * unit();
        const vec3 aim = ray % 8 == 7 ? unit() : rim - o;
        const float length = glm::length(aim);
        const vec3 d = length > 0.0f && std::isfinite(length) ? aim / length : unit();
        return {o, d * std::pow(10.0f, decades * uniform())};
    }

private:
    vec3 unit()
    {
        const vec3 v(uniform(), uniform(), uniform());
        return v / (glm::length(v) + 1e-30f);
    }

    std::mt19937 gen_;
    std::uniform_real_distribution<float> u_{-1.0f, 1.0f};
};

}  // namespace raystep::extreme
