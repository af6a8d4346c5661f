// Chapter 07: reflections. A reflective surface sends a ray on in the mirror direction and
// mixes what it brings back into its own colour:
//     colour = (1 - reflectivity) * local + reflectivity * trace(reflected ray)
// which is recursive, so it is bounded twice: by a maximum depth, and by the path's weight
// (the product of the reflectivities so far), below which a reflection can no longer change
// an 8-bit pixel. A reflection ray that is not traced adds nothing: the pixel keeps
// (1 - reflectivity) * local. docs/07-reflections.md walks through this file.
//
// render_frame() is also chapter 08's reference renderer (tools there call it on
// common/scene/bench_scene.hpp), so it is plain scalar code: no virtual call, no allocation per ray.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "common/camera/camera.hpp"
#include "common/scene/counters.hpp"
#include "common/shading/direct_light.hpp"
#include "common/camera/direction_table.hpp"
#include "common/shell/errors.hpp"
#include "common/image/image.hpp"
#include "common/scene/normal.hpp"
#include "common/shading/ray_offset.hpp"
#include "common/scene/scene.hpp"
#include "common/scene/scene_hit.hpp"
#include "common/image/srgb_table.hpp"

namespace raystep {

inline constexpr int kMaxDepthLimit = 16;  // the most --max-depth accepts

//! region settings
struct TraceSettings {
    int max_depth = 4;                 // primary rays are depth 0; reflections 1 .. max_depth
    float min_weight = 0.5f / 255.0f;  // half an 8-bit step: below it a path changes no pixel
};
//! endregion

// Rays traced at each depth: [0] the primary rays, [d] the reflection rays of the d-th bounce.
using DepthCounts = std::array<std::uint64_t, kMaxDepthLimit + 1>;

//! region trace
inline vec3 trace(const Scene& scene, const Ray& ray, int depth, float weight,
                  const TraceSettings& settings, Counters& counters, DepthCounts& per_depth)
{
    ++per_depth[static_cast<std::size_t>(depth)];
    const std::optional<Hit> hit = closest_hit(ray, scene, counters);
    if (!hit) return scene.background;

    const SurfacePoint at = surface_point(scene, hit->object, ray.at(hit->t));
    const vec3 n = facing(outward_normal(scene, hit->object, at.point), ray.direction);
    Material m = scene.material(hit->object);
    m.colour = scene.colour_at(hit->object, at.point);
    const vec3 local = direct_light(scene, m, at, n, -ray.direction, counters);

    const float k = m.reflectivity;
    if (k == 0.0f) return local;  // not a mirror at all
    vec3 colour = (1.0f - k) * local;
    if (depth < settings.max_depth && weight * k >= settings.min_weight) {
        const vec3 r = glm::reflect(ray.direction, n);  // d - 2 (d.n) n
        ++counters.reflection_rays;
        const Ray reflected{offset_ray_origin(at.point, at.error, n, r), r};
        colour += k * trace(scene, reflected, depth + 1, weight * k, settings, counters, per_depth);
    }
    return colour;
}
//! endregion

// One frame: a primary ray per pixel (directions from the table), traced with reflections,
// clamped and encoded to sRGB (through the table: the same bytes as encode_srgb, faster).
// Counters and per-depth counts are added to, not reset.
//! region render_frame
inline void render_frame(const Scene& scene, const Camera& camera, const DirectionTable& table,
                         const TraceSettings& settings, Image& image, Counters& counters,
                         DepthCounts& per_depth)
{
    // per_depth has room for depths 0 .. kMaxDepthLimit only.
    if (settings.max_depth < 0 || settings.max_depth > kMaxDepthLimit)
        throw UsageError("max depth must be 0 to " + std::to_string(kMaxDepthLimit) + ", got " +
                         std::to_string(settings.max_depth));
    static const SrgbTable srgb;
    for (int y = 0; y < camera.height; ++y) {
        for (int x = 0; x < camera.width; ++x) {
            const Ray ray{camera.eye, table.at(x, y)};
            ++counters.primary_rays;
            image.set(x, y, srgb.display(trace(scene, ray, 0, 1.0f, settings, counters, per_depth)));
        }
    }
}
//! endregion

// The same frame without the per-depth counts (for callers that only want the image and the
// counters, such as chapter 08's comparison).
inline void render_frame(const Scene& scene, const Camera& camera, const DirectionTable& table,
                         const TraceSettings& settings, Image& image, Counters& counters)
{
    DepthCounts per_depth{};
    render_frame(scene, camera, table, settings, image, counters, per_depth);
}

}  // namespace raystep
