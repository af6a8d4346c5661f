// A scene as a scene file's text (docs/scene-files.md), the reverse of
// scene_file.cpp: what `10_fast --scene random500 --write-scene-file PATH` writes.
// Every float is written with the fewest digits that read back to the same float, so a scene
// written and read again is the same scene, bit for bit (the reader keeps a normal that is
// already of unit length as it is written, rather than normalizing it again).
// Chapter 08 names its cached references by a hash of the text. Part of the scene-file
// library that common/scene/scene_files.hpp declares.
#include "common/scene/scene_files.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace raystep {

namespace writer_detail {

inline std::string number(float value)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);  // shortest round trip
    return std::string(buffer, result.ptr);
}

// Built by appending: g++ 12 warns falsely (GCC bug 105651) on "text" + std::string, and
// -Werror builds would fail.
inline std::string triple(const vec3& v)
{
    std::string text = "[";
    text.append(number(v.x)).append(", ").append(number(v.y)).append(", ").append(number(v.z));
    return text += ']';
}

// A JSON string: quotes, backslashes and control characters escaped.
inline std::string string(const std::string& text)
{
    std::string out = "\"";
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (byte < 0x20) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\u%04x", byte);
            out += escaped;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

inline bool same(const Material& a, const Material& b)
{
    return a.colour == b.colour && a.ambient == b.ambient && a.diffuse == b.diffuse && a.specular == b.specular &&
           a.shininess == b.shininess && a.reflectivity == b.reflectivity && a.transparency == b.transparency &&
           a.refractive_index == b.refractive_index && a.absorption == b.absorption;
}

// The Phong weights always; the glass fields only when the material is glass (or absorbs).
inline std::string material(const Material& m)
{
    const Material opaque;
    std::string out = "{\"colour\": " + triple(m.colour) + ", \"ambient\": " + number(m.ambient) +
                      ", \"diffuse\": " + number(m.diffuse) + ", \"specular\": " + number(m.specular) +
                      ", \"shininess\": " + number(m.shininess) + ", \"reflectivity\": " + number(m.reflectivity);
    if (m.transparency != opaque.transparency) out += ", \"transparency\": " + number(m.transparency);
    if (m.refractive_index != opaque.refractive_index) out += ", \"refractive_index\": " + number(m.refractive_index);
    if (m.absorption != opaque.absorption) out += ", \"absorption\": " + triple(m.absorption);
    return out + "}";
}

inline std::string object(const Object& o, const std::string& material_name)
{
    std::string out = "{";
    if (const Sphere* s = std::get_if<Sphere>(&o.shape)) {
        out += "\"shape\": \"sphere\", \"centre\": " + triple(s->centre) + ", \"radius\": " + number(s->radius);
    } else if (const Plane* p = std::get_if<Plane>(&o.shape)) {
        out += "\"shape\": \"plane\", \"point\": " + triple(p->point) + ", \"normal\": " + triple(p->normal);
    } else {
        // The files describe spheres and planes; meshes come from their own files (OBJ).
        throw SceneError("a scene file holds spheres and planes, not triangles");
    }
    out += ", \"material\": " + string(material_name);
    if (has_pattern(o.checker))
        out += ", \"checker\": {\"other_colour\": " + triple(o.checker.other_colour) + ", \"size\": " +
               number(o.checker.size) + "}";
    return out + "}";
}

}  // namespace writer_detail

SceneFile scene_file_of(const Scene& scene, const std::string& name, std::optional<int> max_depth)
{
    SceneFile file;
    file.name = name;
    file.scene = scene;
    file.max_depth = max_depth;
    std::vector<const Material*> named;
    for (const Object& o : scene.objects) {
        std::size_t i = 0;
        while (i < named.size() && !writer_detail::same(*named[i], o.material)) ++i;
        if (i == named.size()) named.push_back(&o.material);
        file.material_of.push_back("material_" + std::to_string(i + 1));
    }
    return file;
}

//! region write_scene_file
std::string scene_file_text(const SceneFile& file)
{
    using namespace writer_detail;
    std::string out = "{\n";
    if (!file.name.empty()) out += "  \"name\": " + string(file.name) + ",\n";
    if (!file.description.empty()) out += "  \"description\": " + string(file.description) + ",\n";
    if (const auto& c = file.camera_keys) {
        out += "  \"camera\": {\"eye\": " + triple(c->eye) + ", \"look_at\": " + triple(c->look_at) +
               ", \"up\": " + triple(c->up) + (c->fov ? ", \"fov\": " + number(*c->fov) : "") + "},\n";
    }
    if (file.max_depth) out += "  \"max_depth\": " + std::to_string(*file.max_depth) + ",\n";
    out += "  \"background\": " + triple(file.scene.background) + ",\n  \"lights\": [";
    for (std::size_t i = 0; i < file.scene.lights.size(); ++i)
        out += std::string(i ? "," : "") + "\n    {\"position\": " + triple(file.scene.lights[i].position) +
               ", \"intensity\": " + triple(file.scene.lights[i].intensity) + "}";
    out += "\n  ],\n  \"materials\": {";
    std::vector<std::string> written;
    for (std::size_t i = 0; i < file.scene.objects.size(); ++i) {
        const std::string& name = file.material_of[i];
        if (std::find(written.begin(), written.end(), name) != written.end()) continue;
        out += std::string(written.empty() ? "" : ",") + "\n    " + string(name) + ": " +
               material(file.scene.objects[i].material);
        written.push_back(name);
    }
    out += "\n  },\n  \"objects\": [";
    for (std::size_t i = 0; i < file.scene.objects.size(); ++i)
        out += std::string(i ? "," : "") + "\n    " + object(file.scene.objects[i], file.material_of[i]);
    return out + "\n  ]\n}\n";
}
//! endregion

}  // namespace raystep
