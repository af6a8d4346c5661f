// Chapter 12's picture: chapter 06's shading (Phong, and a shadow ray toward every light in
// front of the surface), with both queries, the closest hit and the shadow ray's, through the
// scene's tree (scene_bvh.hpp) instead of a loop over every object.
#pragma once

#include <array>
#include <optional>
#include <variant>

#include "chapters/12_triangles/scene_bvh.hpp"
#include "chapters/12_triangles/smooth.hpp"
#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/scene/counters.hpp"
#include "common/scene/scene.hpp"
#include "common/shading/phong.hpp"
#include "common/shading/shadows.hpp"
#include "common/shading/surface.hpp"

namespace raystep {

// Chapter 06's direct_light (common/shading/shadows.hpp), its shadow query asked of the tree,
// its shadow rays from `origin`.
inline vec3 direct_light(const SceneBvh& bvh, const Scene& scene, const Surface& s, const vec3& origin,
                         Counters& counters, TreeCounters& tree)
{
    vec3 light = ambient_term(s.material);
    for (const PointLight& l : scene.lights) {
        ShadowRay shadow;
        if (!shadow_ray_toward(s, origin, l, shadow)) continue;
        ++counters.shadow_rays;
        if (bvh.occluded(shadow.ray, shadow.distance, counters, tree)) continue;
        light += diffuse_and_specular(s.material, l.intensity, shadow.ray.direction, s.normal, s.to_eye);
    }
    return light;
}

//! region shaded_surface
// The surface shading sees, and where its shadow rays start. A triangle with corner normals
// (smooth.hpp) is shaded with the blended normal, turned to the side the flat one faces; its
// shadow rays still leave the flat triangle, off it by the rounding error along the flat normal,
// from the lifted point where asked.
struct ShadedSurface {
    Surface surface;
    vec3 shadow_origin;
};

inline ShadedSurface shaded_surface(const Scene& scene, const CornerNormals* normals, const Ray& ray,
                                    const Hit& hit)
{
    Surface s = surface_at(scene, ray, hit);
    const std::array<vec3, 3>* corner = normals ? normals->of(hit.object) : nullptr;
    if (corner == nullptr) return {s, shadow_origin(s)};
    const Triangle& t = std::get<Triangle>(scene.objects[static_cast<std::size_t>(hit.object)].shape);
    const vec3 flat = s.normal;
    const vec3 blended = smooth_normal(t, *corner, s.point);
    s.normal = glm::dot(blended, flat) < 0.0f ? -blended : blended;
    // The lifted point is above the flat triangle; its own rounding is one more step of it.
    const bool lift = s.entering && normals->lifts(hit.object);
    const vec3 start = lift ? lifted_point(t, *corner, s.point) : s.point;
    const vec3 error = lift ? s.error + gamma(1) * glm::abs(start) : s.error;
    return {s, offset_ray_origin(start, error, flat, flat)};
}
//! endregion

inline vec3 shade(const Scene& scene, const SceneBvh& bvh, const CornerNormals* normals, const Ray& ray,
                  const Hit& hit, Counters& counters, TreeCounters& tree)
{
    const ShadedSurface s = shaded_surface(scene, normals, ray, hit);
    return direct_light(bvh, scene, s.surface, s.shadow_origin, counters, tree);
}

inline void render_with_bvh(const Scene& scene, const SceneBvh& bvh, const Camera& camera,
                            const DirectionTable& table, Image& image, Counters& counters, TreeCounters& tree,
                            const CornerNormals* normals = nullptr)
{
    for (int y = 0; y < camera.height; ++y) {
        for (int x = 0; x < camera.width; ++x) {
            const Ray ray{camera.eye, table.at(x, y)};
            ++counters.primary_rays;
            const std::optional<Hit> hit = bvh.closest_hit(ray, counters, tree);
            image.set(x, y, encode_srgb(hit ? shade(scene, bvh, normals, ray, *hit, counters, tree)
                                            : scene.background));
        }
    }
}

}  // namespace raystep
