// Chapter 09: shadows through glass. A shadow ray does not stop at a transparent object: it
// goes on, keeping at each of its surfaces the object's transparency, and inside it what
// Beer-Lambert absorption lets through over the length it travels there. An opaque object
// still stops it. The light is not bent on its way (no caustics: a shadow ray goes straight to
// its point light, and a bent one would miss it), so a glass sphere casts a pale, tinted
// shadow where real glass would focus the light into a bright spot.
// A scene without transparent objects never gets here: it is lit by chapter 06's
// direct_light, whose shadow rays stop at the first blocker.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <variant>

#include "common/scene/counters.hpp"
#include "common/scene/scene.hpp"
#include "common/shading/shadows.hpp"
#include "common/shapes/plane.hpp"
#include "common/shapes/sphere.hpp"
#include "common/shapes/triangle.hpp"

namespace raystep {

inline bool has_transparent_objects(const Scene& scene)
{
    for (const Object& o : scene.objects)
        if (o.material.transparency > 0.0f) return true;
    return false;
}

// Beer-Lambert: the share of light left after `length` through a medium absorbing `absorption`
// per unit length, per channel.
inline vec3 beer_lambert(const vec3& absorption, float length)
{
    return glm::exp(-absorption * length);
}

// A triangle (chapter 12) in the way keeps its transparency's share, as a plane does below: one
// triangle has no inside. (Absorption inside a closed glass mesh would need the ray's two
// crossings of it paired up; chapter 12's meshes are opaque.)
inline vec3 share_through(const Triangle& t, const Material& m, const Ray& ray, float distance)
{
    const std::optional<TriangleHit> hit = intersect_watertight(t, ray.origin, ray.direction);
    return hit && hit->t < distance ? vec3(m.transparency) : vec3(1.0f);
}

//! region transmittance
// The share of light a shadow ray of length `distance` keeps past one sphere of material m: 0
// if the sphere is opaque and in the way, else its transparency for every surface crossed and
// the absorption inside. Both roots in front of the origin: the ray crosses it whole; one: the
// ray starts inside and crosses its surface once.
inline vec3 share_through(const Sphere& s, const Material& m, const Ray& ray, float distance)
{
    const float a = glm::dot(ray.direction, ray.direction);
    const std::optional<float> t_a = intersect(s, ray, a, 0.0f);
    if (!t_a || *t_a >= distance) return vec3(1.0f);
    if (m.transparency == 0.0f) return vec3(0.0f);
    const std::optional<float> t_b = intersect_robust(ray.origin, ray.direction, s.centre, s.radius, *t_a);
    const float enter = t_b ? *t_a : 0.0f;
    const float leave = std::min(t_b ? *t_b : *t_a, distance);
    const int surfaces = (t_b ? 1 : 0) + (leave < distance ? 1 : 0);
    return std::pow(m.transparency, static_cast<float>(surfaces)) * beer_lambert(m.absorption, leave - enter);
}

// A plane in the way keeps its transparency's share (it has no inside to absorb in).
inline vec3 share_through(const Plane& p, const Material& m, const Ray& ray, float distance)
{
    const std::optional<float> t = intersect_plane(ray.origin, ray.direction, p.point, p.normal);
    return t && *t < distance ? vec3(m.transparency) : vec3(1.0f);
}

// What reaches the end of a shadow ray of length `distance` through the objects on its way:
// the product of every object's share, 0 as soon as one stops it.
inline vec3 transmittance(const Ray& ray, float distance, const Scene& scene, Counters& counters)
{
    vec3 through(1.0f);
    std::uint64_t tests = 0;
    for (const Object& o : scene.objects) {
        ++tests;
        through *= std::visit([&](const auto& shape) { return share_through(shape, o.material, ray, distance); },
                              o.shape);
        if (through == vec3(0.0f)) break;
    }
    counters.intersection_tests += tests;
    counters.hits += through != vec3(1.0f);
    return through;
}
//! endregion

// Chapter 06's direct_light, with shadow rays that pass through glass.
inline vec3 direct_light_through_glass(const Scene& scene, const Surface& s, Counters& counters)
{
    vec3 light = ambient_term(s.material);
    const vec3 origin = shadow_origin(s);
    for (const PointLight& l : scene.lights) {
        ShadowRay shadow;
        if (!shadow_ray_toward(s, origin, l, shadow)) continue;
        ++counters.shadow_rays;
        const vec3 through = transmittance(shadow.ray, shadow.distance, scene, counters);
        if (through == vec3(0.0f)) continue;
        light += through * diffuse_and_specular(s.material, l.intensity, shadow.ray.direction,
                                                s.normal, s.to_eye);
    }
    return light;
}

}  // namespace raystep
