// The surface a ray hit, described once. surface_at() looks the object up a single time and
// works out everything shading needs there: the point (moved back onto the surface, chapter
// 06) with a bound on its rounding error, the normal turned toward the ray, the direction back
// to the eye, whether the ray goes into the object, and the material with the colour at that
// point (a checker square's). pbrt's SurfaceInteraction and the hit record of Ray Tracing in
// One Weekend do the same job. And where a ray leaving that surface must start
// (offset_ray_origin, chapter 06): a hit point computed in float is off the true surface by a
// rounding error, and a shadow or reflection ray started there can hit its own surface at a
// tiny t ("shadow acne"). Following pbrt-v4 (section 6.8 "Managing Rounding Error"), the new
// ray starts at the point pushed along the normal, to the side the ray leaves by, just far
// enough that no point within the error bound lies on that side of the surface. The push
// scales with the coordinates, so it works for a marble and a planet alike, where a fixed
// epsilon fails one or the other. docs/06-shadows.md derives it.
// Introduced in chapter 05.
#pragma once

#include <cstddef>
#include <variant>

#include "common/maths/vec.hpp"
#include "common/scene/scene.hpp"

namespace raystep {

//! region facing
// Shading needs the normal on the side the ray came from: a ray inside a sphere, or under a
// plane, sees the surface's back, and the outward normal would point away from it
// (docs/05-shading.md, "the normal inside a sphere"). This turns it against the direction d.
inline vec3 facing(const vec3& normal, const vec3& d)
{
    return glm::dot(normal, d) > 0.0f ? -normal : normal;
}
//! endregion

//! region surface
struct Surface {
    vec3 point;         // on the surface, within `error` of it per coordinate
    vec3 error;
    vec3 normal;        // unit, facing the incoming ray
    vec3 to_eye;        // unit, back along the incoming ray
    Material material;  // its colour is the colour at `point`
    int object;         // which object of the scene (Hit::object)
    bool entering;      // the ray goes into the object here (for glass: chapter 09)
};

inline Surface surface_at(const Scene& scene, const Ray& ray, const Hit& hit)
{
    const Object& o = scene.objects[static_cast<std::size_t>(hit.object)];
    const vec3 rough = ray.at(hit.t);
    return std::visit([&](const auto& shape) {
        const SurfacePoint at = surface_point(shape, rough);
        Material m = o.material;
        m.colour = colour_at(o, shape, at.point);
        return Surface{at.point, at.error, facing(outward_normal(shape, at.point), ray.direction),
                       -ray.direction, m, hit.object, enters(shape, at.point, ray.direction)};
    }, o.shape);
}
//! endregion

//! region offset_ray_origin
// One coordinate of p moved by `offset`, then one float further the same way: p + offset is
// itself rounded, and the extra step makes sure the rounding did not undo the move.
inline float pushed(float p, float offset)
{
    const float moved = p + offset;
    if (offset > 0.0f) return next_float_up(moved);
    if (offset < 0.0f) return next_float_down(moved);
    return moved;
}

// The origin of a ray leaving point p (error bound `error`, unit normal n) in direction w.
// The error box around p reaches at most dot(|n|, error) along n; pushing p that far along
// +n or -n (the side w goes to) puts the whole box behind the start.
inline vec3 offset_ray_origin(const vec3& p, const vec3& error, const vec3& n, const vec3& w)
{
    const float d = glm::dot(glm::abs(n), error);
    const vec3 offset = glm::dot(w, n) < 0.0f ? -d * n : d * n;
    return {pushed(p.x, offset.x), pushed(p.y, offset.y), pushed(p.z, offset.z)};
}
//! endregion

}  // namespace raystep
