// Surface normals: which way a surface faces at a point. Shading needs the normal on the side
// the ray came from: a ray inside a sphere, or under a plane, sees the surface's back, and the
// outward normal would point away from it (docs/05-shading.md, "the normal inside a sphere").
// Introduced in chapter 05.
#pragma once

#include "common/shapes/sphere.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

//! region normals
// Outward: from the centre through the point. Dividing by the radius would be cheaper but is
// only unit length for a point exactly on the sphere; normalizing is exact enough anywhere.
inline vec3 sphere_normal(const Sphere& s, const vec3& p)
{
    return glm::normalize(p - s.centre);
}

// The normal turned to face the incoming ray: against its direction d.
inline vec3 facing(const vec3& normal, const vec3& d)
{
    return glm::dot(normal, d) > 0.0f ? -normal : normal;
}
//! endregion

}  // namespace raystep
