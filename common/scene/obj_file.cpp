// read_obj_file (common/scene/obj_file.hpp): the one translation unit that uses tinyobjloader.
//
// tinyobjloader is used as a header-only library, its code compiled here (with
// TINYOBJLOADER_IMPLEMENTATION), not by linking Debian's libtinyobjloader.so
// (tinyobjloader::tinyobjloader). Three reasons. Its number type is a macro, float or double
// (TINYOBJLOADER_USE_DOUBLE), which must match the library's build, or the structures differ
// without a word; here there is one build, so they cannot. It is the code that reads untrusted
// bytes, so it is what the asan and fuzz presets most need to instrument, and they only
// instrument what they compile. And the programs need no shared library at run time.
//
// Of tinyobjloader's two readers, this uses the callback one (LoadObjWithCallback): it hands
// over each vertex, normal and face as it reads it, in the file's order, and keeps nothing, so
// the Mesh is built directly, in memory reserved from the scan's counts (obj_text.cpp). The
// other (LoadObj) keeps a face's corner count in an unsigned char (a face of 300 corners comes
// back as 44), and its own triangulation of polygons of five corners or more can leave part of
// one out (assimp's concave_polygon.obj, 66 corners: 44 triangles, where 64 cover it). Here
// polygons are fanned (obj_file.hpp), exact for the convex ones exporters write, and a warning
// names a face that is not convex.
#define TINYOBJLOADER_IMPLEMENTATION
#define TINYOBJLOADER_USE_DOUBLE  // numbers come as doubles: the rounding to float is ours
#include "common/scene/obj_file.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <istream>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

#include "common/scene/json_text.hpp"
#include "common/scene/obj_mesh.hpp"
#include "common/scene/obj_text.hpp"

namespace raystep {

namespace {

using obj_detail::LineKind;

// Text as a stream, without copying it: tinyobjloader reads from a std::istream.
struct TextBuffer : std::streambuf {
    TextBuffer(char* begin, std::size_t size) { setg(begin, begin, begin + size); }
};

// The .mtl files that "mtllib" lines name, from the OBJ file's folder, within the limits:
// tinyobjloader's own reader opens whatever path it is given and reads to its end (a .mtl
// that is /dev/zero would never end), and reads a file again for each spelling of its name.
// A file that cannot be read is a warning, not an error: the geometry is what a ray tracer
// needs, and a missing .mtl is common (files are copied without it), so its faces get
// raystep's default material, and the warning says why.
class MtlReader : public tinyobj::MaterialReader {
public:
    MtlReader(std::filesystem::path folder, const ObjLimits& limits)
        : folder_(std::move(folder)),
          bytes_left_(limits.max_bytes),
          files_(limits.max_material_files),
          files_left_(files_)
    {
    }

    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* names, std::string* warn, std::string* err) override
    {
        std::string bytes;
        try {
            if (files_left_ == 0)
                throw SceneError(
                    obj_detail::shown(name) + ": one more than the " + std::to_string(files_) +
                    " .mtl files an OBJ file may read (ObjLimits::max_material_files)");
            --files_left_;
            if (!inside_the_folder(name))
                throw SceneError(obj_detail::shown(name) +
                                 ": not below the OBJ file's folder (an absolute path or '..')");
            bytes = obj_detail::read_bytes((folder_ / name).string(), bytes_left_);
            try {  // a number tinyobjloader would read wrong (obj_text.hpp): not read
                obj_detail::check_exponents(bytes);
            } catch (const SceneError& e) {
                throw SceneError(obj_detail::shown(name) + ": " + e.what());
            }
        } catch (const SceneError& e) {
            if (warn != nullptr)
                *warn += std::string(
                             "material file not read, so its materials are raystep's default: ") +
                         e.what() + "\n";
            return false;
        }
        bytes_left_ -= bytes.size();
        TextBuffer buffer(bytes.data(), bytes.size());
        std::istream in(&buffer);
        std::string mtl_warnings;
        tinyobj::LoadMtl(names, materials, &in, &mtl_warnings, err);
        if (warn != nullptr) *warn += mtl_warnings;
        return true;
    }

private:
    // A model's materials sit beside it, or in a folder below it. A name that leaves the folder
    // (an absolute path, or a '..') could make a model read any file: as root, /proc/kmsg,
    // which is a regular file of size 0 that blocks, and takes the kernel's messages with it.
    static bool inside_the_folder(const std::string& name)
    {
        const std::filesystem::path path(name);
        if (path.empty() || path.is_absolute() || path.has_root_name()) return false;
        for (const std::filesystem::path& part : path)
            if (part == "..") return false;
        return true;
    }

