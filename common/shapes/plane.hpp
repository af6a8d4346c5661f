// A plane: every point p with dot(p - point, normal) = 0. Everything the tracer knows about
// planes is here, as common/shapes/sphere.hpp has it for spheres: the intersection (chapter 04),
// the normal, the point moved back onto the plane with its error bound (chapter 06), the
// plane's two axes and the surface coordinates a texture reads, and the checks of its values.
// The normal is stored at unit length (make_plane normalizes it); which way it points does not
// matter to the intersection, only to the side a normal faces before shading turns it toward
// the ray (common/shading/surface.hpp).
// Introduced in chapter 02, whose scenes may hold planes (common/scene/scene.hpp); chapter 04
// draws the first.
#pragma once

#include <cmath>
#include <optional>
#include <string>

#include "common/maths/checks.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

struct Plane {
    vec3 point;   // any point on the plane
    vec3 normal;  // unit length
};

inline const char* shape_name(const Plane&) { return "plane"; }

// A zero or non-finite normal has no direction to normalize: that plane does not exist.
inline void validate(const Plane& plane, const std::string& name)
{
    require_finite(plane.point, name + ": point");
    require_finite(plane.normal, name + ": normal");
    const float n2 = glm::dot(plane.normal, plane.normal);
    if (!(n2 > 0.0f) || !std::isfinite(n2))
        throw SceneError(name + ": normal must have a non-zero finite length, got " +
                         describe(plane.normal));
}

// The plane through `point` with normal along `normal`, which need not be unit length.
inline Plane make_plane(const vec3& point, const vec3& normal, const std::string& name = "plane")
{
    validate(Plane{point, normal}, name);
    return {point, glm::normalize(normal)};
}

// Substitute the ray into the plane's equation, which is linear in t: the t of the hit beyond
// tmin, or nothing. A ray parallel to the plane (or lying in it) never crosses it, and a plane
// behind the origin gives t <= tmin. The sign of the normal does not matter, so the plane is
// hit from either side. docs/04-planes.md derives it.
//! region intersect_plane
template <typename T>
std::optional<T> intersect_plane(const vec3_t<T>& origin, const vec3_t<T>& direction,
                                 const vec3_t<T>& point, const vec3_t<T>& normal, T tmin = T(0))
{
    const T denominator = glm::dot(direction, normal);  // 0: the ray runs parallel
    if (denominator == T(0)) return std::nullopt;
    const T t = glm::dot(point - origin, normal) / denominator;
    if (t > tmin && std::isfinite(t)) return t;  // NaN fails the comparison too
    return std::nullopt;
}
//! endregion

// What a scene's closest-hit loop asks of a plane (`a`, the ray's direction squared, is a
// sphere's business: a plane needs nothing computed per ray).
inline std::optional<float> intersect(const Plane& p, const Ray& ray, float /*a*/, float tmin)
{
    return intersect_plane(ray.origin, ray.direction, p.point, p.normal, tmin);
}

inline vec3 outward_normal(const Plane& p, const vec3& /*point*/) { return p.normal; }

// Does a ray in direction d cross to the side behind the plane (against its normal)?
inline bool enters(const Plane& p, const vec3& /*point*/, const vec3& d)
{
    return glm::dot(p.normal, d) < 0.0f;
}

// A rough hit point moved back onto the plane: remove its distance along the normal. That
// distance is a dot product of coordinates no bigger than |p| + |q|; a handful of roundings of
// that size bound what is left (docs/06-shadows.md).
//! region reproject_plane
inline SurfacePoint surface_point(const Plane& plane, const vec3& rough)
{
    const vec3 p = rough - glm::dot(rough - plane.point, plane.normal) * plane.normal;
    return {p, gamma(7) * (glm::abs(p) + glm::abs(rough) + glm::abs(plane.point))};
}
//! endregion

//! region plane_coordinates
// Two unit directions in the plane, at right angles: any vector not along the normal, crossed
// with it, lies in the plane.
inline void plane_axes(const vec3& normal, vec3& u, vec3& v)
{
    const vec3 helper = std::abs(normal.x) < 0.9f ? vec3(1, 0, 0) : vec3(0, 0, 1);
    u = glm::normalize(glm::cross(helper, normal));
    v = glm::cross(normal, u);
}

// Where on the plane p is, for a texture: its offset from the plane's point along the two axes.
inline glm::vec2 surface_coordinates(const Plane& plane, const vec3& p)
{
    vec3 u, v;
    plane_axes(plane.normal, u, v);
    const vec3 local = p - plane.point;
    return {glm::dot(local, u), glm::dot(local, v)};
}
//! endregion

}  // namespace raystep
