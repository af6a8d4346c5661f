// Chapter 06: shadows. From every shaded point a shadow ray goes toward each light in front of
// the surface; a blocker closer than the light keeps that light out (common/shading/direct_light.hpp,
// common/shading/shadow_ray.hpp). The shadow ray starts off the surface by the hit point's rounding
// error (common/shading/ray_offset.hpp); started at the raw hit point it finds its own surface and the
// image breaks out in "acne". docs/06-shadows.md walks through this file.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "common/camera/camera.hpp"
#include "common/scene/counters.hpp"
#include "common/shading/direct_light.hpp"
#include "common/camera/direction_table.hpp"
#include "common/image/image.hpp"
#include "common/scene/normal.hpp"
#include "common/maths/random.hpp"
#include "common/shading/ray_offset.hpp"
#include "common/scene/scene.hpp"
#include "common/scene/scene_hit.hpp"
#include "common/image/srgb.hpp"

namespace raystep {

// Where shadow rays start: off the surface by the error bound, or (to show the acne) at the
// rough hit point ray.at(t) itself.
enum class ShadowOrigin { offset, naive };

//! region shade
inline vec3 shade(const Scene& scene, const Ray& ray, const Hit& hit, Counters& counters,
                  ShadowOrigin origin = ShadowOrigin::offset)
{
    const vec3 rough = ray.at(hit.t);
    const SurfacePoint at = origin == ShadowOrigin::offset
                                ? surface_point(scene, hit.object, rough)
                                : SurfacePoint{rough, vec3(0.0f)};  // no offset at all
    const vec3 n = facing(outward_normal(scene, hit.object, at.point), ray.direction);
    Material m = scene.material(hit.object);
    m.colour = scene.colour_at(hit.object, at.point);
    return direct_light(scene, m, at, n, -ray.direction, counters);
}
//! endregion

inline void render_shadowed(const Scene& scene, const Camera& camera, const DirectionTable& table,
                            Image& image, Counters& counters,
                            ShadowOrigin origin = ShadowOrigin::offset)
{
    for (int y = 0; y < camera.height; ++y) {
        for (int x = 0; x < camera.width; ++x) {
            const Ray ray{camera.eye, table.at(x, y)};
            ++counters.primary_rays;
            const std::optional<Hit> hit = closest_hit(ray, scene, counters);
            image.set(x, y, encode_srgb(hit ? shade(scene, ray, *hit, counters, origin)
                                            : scene.background));
        }
    }
}

// ---- Any-hit against closest-hit, on the shadow rays of one frame.

struct ShadowQuery {
    Ray ray;
    float distance;  // to the light
};

// The shadow rays the renderer would trace for this camera, in order.
inline std::vector<ShadowQuery> frame_shadow_rays(const Scene& scene, const Camera& camera,
                                                  const DirectionTable& table)
{
    std::vector<ShadowQuery> queries;
    Counters ignored;
    for (int y = 0; y < camera.height; ++y) {
        for (int x = 0; x < camera.width; ++x) {
            const Ray ray{camera.eye, table.at(x, y)};
            const std::optional<Hit> hit = closest_hit(ray, scene, ignored);
            if (!hit) continue;
            const SurfacePoint at = surface_point(scene, hit->object, ray.at(hit->t));
            const vec3 n = facing(outward_normal(scene, hit->object, at.point), ray.direction);
            for (const PointLight& l : scene.lights) {
                const vec3 to_light = l.position - at.point;
                const float distance = glm::length(to_light);
                const vec3 dir = to_light / distance;
                if (!(glm::dot(dir, n) > 0.0f)) continue;
                queries.push_back({{offset_ray_origin(at.point, at.error, n, dir), dir}, distance});
            }
        }
    }
    return queries;
}

// A scene where shadow rays are often blocked and have many objects to test: chapter 05's
// ground and lights under a canopy of 120 spheres in a grid, 12 across and 10 deep.
inline Scene canopy_scene(const Scene& base)
{
    Scene scene;
    scene.background = base.background;
    scene.lights = base.lights;
    for (std::size_t i = 0; i < base.planes.size(); ++i)
        scene.add_plane(base.planes[i], base.plane_materials[i], base.plane_checkers[i]);
    Material m = base.sphere_materials[0];
    for (int row = 0; row < 10; ++row)
        for (int col = 0; col < 12; ++col)
            scene.add_sphere({{-660.0f + 120.0f * float(col), -60.0f, 120.0f * float(row)}, 45.0f}, m);
    return scene;
}

// How far the shadow rays of one frame start from their hit points: the smallest and largest
// offset d = dot(|n|, error) (common/shading/ray_offset.hpp), over every hit of a primary ray.
struct OffsetRange {
    float smallest = INFINITY;
    float largest = 0.0f;
};

inline OffsetRange frame_offsets(const Scene& scene, const Camera& camera, const DirectionTable& table)
{
    OffsetRange range;
    Counters ignored;
    for (std::size_t i = 0; i < table.size(); ++i) {
        const Ray ray{camera.eye, table[i]};
        const std::optional<Hit> hit = closest_hit(ray, scene, ignored);
        if (!hit) continue;
        const SurfacePoint at = surface_point(scene, hit->object, ray.at(hit->t));
        const vec3 n = outward_normal(scene, hit->object, at.point);
        const float d = glm::dot(glm::abs(n), at.error);
        range.smallest = std::min(range.smallest, d);
        range.largest = std::max(range.largest, d);
    }
    return range;
}

//! region blocked_closest
// The shadow query asked the slow way: find the closest hit, then compare it with the light.
inline bool blocked_by_closest_hit(const ShadowQuery& q, const Scene& scene, Counters& counters)
{
    const std::optional<Hit> hit = closest_hit(q.ray, scene, counters);
    return hit && hit->t < q.distance;
}
//! endregion

// ---- Rays spawned from a sphere's surface: do they find the sphere again?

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
    const float extent = std::max({std::abs(s.center.x), std::abs(s.center.y), std::abs(s.center.z)});
    const float spacing = std::nextafter(extent, INFINITY) - extent;
    return s.radius >= 16.0f * spacing;
}

