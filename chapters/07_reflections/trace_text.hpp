// The traced pixel (trace_lab.hpp) as the lines --trace-pixel prints: each ray in the order it
// was sent, then the mix on the way back, then the pixel's bytes. docs/07-reflections.md
// quotes them.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "chapters/07_reflections/trace_lab.hpp"

namespace raystep {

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
