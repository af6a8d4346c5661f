// Chapter 09's measurement of where a transmitted ray starts, in the style of chapter 06's
// spawn trials (chapters/06_shadows/acne_lab.hpp): on random glass spheres of one size, rays
// refracted into the sphere at points hit from outside, and out of it at points hit from
// inside. A ray going in must reach the far side (a hit much nearer than the true chord is its
// own surface found again, no hit at all means it started outside); a ray going out must not
// find the sphere again. Each ray starts at the raw hit point, at it past a fixed epsilon, or
// at chapter 06's offset origin, pushed to the far side of the surface.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>

#include "chapters/06_shadows/acne_lab.hpp"
#include "chapters/09_refraction/snell.hpp"

namespace raystep {

struct RefractSpawnStats {
    std::uint64_t rays = 0;             // transmitted rays tried (per method)
    std::uint64_t naive_failures = 0;   // raw point, tmin 0
    std::uint64_t epsilon_failures = 0; // raw point, tmin = kFixedEpsilon
    std::uint64_t offset_failures = 0;  // offset_ray_origin, tmin 0
};

// Did a transmitted ray from a point of sphere s behave? Going in (`inward`), its first hit
// must be the far side, at least half the true chord 2 r cos_t away; going out, no hit at all.
inline bool transmitted_ray_ok(const Sphere& s, const vec3& origin, const vec3& t, bool inward,
                               double chord, float tmin = 0.0f)
{
    const std::optional<float> hit = intersect_robust(origin, t, s.centre, s.radius, tmin);
    if (!inward) return !hit;
    return hit && double(*hit) * double(glm::length(t)) > 0.5 * chord;
}

//! region refract_spawn_trials
inline RefractSpawnStats refract_spawn_trials(std::uint32_t seed, int spheres, double r_lo, double r_hi,
                                              double d_lo, double d_hi, int points, float index)
{
    Random rng(seed);
    RefractSpawnStats stats;
    for (int i = 0; i < spheres; ++i) {
        const Sphere s = trial_sphere(rng, r_lo, r_hi, d_lo, d_hi);  // chapter 06's
        const float r = s.radius;
        if (!resolvable(s)) continue;
        for (int j = 0; j < 2 * points; ++j) {
            // Even j: a ray from outside going in; odd j: a ray from inside going out.
            const bool inward = j % 2 == 0;
            const double from = inward ? rng.log_uniform(1.5, 100.0) : 0.5 * rng.uniform();
            const vec3 o = s.centre + vec3(from * double(r) * rng.unit_vector());
            const double aim = inward ? 0.9 * rng.uniform() : 1.0;
            const vec3 target = s.centre + vec3(aim * double(r) * rng.unit_vector());
            const vec3 d = glm::normalize(target - o);
            const std::optional<float> t_hit = intersect_robust(o, d, s.centre, s.radius);
            if (!t_hit) continue;
            const vec3 rough = o + *t_hit * d;
            const SurfacePoint at = surface_point(s, rough);
            const vec3 n = facing(outward_normal(s, at.point), d);
            const std::optional<vec3> t = refract(d, n, inward ? 1.0f / index : index);
            if (!t) continue;  // totally reflected: no transmitted ray
            ++stats.rays;
            const double chord = 2.0 * double(r) * std::abs(glm::dot(dvec3(*t), dvec3(n)));
            if (!transmitted_ray_ok(s, rough, *t, inward, chord)) ++stats.naive_failures;
            if (!transmitted_ray_ok(s, rough, *t, inward, chord, kFixedEpsilon)) ++stats.epsilon_failures;
            const vec3 origin = offset_ray_origin(at.point, at.error, n, *t);
            if (!transmitted_ray_ok(s, origin, *t, inward, chord)) ++stats.offset_failures;
        }
    }
    return stats;
}
//! endregion

}  // namespace raystep
