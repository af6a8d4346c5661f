// Chapter 08's scalar reference: the contract's recursive ray tracer, one ray at a time, every
// sphere tested with the robust intersection (what chapter 07's render_frame does for a scene
// of spheres). The SIMD renderer must draw the same image.
#pragma once

#include <optional>

#include "chapters/08_fast/scenes.hpp"
#include "chapters/08_fast/shading.hpp"
#include "chapters/08_fast/srgb_bytes.hpp"
#include "common/camera.hpp"
#include "common/counters.hpp"
#include "common/direction_table.hpp"
#include "common/hit.hpp"
#include "common/image.hpp"
#include "common/sphere_robust.hpp"

namespace raystep::reference {

inline std::optional<Hit> closest_hit(const SphereScene& scene, const Ray& ray, Counters& counters)
{
    std::optional<Hit> closest;
    for (int i = 0; i < static_cast<int>(scene.spheres.size()); ++i) {
        const Sphere& s = scene.spheres[static_cast<std::size_t>(i)];
        ++counters.intersection_tests;
        const std::optional<float> t = intersect_robust(ray.origin, ray.direction, s.center, s.radius);
        if (t && (!closest || *t < closest->t)) closest = Hit{*t, i};
    }
    return closest;
}

inline bool occluded(const SphereScene& scene, const Ray& ray, float distance, Counters& counters)
{
    for (const Sphere& s : scene.spheres) {
        ++counters.intersection_tests;
        const std::optional<float> t = intersect_robust(ray.origin, ray.direction, s.center, s.radius);
        if (t && *t < distance) return true;
    }
    return false;
}

inline vec3 trace(const SphereScene& scene, const Ray& ray, int depth, float weight,
                  Counters& counters)
{
    const std::optional<Hit> hit = closest_hit(scene, ray, counters);
    if (!hit) return scene.background;
    ++counters.hits;
    const std::size_t i = static_cast<std::size_t>(hit->object);
    const Material& m = scene.materials[i];
    const shading::SurfacePoint s = shading::surface_point(ray, hit->t, scene.spheres[i]);
    vec3 local = ambient_term(m);
    for (const PointLight& light : scene.lights) {
        const shading::ShadowQuery q = shading::shadow_query(s, light);
        if (!q.needs_ray) continue;
        ++counters.shadow_rays;
        if (occluded(scene, {shading::offset_origin(s, q.to_light), q.to_light}, q.distance, counters)) continue;
        local += diffuse_and_specular(m, light.intensity, q.to_light, s.normal, s.to_eye);
    }
    const float k = m.reflectivity;
    const vec3 kept = shading::kept_light(local, k);
    if (!shading::reflects(k, weight, depth, scene.max_depth)) return kept;
    ++counters.reflection_rays;
    const vec3 r = shading::reflected_direction(ray, s);
    return shading::add_reflection(kept, k, trace(scene, {shading::offset_origin(s, r), r}, depth + 1, weight * k, counters));
}

inline void render(const SphereScene& scene, const Camera& camera, const DirectionTable& table,
                   Image& image, Counters& counters)
{
    static const SrgbBytes srgb;
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            ++counters.primary_rays;
            const vec3 c = trace(scene, {camera.eye, table.at(x, y)}, 0, 1.0f, counters);
            image.set(x, y, srgb.display_value(c));
        }
}

}  // namespace raystep::reference
