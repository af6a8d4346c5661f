// One pixel followed end to end: the same steps as trace() and shade() (reflections.hpp), with
// every number they compute kept, so that --trace-pixel X,Y can print them: the primary ray,
// each hit with its point, error bound and normal, each light's shadow ray and what it meets,
// the Phong terms, the reflection ray, the mix on the way back, and the pixel's bytes. The
// colour it arrives at is trace()'s to the bit (tests/unit/chapters/07_reflections/ checks
// every pixel of a frame), so the printed bytes are the image's. Its last part puts the trace
// into the lines the report prints.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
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

// The traced pixel (trace_lab.hpp) as the lines --trace-pixel prints: each ray in the order it
// was sent, then the mix on the way back, then the pixel's bytes. docs/07-reflections.md
// quotes them.

namespace trace_text_detail {

inline std::string fixed(float v, int digits)
{
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, double(v));
    return buffer;
}

inline std::string triple(const vec3& v, int digits)
{
    return "(" + fixed(v.x, digits) + ", " + fixed(v.y, digits) + ", " + fixed(v.z, digits) + ")";
}

inline std::string general(float v)
{
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.3g", double(v));
    return buffer;
}

inline std::string ray_kind(int depth) { return depth == 0 ? "primary ray" : "reflection ray " + std::to_string(depth); }

inline void light_lines(const Scene& scene, const Material& m, const TracedLight& l, std::vector<std::string>& out)
{
    const std::string name = "    light " + std::to_string(l.index) + ": ";
    if (l.behind) {
        out.push_back(name + "l.n = " + fixed(l.l_dot_n, 4) + " <= 0, behind the surface: no shadow ray, no light");
        return;
    }
    out.push_back(name + "shadow ray toward " + triple(l.shadow.ray.direction, 4) + ", " +
                  fixed(l.shadow.distance, 1) + " to the light");
    if (l.blocked) {
        out.push_back("      blocked by " + (l.blocker ? object_name(scene, l.blocker->object) + " at t = " +
                                                           fixed(l.blocker->t, 1)
                                                     : std::string("an object")) +
                      ": no diffuse, no specular");
        return;
    }
    out.push_back("      reaches it: diffuse " + general(m.diffuse) + " x l.n " + fixed(l.l_dot_n, 4) +
                  " x colour x light = " + triple(l.diffuse, 4));
    out.push_back("      specular " + general(m.specular) + " x (r.e " + fixed(l.r_dot_e, 4) + ")^" +
                  general(m.shininess) + " x light = " + triple(l.specular, 4));
}

inline void step_lines(const Scene& scene, const TracedStep& s, std::vector<std::string>& out)
{
    out.push_back(ray_kind(s.depth) + ": from " + triple(s.ray.origin, 2) + " along " + triple(s.ray.direction, 4));
    if (!s.hit) {
        out.push_back("  misses everything: the background " + triple(s.colour, 4));
        return;
    }
    const Material& m = s.surface.material;
    out.push_back("  hits " + object_name(scene, s.hit->object) + " at t = " + fixed(s.hit->t, 2) + ", point " +
                  triple(s.surface.point, 2));
    out.push_back("  error bound " + triple(s.surface.error, 6) + ", normal " + triple(s.surface.normal, 4));
    out.push_back("  colour there " + triple(m.colour, 4) + "; ambient " + general(m.ambient) + " x colour = " +
                  triple(s.ambient, 4));
    out.push_back("  shadow rays from " + triple(shadow_origin(s.surface), 2) + ", just off the surface");
    for (const TracedLight& l : s.lights) light_lines(scene, m, l, out);
    out.push_back("  local light (ambient + lights) " + triple(s.local, 4));
    const float k = m.reflectivity;
    if (k == 0.0f) {
        out.push_back("  reflectivity 0: the ray brings back the local light");
        return;
    }
    const float weight = s.weight * k;
    if (s.cut_by_depth)
        out.push_back("  reflectivity " + general(k) + ", but depth " + std::to_string(s.depth) +
                      " is the limit: no reflection ray");
    else if (s.cut_by_weight)
        out.push_back("  reflectivity " + general(k) + ", but the path weight " + general(weight) +
                      " is below the cut-off: no reflection ray");
    else
        out.push_back("  reflectivity " + general(k) + ", path weight " + general(weight) +
                      ": a reflection ray, r = d - 2 (d.n) n");
}

}  // namespace trace_text_detail

inline std::vector<std::string> trace_lines(const Scene& scene, const TracedPixel& p)
{
    using namespace trace_text_detail;
    std::vector<std::string> out{"pixel (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                                 "), followed ray by ray (y points down)"};
    for (const TracedStep& s : p.steps) step_lines(scene, s, out);
    out.push_back("back up the path: colour = (1 - k) local + k (what the reflection brought)");
    for (auto s = p.steps.rbegin(); s != p.steps.rend(); ++s) {
        const float k = s->hit ? s->surface.material.reflectivity : 0.0f;
        if (k == 0.0f) continue;  // what it brings back is on its own lines above
        if (!s->reflects) {
            out.push_back("  depth " + std::to_string(s->depth) + ": " + fixed(1.0f - k, 2) + " x " + triple(s->local, 4) +
                          ", no reflection traced, = " + triple(s->colour, 4));
            continue;
        }
        out.push_back("  depth " + std::to_string(s->depth) + ": " + fixed(1.0f - k, 2) + " x " + triple(s->local, 4) +
                      " + " + fixed(k, 2) + " x " + triple(s->reflection, 4) + " = " + triple(s->colour, 4));
    }
    const vec3 clamped = glm::clamp(p.linear, vec3(0.0f), vec3(1.0f));
    out.push_back("the pixel: linear " + triple(p.linear, 4) + ", clamped to [0, 1] " + triple(clamped, 4));
    out.push_back("  sRGB " + triple(encode_srgb(clamped), 4) + " x 255, rounded: bytes (" +
                  std::to_string(p.bytes[0]) + ", " + std::to_string(p.bytes[1]) + ", " +
                  std::to_string(p.bytes[2]) + ")");
    return out;
}

}  // namespace raystep