    std::filesystem::path folder_;
    std::size_t bytes_left_, files_, files_left_;
};

// A value from the .mtl clamped into raystep's range; one that is not a finite number
// (tinyobjloader reads 1e999 as infinity) is raystep's default instead.
float within(double value, float lo, float hi, float fallback)
{
    return std::isfinite(value) ? static_cast<float>(std::clamp(value, double(lo), double(hi)))
                                : fallback;
}

// The OBJ material as raystep's (obj_file.hpp lists what goes where, and what is ignored).
Material raystep_material(const tinyobj::material_t& m)
{
    Material out;
    constexpr float kMost = std::numeric_limits<float>::max();
    out.colour = vec3(within(m.diffuse[0], 0.0f, kMost, out.colour.x),
                      within(m.diffuse[1], 0.0f, kMost, out.colour.y),
                      within(m.diffuse[2], 0.0f, kMost, out.colour.z));
    out.diffuse = 1.0f;  // Kd is the whole diffuse reflectance, as in the MTL model
    out.specular =
        within((m.specular[0] + m.specular[1] + m.specular[2]) / 3.0, 0.0f, 1e6f, out.specular);
    out.shininess = within(m.shininess, 0.0f, 1e6f, out.shininess);
    out.transparency = within(1.0 - m.dissolve, 0.0f, 1.0f, out.transparency);
    out.refractive_index = within(m.ior, 1.0f, 100.0f, out.refractive_index);
    return out;
}

// What the callbacks build, and what they need to check it.
struct Reading {
    std::string_view text;
    obj_detail::Counts counts;
    obj_detail::Read read;
    std::vector<tinyobj::material_t> from_mtl;  // every .mtl material read so far
    int current = -1;                           // the "usemtl" in force; -1: none yet
    std::size_t faces = 0;                      // read so far
    std::vector<int> corners, corner_normals;   // the face being read, resolved

