// An OBJ file's faces made into the Mesh's triangles (common/scene/obj_mesh.hpp says what each
// function does; common/scene/obj_file.cpp calls them).
#include "common/scene/obj_mesh.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <utility>

#include "common/scene/json_text.hpp"
#include "common/shapes/triangle.hpp"

namespace raystep::obj_detail {

namespace {

// A turn counts as backwards only past this much, as the sine of its angle: corners in a
// straight run wobble by a little once rounded to float (about 6e-8 of their coordinates), and
// that must not make a convex polygon look concave. A polygon concave by less than that is
// fanned into triangles that stray outside it by a sliver at most 1e-4 of an edge wide.
constexpr double kBackwards = 1e-4;

dvec3 corner(const std::vector<vec3>& vertices, std::span<const int> corners, std::size_t i)
{
    return dvec3(vertices[static_cast<std::size_t>(corners[i % corners.size()])]);
}

// Adds each line of `text` to the warnings: as one printable line, the same one once, and at
// most 10 of them (then one that says more were left out), so that a file cannot flood them.
void warn(ObjStats& stats, std::string_view text)
{
    constexpr std::size_t kMost = 10;
    for (std::size_t start = 0; start < text.size();) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        const std::string line = shown(trimmed(text.substr(start, end - start)));
        start = end + 1;
        std::vector<std::string>& w = stats.warnings;
        if (line.empty() || std::find(w.begin(), w.end(), line) != w.end()) continue;
        if (w.size() < kMost)
            w.push_back(line);
        else if (w.size() == kMost)
            w.push_back("more warnings, left out");
    }
}

// The message for a file without triangles: what it has instead.
std::string no_triangles(const Counts& c)
{
    if (c.faces > 0)
        return "no triangles: every triangle of its " + std::to_string(c.faces) +
               " faces has zero area";
    if (c.lines + c.points == 0)
        return "no triangles: no faces, only " + std::to_string(c.vertices) + " vertices";
    return "no triangles: no faces, only " + std::to_string(c.lines) + " lines and " +
           std::to_string(c.points) + " points, which a ray cannot hit";
}

}  // namespace

bool fans_exactly(const std::vector<vec3>& vertices, std::span<const int> corners)
{
    const std::size_t n = corners.size();
    if (n <= 3) return true;
    for (const int c : corners)
        if (static_cast<std::size_t>(c) >= vertices.size()) return true;  // not read yet
    std::vector<int> sorted(corners.begin(), corners.end());
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return false;
    // Newell's normal: the sum of the cross products of consecutive corners (taken from the
    // first, so that a polygon far from the origin loses no digits), twice the polygon's area
    // vector, a direction even for a polygon whose corners are not quite in one plane.
    const dvec3 first = corner(vertices, corners, 0);
    dvec3 normal(0.0);
    for (std::size_t i = 1; i + 1 < n; ++i)
        normal += glm::cross(corner(vertices, corners, i) - first,
                             corner(vertices, corners, i + 1) - first);
    const double length = glm::length(normal);
    if (length == 0.0) return true;  // every triangle has zero area, and is dropped
    for (std::size_t i = 0; i < n; ++i) {
        const dvec3 in = corner(vertices, corners, i + 1) - corner(vertices, corners, i);
        const dvec3 out = corner(vertices, corners, i + 2) - corner(vertices, corners, i + 1);
        const double turn = glm::dot(glm::cross(in, out), normal);
        if (turn < -kBackwards * glm::length(in) * glm::length(out) * length) return false;
    }
    return true;
}

std::size_t drop_zero_area(Mesh& mesh)
{
    std::size_t kept = 0;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        if (has_zero_area(triangle_of(mesh, i))) continue;
        mesh.triangles[kept] = mesh.triangles[i];
        if (!mesh.normal_indices.empty()) mesh.normal_indices[kept] = mesh.normal_indices[i];
        if (!mesh.material_of.empty()) mesh.material_of[kept] = mesh.material_of[i];
        ++kept;
    }
    const std::size_t dropped = mesh.triangles.size() - kept;
    mesh.triangles.resize(kept);
    if (!mesh.normal_indices.empty()) mesh.normal_indices.resize(kept);
    if (!mesh.material_of.empty()) mesh.material_of.resize(kept);
    return dropped;
}

