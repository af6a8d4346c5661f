// libFuzzer target: the OBJ mesh reader (read_obj_file: common/scene/obj_file.cpp, obj_text.cpp,
// obj_mesh.cpp, and tinyobjloader's code compiled in the first) and the mesh path after it.
//
// Bytes -> an OBJ file and perhaps its .mtl file. read_obj_file takes a path, so the bytes are
// written as in.obj in a private temporary folder (fuzz_scratch.hpp: made once per process,
// removed at its end). If they contain the separator "#--mtl--\n" (a comment line to an OBJ
// reader, so a harmless line if it is not meant as one), what comes before it is in.obj and
// what comes after it is written as x.mtl in the same folder, where a line "mtllib x.mtl"
// finds it; without the separator there is no x.mtl, and "mtllib x.mtl" is the missing .mtl
// the reader warns about. tests/fuzz/obj.dict has both, and run.sh's seeds use them.
//
// Properties, each an abort (a finding) when broken:
//   - read_obj_file returns, or throws SceneError whose message is one non-empty printable line
//     starting with the path. Any other exception escapes, and libFuzzer reports it. The scan
//     and tinyobjloader counting the lines differently is a finding too, though a SceneError:
//     the reader calls it an internal error, which no file should be able to cause.
//   - A mesh it returns is one a tracer can draw: finite vertices, indices in range, no
//     triangle of zero area, unit normals and materials in range where it has them, materials
//     that pass validate(), stats that agree with the mesh, warnings of one line each.
//   - placed_in_box(mesh, {0, 0, 0}, 100) puts it in that box with a largest side of 100, or
//     throws SceneError (a vertex no triangle uses may be too far away to scale).
//   - A few fixed rays against its triangles (intersect_watertight): any hit has a finite t
//     after the origin, barycentrics that are weights (none negative, summing to 1), and a
//     point inside the box.
// The limits are small (ObjLimits below) so that no one input takes long.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <string_view>

#include "common/scene/obj_file.hpp"
#include "common/shapes/mesh.hpp"
#include "common/shapes/triangle.hpp"
#include "tests/fuzz/fuzz_scratch.hpp"

namespace {

using raystep::vec3;

[[noreturn]] void fail(const char* what, const std::string& detail)
{
    std::cerr << "fuzz_obj: " << what << ": " << detail << "\n";
    std::abort();
}

// How many inputs ended each way, printed at exit: to show that the fuzzer gets past the
// refusals to meshes, and to the mesh path's rays.
struct Tally {
    unsigned long long inputs = 0, with_mtl = 0, refused = 0, read = 0, materials = 0, normals = 0;
    unsigned long long not_placed = 0, placed = 0, ray_tests = 0, hits = 0;
} tally;

const bool print_tally_at_exit = [] {
    std::atexit([] {
        std::fprintf(
            stderr,
            "tally: inputs %llu (with a .mtl %llu), refused %llu, read %llu (with materials "
            "%llu, with normals %llu), not placed %llu, placed %llu (ray tests %llu, hits %llu)\n",
            tally.inputs, tally.with_mtl, tally.refused, tally.read, tally.materials, tally.normals,
            tally.not_placed, tally.placed, tally.ray_tests, tally.hits);
    });
    return true;
}();

const std::string kSeparator = "#--mtl--\n";
constexpr const char* kFolderName = "raystep-fuzz_obj";

// Small, so that one input stays fast (the inputs are at most run.sh's -max_len, 16 KiB, but a
// "mtllib" line may name any file, and that one is read up to max_bytes).
raystep::ObjLimits small_limits()
{
    raystep::ObjLimits limits;
    limits.max_bytes = std::size_t{64} << 10;
    limits.max_material_files = 4;
    limits.max_vertices = 20000;
    limits.max_faces = 20000;
    limits.max_triangles = 20000;
    return limits;
}

bool is_finite(const vec3& v)
{
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// One non-empty line, no control characters: what every message and warning promises.
void check_one_line(const char* what, const std::string& text)
{
    if (text.empty()) fail(what, "empty");
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 || byte == 0x7f) fail(what, "not one printable line: " + text);
    }
}

void check_refusal(const std::string& message, const std::string& path)
{
    check_one_line("refusal", message);
    // shown() cuts a path past 200 bytes; the temporary folder's is short unless $TMPDIR is long.
    if (path.size() < 200 && message.rfind(path + ": ", 0) != 0)
        fail("refusal does not start with the path", message);
    if (message.ends_with("count its lines differently (an internal error)"))
        fail("the scan and tinyobjloader disagree", message);
}