    [[noreturn]] void refuse(LineKind kind, std::size_t n, const std::string& why) const
    {
        throw SceneError(obj_detail::where(text, kind, n) + why);
    }
};

// A file's 1-based index (negative: counted back from the last read so far) as an index into
// the `total` read by the end of the file.
int resolved(const Reading& r, int index, std::size_t so_far, std::size_t total, const char* what)
{
    if (index == 0) r.refuse(LineKind::face, r.faces, std::string(what) + " 0 does not exist");
    const long long i = index > 0 ? index - 1LL : static_cast<long long>(so_far) + index;
    if (index > 0 && i >= static_cast<long long>(total))
        r.refuse(LineKind::face, r.faces,
                 std::string(what) + " " + std::to_string(index) +
                     " does not exist (the file has " + std::to_string(total) + ")");
    if (i < 0)
        r.refuse(LineKind::face, r.faces,
                 std::string(what) + " " + std::to_string(index) + " does not exist (" +
                     std::to_string(so_far) + " come before this line)");
    return static_cast<int>(i);
}

// A vertex or normal as tinyobjloader computed it: the scan checked its digits, but
// tinyobjloader's own arithmetic can still overflow ("0e999" is 0 times infinity to it).
vec3 finite_float(const Reading& r, LineKind kind, std::size_t n, double x, double y, double z)
{
    constexpr double kMost = std::numeric_limits<float>::max();
    if (!(std::abs(x) <= kMost && std::abs(y) <= kMost && std::abs(z) <= kMost))
        r.refuse(kind, n,
                 "tinyobjloader reads it as (" + describe(x) + ", " + describe(y) + ", " +
                     describe(z) + "), not three finite floats");
    return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
}

Reading& reading(void* user)
{
    return *static_cast<Reading*>(user);
}

void on_vertex(void* user, double x, double y, double z, double /*w: not used*/)
{
    Reading& r = reading(user);
    r.read.mesh.vertices.push_back(
        finite_float(r, LineKind::vertex, r.read.mesh.vertices.size(), x, y, z));
}

void on_normal(void* user, double x, double y, double z)
{
    Reading& r = reading(user);
    r.read.mesh.normals.push_back(
        finite_float(r, LineKind::normal, r.read.mesh.normals.size(), x, y, z));
}

// A face: its corners resolved, then fanned from the first, (0, k, k + 1), which keeps the
// face's winding in every triangle.
void on_face(void* user, tinyobj::index_t* corners, int count)
{
    Reading& r = reading(user);
    r.corners.clear();
    r.corner_normals.clear();
    for (const tinyobj::index_t& c :
         std::span<const tinyobj::index_t>(corners, static_cast<std::size_t>(count))) {
        r.corners.push_back(
            resolved(r, c.vertex_index, r.read.mesh.vertices.size(), r.counts.vertices, "vertex"));
        const bool has_normal = c.normal_index != 0;  // 0: the corner gave none
        r.read.every_corner_has_normal = r.read.every_corner_has_normal && has_normal;
        r.corner_normals.push_back(has_normal
                                       ? resolved(r, c.normal_index, r.read.mesh.normals.size(),
                                                  r.counts.normals, "normal")
                                       : -1);
    }
    if (!obj_detail::fans_exactly(r.read.mesh.vertices, r.corners) && r.read.not_convex++ == 0)
        r.read.first_not_convex = r.faces;
    for (std::size_t k = 1; k + 1 < r.corners.size(); ++k) {
        r.read.mesh.triangles.push_back({r.corners[0], r.corners[k], r.corners[k + 1]});
        if (r.counts.normals > 0)
            r.read.mesh.normal_indices.push_back(
                {r.corner_normals[0], r.corner_normals[k], r.corner_normals[k + 1]});
        if (r.counts.usemtls > 0) r.read.mesh.material_of.push_back(r.current);
    }
    ++r.faces;
}

void on_usemtl(void* user, const char* name, int /*tinyobjloader's index: by untrimmed name*/)
{
    Reading& r = reading(user);
    std::map<std::string, int>& used = r.read.used;
    r.current =
        used.try_emplace(obj_detail::trimmed(name), static_cast<int>(used.size())).first->second;
}

void on_mtllib(void* user, const tinyobj::material_t* materials, int count)
{
    reading(user).from_mtl.assign(materials, materials + count);  // all read so far, each time
}

ObjFile obj_from_text(const std::string& path, std::string& bytes, const ObjLimits& limits)
{
    const std::string_view text = obj_detail::text_of(bytes);
    Reading r;
    r.text = text;
    r.counts = obj_detail::scan(text, limits);
    r.read.mesh.vertices.reserve(r.counts.vertices);
    r.read.mesh.normals.reserve(r.counts.normals);
    r.read.mesh.triangles.reserve(r.counts.triangles);
    if (r.counts.normals > 0) r.read.mesh.normal_indices.reserve(r.counts.triangles);
    if (r.counts.usemtls > 0) r.read.mesh.material_of.reserve(r.counts.triangles);

    tinyobj::callback_t callbacks;
    callbacks.vertex_cb = on_vertex;
    callbacks.normal_cb = on_normal;
    callbacks.index_cb = on_face;
    callbacks.usemtl_cb = on_usemtl;
    callbacks.mtllib_cb = on_mtllib;
    TextBuffer buffer(bytes.data() + (text.data() - bytes.data()), text.size());
    std::istream in(&buffer);
    MtlReader mtl(std::filesystem::path(path).parent_path(), limits);
    std::string warnings, errors;
    const bool read = tinyobj::LoadObjWithCallback(in, callbacks, &r, &mtl, &warnings, &errors);
    if (!read || !errors.empty())  // neither happens in tinyobjloader 2.0.0rc10's callback reader
        throw SceneError("tinyobjloader: " +
                         (errors.empty() ? "it could not read the file"
                                         : obj_detail::shown(obj_detail::trimmed(errors))));
    if (r.read.mesh.vertices.size() != r.counts.vertices ||
        r.read.mesh.normals.size() != r.counts.normals || r.faces != r.counts.faces)
        throw SceneError(
            "tinyobjloader and raystep's scan count its lines differently (an internal error)");

    for (const tinyobj::material_t& m : r.from_mtl)
        r.read.materials.push_back({obj_detail::trimmed(m.name), raystep_material(m)});
    r.read.warnings.push_back(warnings);
    return obj_detail::finished(std::move(r.read), text, r.counts);
}

}  // namespace

ObjFile read_obj_file(const std::string& path, const ObjLimits& limits)
{
    const auto start = std::chrono::steady_clock::now();
    std::string bytes =
        obj_detail::read_bytes(path, limits.max_bytes);  // its messages name the file
    try {
        ObjFile out = obj_from_text(path, bytes, limits);
        out.stats.load_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return out;
    } catch (const SceneError& e) {
        throw SceneError(obj_detail::shown(path) + ": " + e.what());
    }
}

}  // namespace raystep