// `spheres` random spheres with radius log-uniform in [r_lo, r_hi] and centre at a distance
// log-uniform in [d_lo, d_hi] from the origin (a distance of 0 is allowed by d_hi = 0). On each,
// `points` hit points of rays from outside, and from each point `directions` rays toward random
// directions of the outer hemisphere. Each point also gets a blocker: a second sphere of the
// same radius whose surface is one radius away along the normal, and a ray along the normal
// that must find it.
//! region spawn_trials
inline SpawnStats spawn_trials(std::uint32_t seed, int spheres, double r_lo, double r_hi,
                               double d_lo, double d_hi, int points, int directions)
{
    Random rng(seed);
    SpawnStats stats;
    for (int i = 0; i < spheres; ++i) {
        const float r = static_cast<float>(rng.log_uniform(r_lo, r_hi));
        const double distance = d_hi > 0.0 ? rng.log_uniform(d_lo, d_hi) : 0.0;
        const dvec3 where = rng.unit_vector();
        const Sphere s{vec3(distance * where), r};
        if (!resolvable(s)) {
            ++stats.unresolvable;
            continue;
        }
        for (int j = 0; j < points; ++j) {
            // A ray from outside (1.5 to 100 radii from the centre) toward a point inside.
            // One random draw per statement: the order of operands within an expression is
            // unspecified, and g++ and clang++ pick differently.
            const double start = rng.log_uniform(1.5, 100.0) * double(r);
            const vec3 o = s.center + vec3(start * rng.unit_vector());
            if (glm::length(dvec3(o) - dvec3(s.center)) <= 1.01 * double(r)) continue;
            const double depth = 0.9 * double(r) * rng.uniform();
            const vec3 target = s.center + vec3(depth * rng.unit_vector());
            const vec3 d = glm::normalize(target - o);
            const std::optional<float> t = intersect_robust(o, d, s.center, s.radius);
            if (!t) continue;
            ++stats.points;
            const vec3 rough = o + *t * d;
            const SurfacePoint at = on_sphere(s, rough);
            const vec3 n = facing(sphere_normal(s, at.point), d);
            for (int k = 0; k < directions; ++k) {
                vec3 w = vec3(rng.unit_vector());
                if (glm::dot(w, n) < 0.0f) w = -w;
                if (!(glm::dot(w, n) > 0.0f)) continue;
                ++stats.rays;
                if (intersect_robust(rough, w, s.center, s.radius)) ++stats.naive_self_hits;
                if (intersect_robust(rough, w, s.center, s.radius, kFixedEpsilon))
                    ++stats.epsilon_self_hits;
                const vec3 origin = offset_ray_origin(at.point, at.error, n, w);
                if (intersect_robust(origin, w, s.center, s.radius)) ++stats.offset_self_hits;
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