void check_mesh(const raystep::ObjFile& file)
{
    const raystep::Mesh& m = file.mesh;
    const auto in_range = [](int i, std::size_t size) {
        return i >= 0 && static_cast<std::size_t>(i) < size;
    };
    for (const vec3& v : m.vertices)
        if (!is_finite(v)) fail("a vertex is not finite", raystep::describe(v));
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        for (const int i : m.triangles[t])
            if (!in_range(i, m.vertices.size()))
                fail("a triangle's vertex index is out of range", std::to_string(i));
        if (raystep::has_zero_area(raystep::triangle_of(m, t)))
            fail("a triangle of zero area was kept", std::to_string(t));
    }
    if (m.normals.empty() != m.normal_indices.empty())
        fail("normals without their indices, or the reverse", "");
    if (!m.normal_indices.empty() && m.normal_indices.size() != m.triangles.size())
        fail("normal indices not one per triangle", std::to_string(m.normal_indices.size()));
    for (const vec3& n : m.normals)
        if (!is_finite(n) || std::abs(glm::length(raystep::dvec3(n)) - 1.0) > 1e-5)
            fail("a normal is not unit length", raystep::describe(n));
    for (const auto& k : m.normal_indices)
        for (const int i : k)
            if (!in_range(i, m.normals.size()))
                fail("a normal index is out of range", std::to_string(i));
    if (!m.material_of.empty() && m.material_of.size() != m.triangles.size())
        fail("materials not one per triangle", std::to_string(m.material_of.size()));
    for (const int i : m.material_of)
        if (!in_range(i, file.materials.size()))
            fail("a material index is out of range", std::to_string(i));
    for (const raystep::ObjMaterial& material : file.materials) {
        try {
            raystep::validate(material.material, "material");
        } catch (const raystep::SceneError& e) {
            fail("a material does not validate", e.what());
        }
    }
    const raystep::ObjStats& s = file.stats;
    if (s.triangles != m.triangles.size())
        fail("stats.triangles is not the triangles' count", std::to_string(s.triangles));
    if (s.vertices != m.vertices.size())
        fail("stats.vertices is not the vertices' count", std::to_string(s.vertices));
    const raystep::BoundingBox box = raystep::mesh_bounds(m);
    if (s.bounds.lo != box.lo || s.bounds.hi != box.hi)
        fail("stats.bounds is not the mesh's box", "");
    if (s.warnings.size() > 11)
        fail("more than 10 warnings and the line that says so", std::to_string(s.warnings.size()));
    for (const std::string& w : s.warnings) check_one_line("warning", w);
}

// Rays from outside the box, along an axis and across it, and one from inside it.
struct FixedRay {
    vec3 origin, direction;
};
const FixedRay kRays[] = {
    {{0.0f, 0.0f, -200.0f}, {0.0f, 0.0f, 1.0f}},
    {{-200.0f, 13.25f, -7.5f}, {1.0f, 0.0f, 0.0f}},
    {{150.0f, 170.0f, 190.0f}, {-0.5f, -0.58f, -0.64f}},
    {{1.0f, 2.0f, 3.0f}, {-0.48f, 0.6f, 0.64f}},
};
constexpr std::size_t kMostTrianglesPerRay = 4096;  // about 0.1 ms a ray, whatever the mesh
constexpr float kHalf = 50.0f;                      // the box's half side
constexpr float kSlack = 0.01f;                     // rounding, on a box 100 across

bool in_box(const vec3& p)
{
    return std::abs(p.x) <= kHalf + kSlack && std::abs(p.y) <= kHalf + kSlack &&
           std::abs(p.z) <= kHalf + kSlack;
}

void check_mesh_path(const raystep::Mesh& mesh)
{
    raystep::Mesh placed;
    try {
        placed = raystep::placed_in_box(mesh, vec3(0.0f), 2.0f * kHalf);
    } catch (const raystep::SceneError& e) {
        check_one_line("placed_in_box's refusal", e.what());
        ++tally.not_placed;
        return;
    }
    ++tally.placed;
    const raystep::BoundingBox box = raystep::mesh_bounds(placed);
    const vec3 side = box.hi - box.lo;
    if (!in_box(box.lo) || !in_box(box.hi) ||
        std::abs(glm::max(side.x, glm::max(side.y, side.z)) - 2.0f * kHalf) > kSlack)
        fail("placed_in_box missed its box",
             raystep::describe(box.lo) + " to " + raystep::describe(box.hi));
    const std::size_t count = std::min(placed.triangles.size(), kMostTrianglesPerRay);
    for (const FixedRay& ray : kRays) {
        const raystep::WatertightRay r = raystep::make_watertight_ray(ray.origin, ray.direction);
        for (std::size_t i = 0; i < count; ++i) {
            ++tally.ray_tests;
            const auto hit = raystep::intersect_watertight(raystep::triangle_of(placed, i), r);
            if (!hit) continue;
            ++tally.hits;
            const vec3 w = hit->barycentric;
            if (!std::isfinite(hit->t) || !(hit->t > 0.0f) || !is_finite(w))
                fail("a hit with a t or barycentrics that are not finite", raystep::describe(w));
            if (w.x < 0.0f || w.y < 0.0f || w.z < 0.0f || std::abs(w.x + w.y + w.z - 1.0f) > 1e-4f)
                fail("barycentrics that are not weights", raystep::describe(w));
            if (!in_box(ray.origin + hit->t * ray.direction))
                fail("a hit outside the mesh's box", std::to_string(hit->t));
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/)
{
    (void)fuzz_scratch::folder(kFolderName);  // before libFuzzer starts its threads (fork)
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    ++tally.inputs;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const std::string& folder = fuzz_scratch::folder(kFolderName);
    const std::string obj = folder + "/in.obj", mtl = folder + "/x.mtl";
    const std::size_t split = bytes.find(kSeparator);
    fuzz_scratch::write_file(obj, bytes.substr(0, split));
    if (split != std::string_view::npos) {
        ++tally.with_mtl;
        fuzz_scratch::write_file(mtl, bytes.substr(split + kSeparator.size()));
    } else {
        std::remove(mtl.c_str());  // the last input's: "mtllib x.mtl" now names a missing file
    }
    raystep::ObjFile file;
    try {
        file = raystep::read_obj_file(obj, small_limits());
    } catch (const raystep::SceneError& e) {
        check_refusal(e.what(), obj);
        ++tally.refused;
        return 0;
    }
    ++tally.read;
    tally.materials += file.mesh.material_of.empty() ? 0 : 1;
    tally.normals += file.mesh.normals.empty() ? 0 : 1;
    check_mesh(file);
    check_mesh_path(file.mesh);
    return 0;
}
