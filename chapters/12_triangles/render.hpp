// Chapter 12's picture: chapter 06's shading (Phong, and a shadow ray toward every light in
// front of the surface), with both queries, the closest hit and the shadow ray's, through the
// scene's tree (scene_bvh.hpp) instead of a loop over every object.
#pragma once

#include <optional>

#include "chapters/12_triangles/scene_bvh.hpp"
#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/scene/counters.hpp"
#include "common/scene/scene.hpp"
#include "common/shading/phong.hpp"
#include "common/shading/shadows.hpp"
#include "common/shading/surface.hpp"

namespace raystep {

// Chapter 06's direct_light (common/shading/shadows.hpp), its shadow query asked of the tree.
inline vec3 direct_light(const SceneBvh& bvh, const Scene& scene, const Surface& s, Counters& counters,
                         TreeCounters& tree)
{
    vec3 light = ambient_term(s.material);
    const vec3 origin = shadow_origin(s);
    for (const PointLight& l : scene.lights) {
        ShadowRay shadow;
        if (!shadow_ray_toward(s, origin, l, shadow)) continue;
        ++counters.shadow_rays;
        if (bvh.occluded(shadow.ray, shadow.distance, counters, tree)) continue;
        light += diffuse_and_specular(s.material, l.intensity, shadow.ray.direction, s.normal, s.to_eye);
    }
    return light;
}

inline void render_with_bvh(const Scene& scene, const SceneBvh& bvh, const Camera& camera,
                            const DirectionTable& table, Image& image, Counters& counters, TreeCounters& tree)
{
    for (int y = 0; y < camera.height; ++y) {
        for (int x = 0; x < camera.width; ++x) {
            const Ray ray{camera.eye, table.at(x, y)};
            ++counters.primary_rays;
            const std::optional<Hit> hit = bvh.closest_hit(ray, counters, tree);
            image.set(x, y, encode_srgb(hit ? direct_light(bvh, scene, surface_at(scene, ray, *hit), counters, tree)
                                            : scene.background));
        }
    }
}

}  // namespace raystep
