// Chapter 06: shadows. From every shaded point a shadow ray goes toward each light in front of
// the surface; a blocker closer than the light keeps that light out (common/shading/shadows.hpp).
// The shadow ray starts off the surface by the hit point's rounding error (offset_ray_origin,
// common/shading/surface.hpp); started at the raw hit point it finds its own surface and the
// image breaks out in "acne". docs/06-shadows.md walks through this file; anyhit_lab.hpp and
// acne_lab.hpp hold what the chapter measures.
#pragma once

#include <optional>

#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/scene/counters.hpp"
#include "common/scene/scene.hpp"
#include "common/shading/shadows.hpp"

namespace raystep {

// Where shadow rays start: off the surface by the error bound, or (to show the acne) at the
// rough hit point ray.at(t) itself.
enum class ShadowOrigin { offset, naive };

//! region shade
inline vec3 shade(const Scene& scene, const Ray& ray, const Hit& hit, Counters& counters,
                  ShadowOrigin origin = ShadowOrigin::offset)
{
    Surface s = surface_at(scene, ray, hit);
    if (origin == ShadowOrigin::naive) {
        s.point = ray.at(hit.t);  // the rough point, and no offset at all
        s.error = vec3(0.0f);
    }
    return direct_light(scene, s, counters);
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

}  // namespace raystep
