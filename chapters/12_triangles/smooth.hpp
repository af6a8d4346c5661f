// Smooth shading: a normal at each corner of a triangle (a model's file gives them; an
// icosphere's are the sphere's own), blended across the triangle by the hit point's
// barycentric weights, so that light changes smoothly from one facet to the next (Phong's
// interpolation of normals, 1975). The triangle stays flat: only shading sees the blended
// normal, and a ray leaving the surface still starts off the true, flat triangle.
//
// That brings the shadow terminator problem: near the line where a curved surface turns away
// from the light, the blended normal still faces the light, so the point is lit, but the shadow
// ray toward the light leaves the flat triangle at a grazing angle and runs into the mesh's
// own neighbouring triangles: a dark, jagged band following the facets. The remedy measured
// here is Hanika's (Johannes Hanika, "Hacking the Shadow Terminator", Ray Tracing Gems II,
// 2021): start shadow rays from the point lifted onto the curved surface that the corner
// normals describe. For each corner, p is projected onto the plane through that corner at
// right angles to its normal, when p lies below that plane, and the three projections are
// averaged with p's barycentric weights:
//   p' = p - sum_i w_i min(0, (p - v_i) . n_i) n_i
// On a flat part (all normals the geometric one) p' = p, so nothing changes there.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "common/maths/vec.hpp"
#include "common/shapes/mesh.hpp"
#include "common/shapes/triangle.hpp"

namespace raystep {

// The corner normals of the scene's smooth triangles: normals_of[object] is an index into
// `corners`, or -1 for an object shaded flat (a sphere, a plane, a triangle without them).
struct CornerNormals {
    std::vector<std::array<vec3, 3>> corners;
    std::vector<int> normals_of;
    // Per object: start its shadow rays from the lifted point (lifted_point below); empty or
    // false: from the flat triangle.
    std::vector<bool> lifted;

    bool lifts(int object) const
    {
        return object >= 0 && static_cast<std::size_t>(object) < lifted.size() &&
               lifted[static_cast<std::size_t>(object)];
    }

    const std::array<vec3, 3>* of(int object) const
    {
        if (object < 0 || static_cast<std::size_t>(object) >= normals_of.size()) return nullptr;
        const int k = normals_of[static_cast<std::size_t>(object)];
        return k < 0 ? nullptr : &corners[static_cast<std::size_t>(k)];
    }
};

// The weights of a, b and c for a point p of the triangle's plane: each the area of the
// triangle p makes with the opposite edge over the whole area, signed along the normal. In
// double: p is on the triangle only to float's precision, and the small areas near a corner
// would lose their digits in float.
inline dvec3 barycentric_at(const Triangle& t, const vec3& p)
{
    const dvec3 a(t.a), b(t.b), c(t.c), q(p);
    const dvec3 n = glm::cross(b - a, c - a);
    const double whole = glm::dot(n, n);
    const double wa = glm::dot(n, glm::cross(c - b, q - b)) / whole;
    const double wb = glm::dot(n, glm::cross(a - c, q - c)) / whole;
    return {wa, wb, 1.0 - wa - wb};
}

//! region smooth_normal
// The blended normal at p: the corner normals weighted by p's barycentric weights, made unit.
inline vec3 smooth_normal(const Triangle& t, const std::array<vec3, 3>& n, const vec3& p)
{
    const dvec3 w = barycentric_at(t, p);
    return vec3(glm::normalize(w.x * dvec3(n[0]) + w.y * dvec3(n[1]) + w.z * dvec3(n[2])));
}
//! endregion

//! region lifted_point
// Hanika's p': p moved up onto the curved surface the corner normals describe (see the top of
// this file). Only corners whose tangent plane p lies below push it.
inline vec3 lifted_point(const Triangle& t, const std::array<vec3, 3>& n, const vec3& p)
{
    const dvec3 w = barycentric_at(t, p);
    const dvec3 q(p);
    const dvec3 corners[3] = {dvec3(t.a), dvec3(t.b), dvec3(t.c)};
    const double weights[3] = {w.x, w.y, w.z};
    dvec3 lifted = q;
    for (int i = 0; i < 3; ++i) {
        const dvec3 ni(n[static_cast<std::size_t>(i)]);
        const double below = std::min(0.0, glm::dot(q - corners[i], ni));
        lifted -= weights[i] * below * ni;
    }
    return vec3(lifted);
}
//! endregion

// The corner normals of a mesh (if its file gave them) for the scene's objects first_object on,
// one per triangle in order, as add_mesh made them; a triangle add_mesh left out (zero area)
// is skipped in the same way. With `lift`, their shadow rays start from the lifted point.
inline void add_corner_normals(CornerNormals& normals, const Mesh& mesh, int first_object, bool lift)
{
    if (mesh.normal_indices.size() != mesh.triangles.size()) return;
    int object = first_object;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        if (has_zero_area(triangle_of(mesh, i))) continue;
        if (normals.normals_of.size() <= static_cast<std::size_t>(object)) {
            normals.normals_of.resize(static_cast<std::size_t>(object) + 1, -1);
            normals.lifted.resize(static_cast<std::size_t>(object) + 1, false);
        }
        normals.lifted[static_cast<std::size_t>(object)] = lift;
        const std::array<int, 3>& k = mesh.normal_indices[i];
        normals.corners.push_back({mesh.normals[static_cast<std::size_t>(k[0])],
                                   mesh.normals[static_cast<std::size_t>(k[1])],
                                   mesh.normals[static_cast<std::size_t>(k[2])]});
        normals.normals_of[static_cast<std::size_t>(object)] = static_cast<int>(normals.corners.size()) - 1;
        ++object;
    }
}

// An icosphere's corner normals are the sphere's: each corner's direction from the centre.
inline Mesh with_sphere_normals(Mesh mesh, const vec3& centre)
{
    mesh.normals.clear();
    for (const vec3& v : mesh.vertices) mesh.normals.push_back(glm::normalize(v - centre));
    mesh.normal_indices = mesh.triangles;
    return mesh;
}

}  // namespace raystep
