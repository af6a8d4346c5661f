// Chapter 05: shading. At the hit the renderer finds the surface normal, and every point light
// adds its diffuse and specular light by the Phong model (common/shading/phong.hpp); the sum, in
// linear light, is encoded to sRGB for the PNG. No shadows yet: every light that faces the
// surface reaches it. docs/05-shading.md walks through this file.
#pragma once

#include <optional>

#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/scene/counters.hpp"
#include "common/scene/scene.hpp"
#include "common/shading/phong.hpp"
#include "common/shading/surface.hpp"

namespace raystep {

// The light leaving a hit toward the ray's origin, in linear RGB (not clamped).
//! region shade
inline vec3 shade(const Scene& scene, const Ray& ray, const Hit& hit)
{
    const Surface s = surface_at(scene, ray, hit);
    return phong(s.material, scene.lights, s.point, s.normal, s.to_eye);
}
//! endregion

enum class Encoding { srgb, linear };

// Clamped to [0, 1], then encoded for the PNG: sRGB (the default), or written as it is
// (the too-dark "linear" image of docs/05-shading.md).
inline vec3 encode(const vec3& linear, Encoding encoding)
{
    return encoding == Encoding::srgb ? encode_srgb(linear) : glm::clamp(linear, 0.0f, 1.0f);
}

//! region render
inline void render_shaded(const Scene& scene, const Camera& camera, const DirectionTable& table,
                          Image& image, Counters& counters, Encoding encoding = Encoding::srgb)
{
    for (int y = 0; y < camera.height; ++y) {
        for (int x = 0; x < camera.width; ++x) {
            const Ray ray{camera.eye, table.at(x, y)};
            ++counters.primary_rays;
            const std::optional<Hit> hit = closest_hit(ray, scene, counters);
            image.set(x, y, encode(hit ? shade(scene, ray, *hit) : scene.background, encoding));
        }
    }
}
//! endregion

}  // namespace raystep
