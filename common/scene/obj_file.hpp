// Introduced in chapter 12 (triangles).
// Triangle meshes from Wavefront OBJ files, the text format most modelling programs export:
// "v x y z" lines give the corners, "vn x y z" the normals, "f 1 2 3 4" the faces (polygons,
// by 1-based index; -1 is the vertex written last), and "usemtl NAME" the material of the
// faces after it, from a .mtl file named by "mtllib FILE". tinyobjloader (Debian's
// libtinyobjloader-dev) reads the text; obj_file.cpp turns what it reads into a Mesh
// (common/shapes/mesh.hpp), and checks everything before a triangle is drawn.
//
// A file that cannot be drawn is refused with one line that names it, and the line of the file
// where that applies: "wuson.obj: line 12: vertex coordinate 'nan' is not a number". Refused:
//   - a file that is missing, unreadable, a folder, or bigger than the limits below;
//   - UTF-16 or UTF-32 text (a byte order mark, or NUL bytes, which text never has);
//   - a coordinate or normal that is not a finite float, or whose digits tinyobjloader would not
//     read whole ("1,5" is 1 to it, "nan" is 0);
//   - a number, on any line, with an exponent that overflows tinyobjloader's int (one starting
//     2147483648 or 2147483649: obj_text.hpp); a .mtl file with one is not read (a warning);
//   - an index to a vertex or normal the file does not have, and a face of fewer than 3 corners;
//   - a file with no triangles at all (only points or lines, which a ray cannot hit).
// Not refused: triangles of zero area (corners on one line: real files have them) are dropped
// and counted; a .mtl file that is missing is a warning, and its faces get the default Material.
// Compiled once, as the library raystep_obj_files.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "common/scene/scene.hpp"
#include "common/shapes/mesh.hpp"

namespace raystep {

// The most a file may hold, each checked before the memory for it is taken. The defaults bound
// a load to about 1 GB of memory: the file's bytes (256 MiB), and about 76 bytes for each
// vertex, normal and triangle together (measured: a 105 MB file of a million of each took at
// most 182 MB, in 1.7 s).
struct ObjLimits {
    std::size_t max_bytes = std::size_t{256} << 20;  // the file's size, and its .mtl files'
                                                     // sizes added up
    std::size_t max_material_files = 16;             // .mtl files read ("mtllib" lines)
    std::size_t max_vertices = 8'000'000;            // "v" lines, and also "vn" lines
    std::size_t max_faces = 8'000'000;               // "f" lines
    std::size_t max_triangles = 8'000'000;           // what the faces become (a face of n
                                                     // corners is n - 2 triangles)
};

// A material of the .mtl file, as raystep's Material (common/scene/scene.hpp):
//   Kd (diffuse colour)      -> colour, with diffuse weight 1, so Kd is the diffuse reflectance
//   Ks (specular colour)     -> specular weight, the mean of its three components (raystep's
//                               highlight has the light's colour, not one of its own)
//   Ns (specular exponent)   -> shininess
//   d (opacity), or Tr = 1 - d -> transparency = 1 - d (in raystep that is glass, which also
//                               refracts and reflects; in OBJ, only how much shows through)
//   Ni (index of refraction) -> refractive_index (so 0, which exporters write for "unset", is 1)
// each clamped into the range validate(Material) accepts. The .mtl is not checked line by line
// as the .obj is (a wrong number there changes a colour, not the shape; only the exponents
// that overflow tinyobjloader's int are looked for, above): tinyobjloader reads a word that is
// not a number as 0, which stays, and 1e999 as infinity, which becomes raystep's default.
// Ignored, having no place in raystep's Material: Ka (the ambient weight stays raystep's
// default), Ke, Tf, illum (so no mirror: reflectivity 0), and every texture map.
struct ObjMaterial {
    std::string name;
    Material material;
};

// What a load read and what it did with it.
struct ObjStats {
    std::size_t faces = 0;                // "f" lines read
    std::size_t polygons_split = 0;       // faces of 4 or more corners, fanned into triangles
    std::size_t polygons_not_convex = 0;  // of those, the ones not convex or with a corner used
                                          // twice, whose fan may not be the face (a warning)
    std::size_t triangles = 0;            // triangles kept: mesh.triangles.size()
    std::size_t zero_area_dropped = 0;    // triangles with corners on one line, not kept
    std::size_t lines_ignored = 0;        // "l" lines (polylines: a ray cannot hit a line)
    std::size_t points_ignored = 0;       // "p" lines (points, likewise)
    std::size_t vertices = 0;             // "v" lines: mesh.vertices.size()
    std::size_t normals = 0;              // "vn" lines (mesh.normals: those the triangles use)
    BoundingBox bounds;                           // mesh_bounds(mesh): the corners the triangles use
    double load_seconds = 0.0;            // reading, checking and building, wall clock
    std::vector<std::string> warnings;    // one line each: a .mtl file not found, a material
                                          // not defined, normals left out (and why)
};

struct ObjFile {
    // Triangles counter-clockwise as the file's faces run; a polygon of n corners is fanned
    // from its first corner, (0, 1, 2), (0, 2, 3), ..., (0, n - 2, n - 1). Exact for convex
    // polygons, which is what exporters write; a concave one may get triangles outside it (a
    // warning says so). Normals only if every corner of every face has one and none that a
    // triangle uses has zero length: those the triangles use, made unit length. A material per
    // triangle (an index into `materials`) only if the file has "usemtl" lines.
    Mesh mesh;
    std::vector<ObjMaterial> materials;  // the .mtl's, then raystep's default for each name a
                                         // "usemtl" gives that they lack, and (named "") for
                                         // the faces before the first "usemtl"
    ObjStats stats;
};

// Reads and checks the OBJ file at `path` (and the .mtl files it names, from its folder).
// Throws SceneError (common/maths/checks.hpp) with one line: "PATH: line N: what".
ObjFile read_obj_file(const std::string& path, const ObjLimits& limits = {});

}  // namespace raystep
