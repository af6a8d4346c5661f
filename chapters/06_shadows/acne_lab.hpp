// Chapter 06's second measurement: rays spawned from the surfaces of random spheres of every
// size, started at the raw hit point, past a fixed epsilon, or at the renderer's offset origin
// (offset_ray_origin, common/shading/surface.hpp): how many find their own sphere again, how many miss a
// blocker right next to them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "common/maths/random.hpp"
#include "common/shading/surface.hpp"
#include "common/shapes/sphere.hpp"

namespace raystep {

inline constexpr float kFixedEpsilon = 1e-3f;  // a common choice: skip hits closer than this

struct SpawnStats {
    std::uint64_t unresolvable = 0;    // spheres smaller than the float spacing: skipped
    std::uint64_t points = 0;          // hit points tried
    std::uint64_t rays = 0;            // outward rays spawned from them (per method)
    std::uint64_t naive_self_hits = 0;   // from the rough point, tmin 0
    std::uint64_t epsilon_self_hits = 0; // from the rough point, tmin = kFixedEpsilon
    std::uint64_t offset_self_hits = 0;  // from offset_ray_origin, tmin 0
    std::uint64_t blockers = 0;          // a sphere of the same radius, a radius away
    std::uint64_t epsilon_missed = 0;    // ... that the fixed epsilon skipped
    std::uint64_t offset_missed = 0;     // ... that the offset origin skipped
};

// Floats near a coordinate x are spaced about |x| / 2^23 apart. A sphere whose radius is not
// well above that spacing at its centre has next to no representable points on it: no hit
// point, normal or offset computed in float means anything there (the computed normal snaps
// to an axis and may point inward). Such a sphere cannot be drawn in float at all; we require
// a radius of at least 16 spacings (failures were seen up to 2 spacings, never above).
inline bool resolvable(const Sphere& s)
{
    const float extent = std::max({std::abs(s.centre.x), std::abs(s.centre.y), std::abs(s.centre.z)});
    const float spacing = std::nextafter(extent, INFINITY) - extent;
    return s.radius >= 16.0f * spacing;
}

// `spheres` random spheres with radius log-uniform in [r_lo, r_hi] and centre at a distance
// log-uniform in [d_lo, d_hi] from the origin (a distance of 0 is allowed by d_hi = 0). On each,
// `points` hit points of rays from outside, and from each point `directions` rays toward random
// directions of the outer hemisphere. Each point also gets a blocker: a second sphere of the
// same radius whose surface is one radius away along the normal, and a ray along the normal
// that must find it.
// A sphere for the trials: radius log-uniform in [r_lo, r_hi], centre at a distance
// log-uniform in [d_lo, d_hi] from the origin (0 when d_hi is 0), in a random direction.
inline Sphere trial_sphere(Random& rng, double r_lo, double r_hi, double d_lo, double d_hi)
{
    const float r = static_cast<float>(rng.log_uniform(r_lo, r_hi));
    const double distance = d_hi > 0.0 ? rng.log_uniform(d_lo, d_hi) : 0.0;
    const dvec3 where = rng.unit_vector();
    return {vec3(distance * where), r};
}

//! region spawn_trials
inline SpawnStats spawn_trials(std::uint32_t seed, int spheres, double r_lo, double r_hi,
                               double d_lo, double d_hi, int points, int directions)
{
    Random rng(seed);
    SpawnStats stats;
    for (int i = 0; i < spheres; ++i) {
        const Sphere s = trial_sphere(rng, r_lo, r_hi, d_lo, d_hi);
        const float r = s.radius;
        if (!resolvable(s)) {
            ++stats.unresolvable;
            continue;
        }
        for (int j = 0; j < points; ++j) {
            // A ray from outside (1.5 to 100 radii from the centre) toward a point inside.
            // One random draw per statement: the order of operands within an expression is
            // unspecified, and g++ and clang++ pick differently.
            const double start = rng.log_uniform(1.5, 100.0) * double(r);
            const vec3 o = s.centre + vec3(start * rng.unit_vector());
            if (glm::length(dvec3(o) - dvec3(s.centre)) <= 1.01 * double(r)) continue;
            const double depth = 0.9 * double(r) * rng.uniform();
            const vec3 target = s.centre + vec3(depth * rng.unit_vector());
            const vec3 d = glm::normalize(target - o);
            const std::optional<float> t = intersect_robust(o, d, s.centre, s.radius);
            if (!t) continue;
            ++stats.points;
            const vec3 rough = o + *t * d;
            const SurfacePoint at = surface_point(s, rough);
            const vec3 n = facing(outward_normal(s, at.point), d);
            for (int k = 0; k < directions; ++k) {
                vec3 w = vec3(rng.unit_vector());
                if (glm::dot(w, n) < 0.0f) w = -w;
                if (!(glm::dot(w, n) > 0.0f)) continue;
                ++stats.rays;
                if (intersect_robust(rough, w, s.centre, s.radius)) ++stats.naive_self_hits;
                if (intersect_robust(rough, w, s.centre, s.radius, kFixedEpsilon))
                    ++stats.epsilon_self_hits;
                const vec3 origin = offset_ray_origin(at.point, at.error, n, w);
                if (intersect_robust(origin, w, s.centre, s.radius)) ++stats.offset_self_hits;
            }
            const vec3 blocker = vec3(dvec3(at.point) + 2.0 * double(r) * dvec3(n));
            ++stats.blockers;
            if (!intersect_robust(rough, n, blocker, r, kFixedEpsilon)) ++stats.epsilon_missed;
            const vec3 origin = offset_ray_origin(at.point, at.error, n, n);
            if (!intersect_robust(origin, n, blocker, r)) ++stats.offset_missed;
        }
    }
    return stats;
}
//! endregion

}  // namespace raystep
