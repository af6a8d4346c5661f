// Introduced in chapter 12 (triangles).
// A triangle mesh: corners stored once, and triangles that refer to them by index, so two
// triangles that share an edge share its two corners bit for bit. What a mesh may also carry
// from its file: a normal at each corner of each triangle (for smooth shading) and, per
// triangle, which of the file's materials it uses. Meshes come from a program
// (common/shapes/mesh_shapes.hpp) or from a file (common/scene/obj_file.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/maths/checks.hpp"
#include "common/maths/vec.hpp"
#include "common/shapes/triangle.hpp"

namespace raystep {

struct Mesh {
    std::vector<vec3> vertices;
    std::vector<std::array<int, 3>> triangles;  // indices into vertices, counter-clockwise
    // Optional, each either empty or one entry per triangle:
    std::vector<vec3> normals;                       // unit vectors the file gave
    std::vector<std::array<int, 3>> normal_indices;  // per triangle, its corners' normals
    std::vector<int> material_of;                    // per triangle, an index into the file's materials
};

inline Triangle triangle_of(const Mesh& mesh, std::size_t i)
{
    const std::array<int, 3>& k = mesh.triangles[i];
    return {mesh.vertices[static_cast<std::size_t>(k[0])],
            mesh.vertices[static_cast<std::size_t>(k[1])],
            mesh.vertices[static_cast<std::size_t>(k[2])]};
}

inline std::vector<Triangle> triangles_of(const Mesh& mesh)
{
    std::vector<Triangle> out;
    out.reserve(mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) out.push_back(triangle_of(mesh, i));
    return out;
}

// An edge of a mesh, between corners a < b, and the triangles that have it (two on a closed
// mesh, one on an open mesh's border).
struct MeshEdge {
    int a, b;
    std::vector<int> triangles;
};

// Every edge once, in the order the triangles first meet it (triangle by triangle, each one's
// edges in its own order), so that a lab drawing random points along them draws the same ones
// every run.
inline std::vector<MeshEdge> edges_of(const Mesh& mesh)
{
    std::vector<MeshEdge> edges;
    std::map<std::pair<int, int>, std::size_t> index;  // (a, b) -> its place in edges
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const std::array<int, 3>& t = mesh.triangles[i];
        for (int k = 0; k < 3; ++k) {
            const int a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
            const auto [at, added] = index.emplace(std::pair(a, b), edges.size());
            if (added) edges.push_back({a, b, {}});
            edges[at->second].triangles.push_back(static_cast<int>(i));
        }
    }
    return edges;
}

// An axis-aligned box, lo its smallest corner and hi its largest. Empty when lo > hi in some
// axis: the box of nothing, which any point enlarges to that point.
struct BoundingBox {
    vec3 lo{std::numeric_limits<float>::infinity()};
    vec3 hi{-std::numeric_limits<float>::infinity()};
};

inline bool is_empty(const BoundingBox& box)
{
    return !(box.lo.x <= box.hi.x && box.lo.y <= box.hi.y && box.lo.z <= box.hi.z);
}

// The box around the corners the triangles use. A vertex that no triangle uses (a file may
// have them, for its lines or its points) does not count: it is not part of the surface.
// Min and max of floats are exact, so the box's corners are vertices' coordinates.
inline BoundingBox mesh_bounds(const Mesh& mesh)
{
    BoundingBox box;
    for (const std::array<int, 3>& k : mesh.triangles)
        for (const int i : k) {
            const vec3& p = mesh.vertices[static_cast<std::size_t>(i)];
            box.lo = glm::min(box.lo, p);
            box.hi = glm::max(box.hi, p);
        }
    return box;
}

// The mesh scaled and moved, the same factor in every axis, so that its box's largest side is
// `size` and its box's centre is `centre`: a model of any units, anywhere, put where a scene
// wants it without editing its file. Each vertex is computed in double from the file's float
// and rounded to float once. Normals are unchanged (a uniform positive scale keeps
// directions), and so are the triangles and their winding. Unused vertices move with the rest.
inline Mesh placed_in_box(const Mesh& mesh, vec3 centre, float size)
{
    require_finite(centre, "placed_in_box: centre");
    require_positive(size, "placed_in_box: size");
    const BoundingBox box = mesh_bounds(mesh);
    if (is_empty(box)) throw SceneError("placed_in_box: the mesh has no triangles to place");
    const dvec3 lo(box.lo), hi(box.hi);
    const dvec3 extent = hi - lo;
    const double largest = glm::max(extent.x, glm::max(extent.y, extent.z));
    if (!(largest > 0.0))
        throw SceneError("placed_in_box: the mesh's corners are all one point " + describe(box.lo) +
                         ", which no scale makes " + describe(size) + " across");
    const double scale = double(size) / largest;
    const dvec3 from = (lo + hi) * 0.5;
    Mesh out = mesh;
    for (std::size_t i = 0; i < out.vertices.size(); ++i) {
        vec3& p = out.vertices[i];
        p = vec3(dvec3(centre) + (dvec3(p) - from) * scale);
        // A used vertex lands within size of centre; an unused one far from the others may not.
        require_finite(p, "placed_in_box: vertex " + std::to_string(i + 1));
    }
    return out;
}

}  // namespace raystep
