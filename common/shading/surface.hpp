// Introduced in chapter 05: the surface a ray hit, described once. surface_at() looks the object
// up a single time and works out everything shading needs there: the point (moved back onto the
// surface, chapter 06) with a bound on its rounding error, the normal turned toward the ray, the
// direction back to the eye, and the material with the colour at that point (a checker square's
// on a plane). pbrt's SurfaceInteraction and the hit record of Ray Tracing in One Weekend do the
// same job.
#pragma once

#include <cstddef>

#include "common/maths/ray.hpp"
#include "common/scene/hit.hpp"
#include "common/scene/material.hpp"
#include "common/scene/normal.hpp"
#include "common/scene/scene.hpp"
#include "common/shading/ray_offset.hpp"

namespace raystep {

//! region surface
struct Surface {
    vec3 point;         // on the surface, within `error` of it per coordinate
    vec3 error;
    vec3 normal;        // unit, facing the incoming ray
    vec3 to_eye;        // unit, back along the incoming ray
    Material material;  // its colour is the colour at `point`
};

inline Surface surface_at(const Scene& scene, const Ray& ray, const Hit& hit)
{
    const vec3 rough = ray.at(hit.t);
    if (scene.is_sphere(hit.object)) {
        const std::size_t i = static_cast<std::size_t>(hit.object);
        const Sphere& sphere = scene.spheres[i];
        const SurfacePoint at = on_sphere(sphere, rough);
        return {at.point, at.error, facing(sphere_normal(sphere, at.point), ray.direction),
                -ray.direction, scene.sphere_materials[i]};
    }
    const std::size_t i = scene.plane_index(hit.object);
    const Plane& plane = scene.planes[i];
    const SurfacePoint at = on_plane(plane, rough);
    Material m = scene.plane_materials[i];
    m.colour = checker_colour(plane, scene.plane_checkers[i], m.colour, at.point);
    return {at.point, at.error, facing(plane.normal, ray.direction), -ray.direction, m};
}
//! endregion

}  // namespace raystep
