// One pixel followed end to end: the same steps as trace() and shade() (reflections.hpp), with
// every number they compute kept, so that --trace-pixel X,Y can print them: the primary ray,
// each hit with its point, error bound and normal, each light's shadow ray and what it meets,
// the Phong terms, the reflection ray, the mix on the way back, and the pixel's bytes. The
// colour it arrives at is trace()'s to the bit (chapter 07's test_reflections.cpp in tests/unit/
// checks every pixel of a frame), so the printed bytes are the image's.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "chapters/07_reflections/reflections.hpp"

namespace raystep {

// What one light does at one surface point.
struct TracedLight {
    int index = 0;
    bool behind = false;   // l . n <= 0: no light and no shadow ray
    ShadowRay shadow{};
    bool blocked = false;  // occluded() said so
    std::optional<Hit> blocker;  // the nearest object on the shadow ray, if before the light
    float l_dot_n = 0.0f, r_dot_e = 0.0f;
    vec3 diffuse{0.0f}, specular{0.0f};  // what it adds when it is not blocked
};

// One ray of the path and what it found.
struct TracedStep {
    int depth = 0;
    float weight = 1.0f;  // the path's weight when this ray was sent
    Ray ray{};
    std::optional<Hit> hit;
    Surface surface{};
    vec3 ambient{0.0f};
    std::vector<TracedLight> lights;
    vec3 local{0.0f};         // ambient + every unblocked light
    bool reflects = false;    // a reflection ray was sent from here
    bool cut_by_depth = false, cut_by_weight = false;  // a mirror that sent none, and why
    vec3 reflection{0.0f};    // what the reflection ray brought back
    vec3 colour{0.0f};        // what this ray brings back
};

struct TracedPixel {
    int x = 0, y = 0;
    std::vector<TracedStep> steps;  // in the order the rays were sent: depth 0, 1, ...
    vec3 linear{0.0f};              // the pixel's colour before the clamp
    std::array<int, 3> bytes{};
};

namespace trace_detail {

inline TracedLight follow_light(const Scene& scene, const Surface& s, const vec3& origin, int index,
                                Counters& counters)
{
    const PointLight& l = scene.lights[static_cast<std::size_t>(index)];
    TracedLight t;
    t.index = index;
    t.behind = !shadow_ray_toward(s, origin, l, t.shadow);
    t.l_dot_n = glm::dot(glm::normalize(l.position - s.point), s.normal);
    if (t.behind) return t;
    t.blocked = occluded(t.shadow.ray, t.shadow.distance, scene, counters);
    const std::optional<Hit> nearest = closest_hit(t.shadow.ray, scene, counters);
    if (nearest && nearest->t < t.shadow.distance) t.blocker = nearest;
    // The two terms of diffuse_and_specular, apart (it adds them in this order).
    const Material& m = s.material;
    t.l_dot_n = glm::dot(t.shadow.ray.direction, s.normal);
    t.diffuse = m.colour * l.intensity * (m.diffuse * t.l_dot_n);
    t.r_dot_e = glm::dot(glm::reflect(-t.shadow.ray.direction, s.normal), s.to_eye);
    if (t.r_dot_e > 0.0f) t.specular = l.intensity * (m.specular * power(t.r_dot_e, m.shininess));
    return t;
}

// trace() and shade() of reflections.hpp, step by step, each step kept in `path`.
inline vec3 follow(const Scene& scene, const Ray& ray, int depth, float weight, const TraceSettings& settings,
                   std::vector<TracedStep>& path)
{
    Counters counters;  // the trace's own: the frame's counts stay the frame's
    const std::size_t at = path.size();
    path.push_back({});
    TracedStep& step = path[at];
    step.depth = depth;
    step.weight = weight;
    step.ray = ray;
    step.hit = closest_hit(ray, scene, counters);
    if (!step.hit) return path[at].colour = scene.background;
    const Surface s = surface_at(scene, ray, *step.hit);
    step.surface = s;
    // direct_light(), with each light kept.
    vec3 local = ambient_term(s.material);
    step.ambient = local;
    const vec3 origin = shadow_origin(s);
    for (int i = 0; i < static_cast<int>(scene.lights.size()); ++i) {
        const TracedLight light = follow_light(scene, s, origin, i, counters);
        if (!light.behind && !light.blocked)
            local += diffuse_and_specular(s.material, scene.lights[static_cast<std::size_t>(i)].intensity,
                                          light.shadow.ray.direction, s.normal, s.to_eye);
        step.lights.push_back(light);
    }
    step.local = local;
    const float k = s.material.reflectivity;
    if (k == 0.0f) return path[at].colour = local;
    vec3 colour = (1.0f - k) * local;
    step.cut_by_depth = depth >= settings.max_depth;
    step.cut_by_weight = !step.cut_by_depth && !(weight * k >= settings.min_weight);
    if (!step.cut_by_depth && !step.cut_by_weight) {
        step.reflects = true;
        const vec3 r = glm::reflect(ray.direction, s.normal);
        const Ray reflected{offset_ray_origin(s.point, s.error, s.normal, r), r};
        const vec3 back = follow(scene, reflected, depth + 1, weight * k, settings, path);
        path[at].reflection = back;  // `step` may have moved: path grew
        colour += k * back;
    }
    return path[at].colour = colour;
}

}  // namespace trace_detail

// Pixel (x, y) of the frame render_frame() draws, followed end to end.
inline TracedPixel trace_pixel(const Scene& scene, const Camera& camera, const DirectionTable& table,
                               const TraceSettings& settings, int x, int y)
{
    TracedPixel p;
    p.x = x;
    p.y = y;
    p.linear = trace_detail::follow(scene, Ray{camera.eye, table.at(x, y)}, 0, 1.0f, settings, p.steps);
    static const SrgbTable srgb;
    p.bytes = {srgb.byte(p.linear.r), srgb.byte(p.linear.g), srgb.byte(p.linear.b)};
    return p;
}

}  // namespace raystep
