// Introduced in chapter 12 (triangles).
// A triangle mesh: corners stored once, and triangles that refer to them by index, so two
// triangles that share an edge share its two corners bit for bit. What a mesh may also carry
// from its file: a normal at each corner of each triangle (for smooth shading) and, per
// triangle, which of the file's materials it uses. Meshes come from a program
// (common/shapes/mesh_shapes.hpp) or from a file (common/scene/obj_file.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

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

}  // namespace raystep
