// Chapter 07: reflections. A reflective surface sends a ray on in the mirror direction and
// mixes what it brings back into its own colour:
//     colour = (1 - reflectivity) * local + reflectivity * trace(reflected ray)
// which is recursive, so it is bounded twice: by a maximum depth, and by the path's weight
// (the product of the reflectivities so far), below which a reflection cannot move its pixel
// by half an 8-bit code, even after the sRGB curve. A reflection ray that is not traced adds
// nothing: the pixel keeps (1 - reflectivity) * local. docs/07-reflections.md walks through
// this file.
//
// render_frame() is also chapter 10's reference renderer (tools there call it on
// chapters/07_reflections/scenes.hpp), so it is plain scalar code: no virtual call, no allocation per ray.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/scene/counters.hpp"
#include "common/scene/scene.hpp"
#include "common/shading/shadows.hpp"
#include "common/shading/surface.hpp"

namespace raystep {


//! region min_weight
// The most light a ray can bring back from `scene`, in any channel: a surface sends at most
// its ambient part and every light's full diffuse and specular part; a mirror's mix,
// (1 - k) * local + k * reflected, is never more than the larger of the two; a miss brings the
// background.
inline float brightest_light(const Scene& scene)
{
    vec3 most = scene.background;
    auto surface = [&](const Material& m, const vec3& colour) {
        vec3 local = colour * m.ambient;
        for (const PointLight& l : scene.lights)
            local += (colour * m.diffuse + vec3(m.specular)) * l.intensity;
        most = glm::max(most, local);
    };
    for (const Object& o : scene.objects) {
        surface(o.material, o.material.colour);
        if (has_pattern(o.checker)) surface(o.material, o.checker.other_colour);
    }
    return std::max({most.r, most.g, most.b});
}

// The path weight below which a reflection cannot move its pixel by half a code: it would add
// at most weight * brightest_light in linear light; the sRGB curve is steepest at black, where
// its slope is 12.92, so the encoded value moves by at most 12.92 times that; a code is 1/255.
inline float min_weight_for(const Scene& scene)
{
    return 0.5f / (255.0f * 12.92f * std::max(brightest_light(scene), 1e-30f));
}
//! endregion

//! region settings
struct TraceSettings {
    int max_depth = 4;  // primary rays are depth 0; reflections 1 .. max_depth
    // The weight cut-off: min_weight_for(scene); this default holds for scenes whose rays
    // bring back at most 1, and 0 traces every path to max_depth.
    float min_weight = 0.5f / (255.0f * 12.92f);
};
//! endregion

// The limits `scene` is traced with: depth up to max_depth, and the weight cut-off that holds
// for this scene's lights. Chapter 10 and the bench trace with the same, so all count alike.
inline TraceSettings trace_settings_for(const Scene& scene, int max_depth)
{
    TraceSettings settings;
    settings.max_depth = max_depth;
    settings.min_weight = min_weight_for(scene);
    return settings;
}

inline vec3 trace(const Scene& scene, const Ray& ray, int depth, float weight,
                  const TraceSettings& settings, Counters& counters);

//! region trace
// The colour leaving surface `s`, hit by `ray` at `depth` with path weight `weight`.
inline vec3 shade(const Scene& scene, const Ray& ray, const Surface& s, int depth, float weight,
                  const TraceSettings& settings, Counters& counters)
{
    const vec3 local = direct_light(scene, s, counters);

    const float k = s.material.reflectivity;
    if (k == 0.0f) return local;  // not a mirror at all
    vec3 colour = (1.0f - k) * local;
    if (depth < settings.max_depth && weight * k >= settings.min_weight) {
        const vec3 r = glm::reflect(ray.direction, s.normal);  // d - 2 (d.n) n
        ++counters.reflection_rays;
        const Ray reflected{offset_ray_origin(s.point, s.error, s.normal, r), r};
        colour += k * trace(scene, reflected, depth + 1, weight * k, settings, counters);
    }
    return colour;
}

// The colour seen along `ray`: the closest hit's shade, or the background.
inline vec3 trace(const Scene& scene, const Ray& ray, int depth, float weight,
                  const TraceSettings& settings, Counters& counters)
{
    ++counters.per_depth[static_cast<std::size_t>(depth)];
    const std::optional<Hit> hit = closest_hit(ray, scene, counters);
    if (!hit) return scene.background;
    return shade(scene, ray, surface_at(scene, ray, *hit), depth, weight, settings, counters);
}
//! endregion

// One frame: a primary ray per pixel (directions from the table), traced with reflections,
// clamped and encoded to sRGB (through the table: the same bytes as encode_srgb, faster).
// The counters are added to, not reset.
//! region render_frame
inline void render_frame(const Scene& scene, const Camera& camera, const DirectionTable& table,
                         const TraceSettings& settings, Image& image, Counters& counters)
{
    // Counters::per_depth has room for depths 0 .. kMaxDepthLimit only.
    if (settings.max_depth < 0 || settings.max_depth > kMaxDepthLimit)
        throw SettingError("max depth must be 0 to " + std::to_string(kMaxDepthLimit) + ", got " +
                         std::to_string(settings.max_depth));
    static const SrgbTable srgb;
    for (int y = 0; y < camera.height; ++y) {
        for (int x = 0; x < camera.width; ++x) {
            const Ray ray{camera.eye, table.at(x, y)};
            ++counters.primary_rays;
            srgb.set_pixel(image, x, y, trace(scene, ray, 0, 1.0f, settings, counters));
        }
    }
}
//! endregion

}  // namespace raystep
