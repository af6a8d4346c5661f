// Introduced in chapter 12 (triangles).
// What an OBJ file's faces become, once read (obj_mesh.cpp): whether a polygon's fan of
// triangles is the polygon, the triangles of zero area left out, the normals made unit length
// or left out, each triangle's material found, and the stats. Part of the library
// raystep_obj_files, behind common/scene/obj_file.hpp; no tinyobjloader here.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/maths/vec.hpp"
#include "common/scene/obj_file.hpp"
#include "common/scene/obj_text.hpp"
#include "common/shapes/mesh.hpp"

namespace raystep::obj_detail {

// Whether the fan from the first corner, (0, 1, 2), (0, 2, 3), ..., covers exactly the polygon
// with these corners: true when no corner is used twice and the polygon is convex (every turn
// the same way about its normal). A corner not read yet (a file may refer forward) cannot be
// checked: such a polygon counts as fanned exactly.
bool fans_exactly(const std::vector<vec3>& vertices, std::span<const int> corners);

// Drops the triangles whose corners lie on one line (has_zero_area), with their normals and
// materials; returns how many.
std::size_t drop_zero_area(Mesh& mesh);

// Keeps the normals the triangles use, renumbered in order of first use, each made unit length
// (in double, rounded once). If one of them has zero length, which no scaling makes a
// direction, the normals are left as they were and its index among the file's is returned.
std::optional<std::size_t> keep_used_normals(Mesh& mesh);

// What tinyobjloader's callbacks built (obj_file.cpp), in the file's order.
struct Read {
    Mesh mesh;                           // material_of holds "usemtl" numbers, -1 before the first
    std::vector<ObjMaterial> materials;  // the .mtl files' materials
    std::map<std::string, int> used;     // each "usemtl" name, numbered in order of first use
    std::vector<std::string> warnings;   // tinyobjloader's, as it wrote them
    bool every_corner_has_normal = true;
    std::size_t not_convex = 0, first_not_convex = 0;  // faces fans_exactly says no to
};

// The ObjFile: the triangles of zero area dropped, the normals kept or not, each triangle's
// "usemtl" made an index into the materials, the warnings and the stats. Throws SceneError
// if no triangle is left.
ObjFile finished(Read read, std::string_view text, const Counts& counts);

}  // namespace raystep::obj_detail