std::optional<std::size_t> keep_used_normals(Mesh& mesh)
{
    std::vector<int> renumbered(mesh.normals.size(), -1);
    std::vector<vec3> kept;
    std::vector<std::array<int, 3>> indices = mesh.normal_indices;
    for (std::array<int, 3>& k : indices)
        for (int& i : k) {
            int& to = renumbered[static_cast<std::size_t>(i)];
            if (to < 0) {
                const dvec3 n(mesh.normals[static_cast<std::size_t>(i)]);
                if (glm::length(n) == 0.0) return static_cast<std::size_t>(i);
                to = static_cast<int>(kept.size());
                kept.push_back(vec3(n / glm::length(n)));
            }
            i = to;
        }
    mesh.normals = std::move(kept);
    mesh.normal_indices = std::move(indices);
    return std::nullopt;
}

// The file's materials, then one of raystep's default for each "usemtl" name they lack, and
// one (named "") for the faces before the first "usemtl"; each triangle's "usemtl" number
// becomes its index among them.
void assign_materials(Read& read, ObjFile& out)
{
    out.materials = std::move(read.materials);
    const std::size_t from_mtl = out.materials.size();
    std::vector<int> index_of(read.used.size() + 1, -1);  // by "usemtl" number + 1 (0: none)
    const auto defined = [&](const std::string& name) {
        for (std::size_t i = 0; i < from_mtl; ++i)
            if (out.materials[i].name == name) return static_cast<int>(i);
        out.materials.push_back({name, Material{}});
        warn(out.stats, "material " + json_detail::quoted(name) +
                            " is not in a .mtl file read: raystep's default material");
        return static_cast<int>(out.materials.size()) - 1;
    };
    for (const auto& [name, number] : read.used)
        index_of[static_cast<std::size_t>(number) + 1] = defined(name);
    // "usemtl" with no name and no "usemtl" yet both say no material: one entry serves both.
    if (const auto unnamed = read.used.find(""); unnamed != read.used.end())
        index_of[0] = index_of[static_cast<std::size_t>(unnamed->second) + 1];
    for (int& m : read.mesh.material_of) {
        int& index = index_of[static_cast<std::size_t>(m + 1)];
        if (index < 0) {  // faces before the first "usemtl"
            out.materials.push_back({"", Material{}});
            index = static_cast<int>(out.materials.size()) - 1;
        }
        m = index;
    }
}

// The file's normals, if every corner has one and none of them has zero length; else none at
// all, and a warning: smooth shading needs a direction at every corner.
void keep_normals(Read& read, std::string_view text, ObjStats& stats)
{
    Mesh& mesh = read.mesh;
    if (mesh.normals.empty()) return;
    std::string why = read.every_corner_has_normal ? "" : "some face corners have none";
    if (why.empty())
        if (const std::optional<std::size_t> zero = keep_used_normals(mesh))
            why = where(text, LineKind::normal, *zero) + "zero length";
    if (why.empty()) return;
    warn(stats, "normals left out (the mesh is shaded flat): " + why);
    mesh.normals.clear();
    mesh.normal_indices.clear();
}

ObjFile finished(Read read, std::string_view text, const Counts& counts)
{
    ObjFile out;
    for (const std::string& w : read.warnings) warn(out.stats, w);
    assign_materials(read, out);
    out.stats.zero_area_dropped = drop_zero_area(read.mesh);
    keep_normals(read, text, out.stats);
    if (read.mesh.triangles.empty()) throw SceneError(no_triangles(counts));
    if (read.not_convex > 0)
        warn(out.stats,
             where(text, LineKind::face, read.first_not_convex) +
                 "this face is not convex or uses a corner twice, so its fan of triangles "
                 "may cover more or less than it" +
                 (read.not_convex == 1
                      ? std::string()
                      : " (" + std::to_string(read.not_convex - 1) + " more faces like it)"));
    ObjStats& s = out.stats;
    s.faces = counts.faces;
    s.polygons_split = counts.polygons;
    s.polygons_not_convex = read.not_convex;
    s.triangles = read.mesh.triangles.size();
    s.lines_ignored = counts.lines;
    s.points_ignored = counts.points;
    s.vertices = counts.vertices;
    s.normals = counts.normals;
    out.mesh = std::move(read.mesh);
    s.bounds = mesh_bounds(out.mesh);
    return out;
}

}  // namespace raystep::obj_detail
