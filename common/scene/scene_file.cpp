// A scene file: a scene in JSON, read into the Scene every chapter draws, with the camera it
// is seen from and the depth it is traced to. docs/scene-files.md defines every key with its
// unit, range and default; this reader is that page in code, and refuses anything else with
// one message naming the line, the column and the key's path (`objects[3].material`).
// Reading the file from disk is scene_input.cpp; this is the text. Part of the scene-file
// library that common/scene/scene_files.hpp declares.
#include "common/scene/scene_files.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/maths/checks.hpp"
#include "common/scene/json_fields.hpp"
#include "common/scene/json_tree.hpp"

namespace raystep {

namespace scene_file_detail {

using Kind = JsonNode::Kind;
constexpr float kMost = std::numeric_limits<float>::max();

// The float fields of a material: key, member, range. Material's validate() has the same
// ranges (common/scene/scene.hpp); tests/unit/common/scene/test_scene_file.cpp checks that they agree.
struct FloatField {
    const char* key;
    float Material::*member;
    float lo, hi;
};
inline constexpr FloatField kMaterialFloats[] = {
    {"ambient", &Material::ambient, 0.0f, 1e6f},           {"diffuse", &Material::diffuse, 0.0f, 1e6f},
    {"specular", &Material::specular, 0.0f, 1e6f},         {"shininess", &Material::shininess, 0.0f, 1e6f},
    {"reflectivity", &Material::reflectivity, 0.0f, 1.0f}, {"transparency", &Material::transparency, 0.0f, 1.0f},
    {"refractive_index", &Material::refractive_index, 1.0f, 100.0f}};

inline std::vector<std::string> material_keys()
{
    std::vector<std::string> keys{"colour", "absorption"};
    for (const FloatField& f : kMaterialFloats) keys.emplace_back(f.key);
    return keys;
}

inline Material read_material(const JsonDocument& doc, const JsonObject& o)
{
    Material m;
    if (const JsonNode* n = o.find("colour")) m.colour = json_vec3(doc, *n, o.member_path("colour"), true);
    if (const JsonNode* n = o.find("absorption")) m.absorption = json_vec3(doc, *n, o.member_path("absorption"), true);
    for (const FloatField& f : kMaterialFloats)
        if (const JsonNode* n = o.find(f.key)) m.*f.member = json_float(doc, *n, o.member_path(f.key), f.lo, f.hi);
    return m;
}

inline std::map<std::string, Material> read_materials(const JsonDocument& doc, const JsonNode& node)
{
    if (node.kind != Kind::object) doc.fail(node.at, "materials: expected an object {\"name\": {...}, ...}, got " +
                                                        std::string(kind_name(node.kind)));
    if (node.children.size() > kSceneFileMaxObjects)
        doc.fail(node.at, "materials: more than " + std::to_string(kSceneFileMaxObjects));
    std::map<std::string, Material> materials;
    for (const JsonNode& member : node.children) {
        const std::string path = json_member_path("materials", member.key);
        if (member.key.empty()) doc.fail(member.key_at, "materials: a material's name must not be empty");
        materials[member.key] = read_material(doc, JsonObject(doc, member, path, material_keys()));
    }
    return materials;
}

inline Checker read_checker(const JsonDocument& doc, const JsonObject& o)
{
    Checker c;
    c.other_colour = json_vec3(doc, o.require("other_colour"), o.member_path("other_colour"), true);
    c.size = json_float(doc, o.require("size"), o.member_path("size"), 0.0f, kMost, true);
    return c;
}

inline Shape read_shape(const JsonDocument& doc, const JsonObject& o, const std::string& shape)
{
    if (shape == "sphere") {
        const vec3 centre = json_vec3(doc, o.require("centre"), o.member_path("centre"));
        return Sphere{centre, json_float(doc, o.require("radius"), o.member_path("radius"), 0.0f, kMost, true)};
    }
    const vec3 point = json_vec3(doc, o.require("point"), o.member_path("point"));
    const JsonNode& normal_node = o.require("normal");
    const vec3 normal = json_vec3(doc, normal_node, o.member_path("normal"));
    const double length2 = glm::dot(dvec3(normal), dvec3(normal));
    // Its square in float must be finite and not zero too: the plane normalizes it in float.
    if (!(length2 > 1e-30 && length2 < 1e38))
        doc.fail(normal_node.at, o.member_path("normal") + ": expected a direction (length more than 1e-15 and "
                                                           "less than 1e19), got " + describe(normal));
    // A normal already of unit length to float's precision (within 8 epsilon, where float's
    // normalize lands within 3) is kept as written: normalizing it again could move its last
    // bit, and a scene written and read again would not be the same scene.
    if (std::abs(length2 - 1.0) <= 8.0 * std::numeric_limits<float>::epsilon()) return Plane{point, normal};
    return make_plane(point, normal);
}

inline void read_object(const JsonDocument& doc, const JsonNode& node, const std::string& path,
                        const std::map<std::string, Material>& materials, SceneFile& file)
{
    if (node.kind != Kind::object) doc.fail(node.at, path + ": expected an object {...}, got " + kind_name(node.kind));
    const JsonNode* shape_node = nullptr;
    for (const JsonNode& member : node.children)
        if (member.key == "shape") shape_node = &member;
    if (!shape_node) doc.fail(node.at, path + ": missing key 'shape' (\"sphere\" or \"plane\")");
    const std::string shape = json_string(doc, *shape_node, path + ".shape", 64);
    std::vector<std::string> keys{"shape", "material", "checker"};
    if (shape == "sphere") {
        keys.insert(keys.end(), {"centre", "radius"});
    } else if (shape == "plane") {
        keys.insert(keys.end(), {"point", "normal"});
    } else {
        doc.fail(shape_node->at, path + ".shape: expected \"sphere\" or \"plane\", got " + json_detail::quoted(shape) +
                                     (shape == "mesh" || shape == "triangle" ? " (no chapter draws triangles yet)" : ""));
    }
    const JsonObject o(doc, node, path, keys);
    const JsonNode& material_node = o.require("material");
    const std::string name = json_string(doc, material_node, o.member_path("material"), 1000);
    const auto found = materials.find(name);
    if (found == materials.end()) {
        std::vector<std::string> names;
        names.reserve(materials.size());
        for (const auto& [n, m] : materials) names.push_back(n);
        doc.fail(material_node.at, o.member_path("material") + ": no material named " + json_detail::quoted(name) +
                                       (names.empty() ? " (the file has no \"materials\")"
                                                      : did_you_mean(name, names) + " (the materials are " + joined(names, 12) + ")"));
    }
    Checker checker{};  // none: a plain surface (vec3 has no default value of its own)
    if (const JsonNode* c = o.find("checker")) checker = read_checker(doc, JsonObject(doc, *c, o.member_path("checker"), {"other_colour", "size"}));
    file.scene.add(read_shape(doc, o, shape), found->second, checker);
    file.material_of.push_back(name);
    file.object_at.push_back(doc.where(node.at));
}

inline PointLight read_light(const JsonDocument& doc, const JsonObject& o)
{
    PointLight light;
    light.position = json_vec3(doc, o.require("position"), o.member_path("position"));
    if (const JsonNode* n = o.find("intensity")) light.intensity = json_vec3(doc, *n, o.member_path("intensity"), true);
    return light;
}

// The camera: the seed's unless the file says otherwise, key by key.
inline CameraKeys read_camera(const JsonDocument& doc, const JsonObject& o)
{
    const Camera seed;
    const vec3 eye = o.find("eye") ? json_vec3(doc, *o.find("eye"), o.member_path("eye")) : seed.eye;
    const JsonNode* at_node = o.find("look_at");
    const vec3 target = at_node ? json_vec3(doc, *at_node, o.member_path("look_at")) : eye + vec3(0.0f, 0.0f, 1.0f);
    const JsonNode* up_node = o.find("up");
    const vec3 up = up_node ? json_vec3(doc, *up_node, o.member_path("up")) : vec3(0.0f, -1.0f, 0.0f);
    const JsonNode* fov_node = o.find("fov");
    const float fov = fov_node ? json_float(doc, *fov_node, o.member_path("fov"), 1.0f, 170.0f) : 0.0f;
    const std::string problem = camera_problem(eye, target, up);
    if (!problem.empty()) doc.fail(o.node().at, o.path() + ": " + problem);
    return {eye, target, up, fov_node ? std::optional<float>(fov) : std::nullopt};
}

}  // namespace scene_file_detail

//! region read_scene_file
// The whole file's text into a scene. Throws SceneFileError: "line L, column C: PATH: what".
SceneFile read_scene_text(std::string text)
{
    using namespace scene_file_detail;
    const JsonDocument doc = parse_json_tree(std::move(text));
    const JsonObject root(doc, doc.root, "", {"name", "description", "camera", "background", "max_depth", "lights",
                                              "materials", "objects"});
    SceneFile file;
    if (const JsonNode* n = root.find("name")) file.name = json_string(doc, *n, "name", 80);
    if (const JsonNode* n = root.find("description")) {
        if (n->kind != Kind::string) doc.fail(n->at, std::string("description: expected a string, got ") + kind_name(n->kind));
        file.description = n->text;
    }
    if (const JsonNode* n = root.find("camera")) {
        const CameraKeys keys = read_camera(doc, JsonObject(doc, *n, "camera", {"eye", "look_at", "up", "fov"}));
        file.camera = looking_at(keys.eye, keys.look_at, keys.up, keys.fov);
        file.camera_keys = keys;
    }
    if (const JsonNode* n = root.find("background")) file.scene.background = json_vec3(doc, *n, "background", true);
    if (const JsonNode* n = root.find("max_depth")) file.max_depth = json_int(doc, *n, "max_depth", 0, kSceneFileMostDepth);
    if (const JsonNode* n = root.find("lights")) {
        const JsonNode& lights = json_list(doc, *n, "lights", kSceneFileMaxLights);
        for (std::size_t i = 0; i < lights.children.size(); ++i) {
            const std::string path = "lights[" + std::to_string(i) + "]";
            file.scene.lights.push_back(read_light(doc, JsonObject(doc, lights.children[i], path, {"position", "intensity"})));
        }
    }
    std::map<std::string, Material> materials;
    if (const JsonNode* n = root.find("materials")) materials = read_materials(doc, *n);
    const JsonNode& objects = json_list(doc, root.require("objects"), "objects", kSceneFileMaxObjects);
    for (std::size_t i = 0; i < objects.children.size(); ++i)
        read_object(doc, objects.children[i], "objects[" + std::to_string(i) + "]", materials, file);
    // Every value was checked above, at its key; this is the scene's own check, as for a
    // built-in scene, and a mismatch between the two is the program's mistake.
    validate(file.scene);
    return file;
}
//! endregion

std::optional<std::string> beyond_chapter(const SceneFile& file, int chapter, const std::string& program)
{
    for (std::size_t i = 0; i < file.scene.objects.size(); ++i) {
        const Material& m = file.scene.objects[i].material;
        std::string what = file.object_at[i] + ": objects[" + std::to_string(i) + "] has material " +
                           json_detail::quoted(file.material_of[i]) + ", ";
        if (m.transparency > 0.0f && chapter < 9)
            return what.append("which is glass (transparency ").append(describe(m.transparency)).append("): ")
                .append(program).append(" draws no glass (09_refraction and later do)");
        if (m.reflectivity > 0.0f && chapter < 7)
            return what.append("which is a mirror (reflectivity ").append(describe(m.reflectivity)).append("): ")
                .append(program).append(" draws no reflections (07_reflections and later do)");
    }
    return std::nullopt;
}

}  // namespace raystep
