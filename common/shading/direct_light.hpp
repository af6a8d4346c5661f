// The light a surface point receives straight from the point lights, with shadows: the
// ambient term, then, for every light in front of the surface that no object blocks, its
// diffuse and specular light (common/shading/phong.hpp). Chapters 06 and 07 shade with this.
#pragma once

#include "common/scene/counters.hpp"
#include "common/shading/phong.hpp"
#include "common/shading/ray_offset.hpp"
#include "common/scene/scene.hpp"
#include "common/shading/shadow_ray.hpp"

namespace raystep {

// `n` faces the incoming ray, `to_eye` points back along it, `m` has the colour at the point.
//! region direct_light
inline vec3 direct_light(const Scene& scene, const Material& m, const SurfacePoint& at,
                         const vec3& n, const vec3& to_eye, Counters& counters)
{
    vec3 light = ambient_term(m);
    for (const PointLight& l : scene.lights) {
        const vec3 to_light = l.position - at.point;
        const float distance = glm::length(to_light);
        const vec3 dir = to_light / distance;
        if (!(glm::dot(dir, n) > 0.0f)) continue;  // behind the surface: no light, no shadow ray
        ++counters.shadow_rays;
        const Ray shadow{offset_ray_origin(at.point, at.error, n, dir), dir};
        if (occluded(shadow, distance, scene, counters)) continue;
        light += diffuse_and_specular(m, l.intensity, dir, n, to_eye);
    }
    return light;
}
//! endregion

}  // namespace raystep
