// What the tests of the OBJ reader (common/scene/obj_file.hpp) share: a load's message or
// "loads", whether a message is one line that names its file, the checks every loaded mesh
// must pass, a small file written into a scratch folder, and the file's faces counted by a
// reader of the tests' own (words split by std::istringstream), to check the loader's counts
// against something other than itself.
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/scene/obj_file.hpp"
#include "common/shapes/mesh.hpp"
#include "common/shapes/triangle.hpp"

namespace obj_test {

namespace fs = std::filesystem;
using namespace raystep;

// The SceneError's message, or "loads".
inline std::string refusal(const std::string& path, const ObjLimits& limits = {})
{
    try {
        read_obj_file(path, limits);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "loads";
}

// One line, starting with the path: what the programs print, as it is, on stderr.
inline bool one_line_naming(const std::string& message, const std::string& path)
{
    return message.rfind(path + ": ", 0) == 0 && message.find_first_of("\r\n") == std::string::npos;
}

inline fs::path write(const fs::path& dir, const std::string& name, const std::string& text)
{
    const fs::path path = dir / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

// The message for a file holding `text`, with the path cut off the front (checked there).
inline std::string refusal_of_text(const fs::path& dir, const std::string& text,
                                   const ObjLimits& limits = {})
{
    const std::string path = write(dir, "bad.obj", text).string();
    const std::string message = refusal(path, limits);
    if (message != "loads") CHECK_MESSAGE(one_line_naming(message, path), message);
    return message.rfind(path + ": ", 0) == 0 ? message.substr(path.size() + 2) : message;
}

// The faces of the file and the triangles their fans make (n - 2 for n corners), counted here.
struct FaceCount {
    std::size_t faces = 0, fanned = 0;
};

inline FaceCount count_faces(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    FaceCount count;
    for (std::string line; std::getline(in, line);) {
        std::istringstream words(line);
        std::string word;
        if (!(words >> word) || word != "f") continue;
        std::size_t corners = 0;
        while (words >> word) ++corners;
        ++count.faces;
        count.fanned += corners - 2;
    }
    return count;
}

// What every loaded mesh must be: triangles, finite corners, indices in range, no triangle of
// zero area, unit normals if any, a material for every triangle if any, and stats that agree.
inline void check_mesh(const ObjFile& file)
{
    const Mesh& m = file.mesh;
    REQUIRE(!m.triangles.empty());
    CHECK(file.stats.triangles == m.triangles.size());
    CHECK(file.stats.vertices == m.vertices.size());
    for (const vec3& v : m.vertices) CHECK(std::isfinite(v.x + v.y + v.z));
    const auto in_range = [](int i, std::size_t n) {
        return i >= 0 && static_cast<std::size_t>(i) < n;
    };
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
        for (const int k : m.triangles[i]) REQUIRE(in_range(k, m.vertices.size()));
        CHECK_FALSE(has_zero_area(triangle_of(m, i)));
    }
    CHECK((m.normal_indices.empty() || m.normal_indices.size() == m.triangles.size()));
    CHECK(m.normal_indices.empty() == m.normals.empty());
    for (const auto& k : m.normal_indices)
        for (const int i : k) REQUIRE(in_range(i, m.normals.size()));
    for (const vec3& n : m.normals) CHECK(std::abs(glm::length(dvec3(n)) - 1.0) < 1e-6);
    CHECK((m.material_of.empty() || m.material_of.size() == m.triangles.size()));
    for (const int i : m.material_of) REQUIRE(in_range(i, file.materials.size()));
    for (const ObjMaterial& material : file.materials)
        CHECK_NOTHROW(validate(material.material, material.name));
    const BoundingBox box = mesh_bounds(m);
    CHECK(file.stats.bounds.lo == box.lo);
    CHECK(file.stats.bounds.hi == box.hi);
    for (const std::string& w : file.stats.warnings)
        CHECK(w.find_first_of("\r\n") == std::string::npos);
}

}  // namespace obj_test
