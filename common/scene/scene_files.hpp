// Scenes in files: what a chapter's program needs to draw a scene file (--scene-file PATH),
// to write a scene as one, and to write it for POV-Ray (--export-pov PATH). This header is the
// whole of what a chapter sees. The work behind it is a library of its own, compiled once and
// linked by chapters 04 on (CMake's raystep_scene_files): the JSON reader with its messages
// (scene_file.cpp, on json_tree.hpp, json_fields.hpp and json_text.hpp), the file's bytes
// (scene_input.cpp), the writer (scene_writer.cpp) and the POV-Ray export (povray.cpp, on
// povray.hpp). docs/scene-files.md defines the format and docs/povray.md the export.
// Every problem with a file is a SettingError, which the program around the tracer turns into
// one line and exit 2 (common/shell/program.hpp): it names the file, the line and column, the
// key's path and what was expected, as "gallery.json: line 12, column 5: objects[3].material:
// no material named 'chrom', did you mean 'chrome'? (the materials are chrome, floor, red)".
// Introduced in chapter 04, the first to read scene files.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "common/camera/camera.hpp"
#include "common/scene/scene.hpp"

namespace raystep {

// What a scene file may hold, at most. The file's size bounds the time a read takes; the
// count of values bounds the memory (a tree node is about 130 bytes, so a file of a million
// tiny values needs about 130 MB); the nesting depth bounds the recursion of every walk over
// the tree (a scene nests five deep: objects, an object, its checker, a colour).
inline constexpr std::size_t kSceneFileMaxBytes = std::size_t{16} << 20;  // 16 MiB
inline constexpr std::size_t kSceneFileMaxValues = 1000000;
inline constexpr int kSceneFileMaxDepth = 16;
inline constexpr std::size_t kSceneFileMaxObjects = 100000;
inline constexpr std::size_t kSceneFileMaxLights = 100;
// The most "max_depth" may be: chapter 07's kMaxDepthLimit, which it checks.
inline constexpr int kSceneFileMostDepth = 16;

// A file's "camera" as it gives it, kept to write it back unchanged (the turn and focal
// distance worked out from it would not give back the same digits).
struct CameraKeys {
    vec3 eye, look_at, up;
    std::optional<float> fov;  // degrees, across; none: the seed's
};

struct SceneFile {
    std::string name;         // "name", or empty
    std::string description;  // "description", or empty
    Scene scene;
    Camera camera;            // its width and height are the command line's, set by the program
    std::optional<CameraKeys> camera_keys;  // the file's "camera", if it has one
    std::optional<int> max_depth;         // "max_depth", or the chapter's own
    std::vector<std::string> material_of; // each object's material name, in the order of objects
    std::vector<std::string> object_at;   // where each object is: "line L, column C"
};

// ---- Reading (scene_file.cpp, scene_input.cpp)

// The --scene-file flag's line in every chapter's --help.
inline constexpr const char* kSceneFileHelp =
    "draw the scene in this JSON file instead (docs/scene-files.md; scenes/ holds the built-in ones)";

// A file's text into a scene, every key checked against docs/scene-files.md. Throws
// SettingError: "line L, column C: PATH: what".
SceneFile read_scene_text(std::string text);

// What a chapter cannot draw, each with the chapter that can: the first such thing in the
// file, as "line L, column C: objects[3] ... (09_refraction and later do)", or nothing.
std::optional<std::string> beyond_chapter(const SceneFile& file, int chapter, const std::string& program);

// A file's bytes: at most 16 MiB (so /dev/zero ends too), a folder, a pipe or a socket refused.
std::string read_scene_bytes(const std::string& path);

// The chapter's number from its program's name ("07_reflections": 7).
int chapter_number(const std::string& program);

// The scene of --scene-file PATH, if the chapter named `program` can draw it; else a
// SettingError that starts with the path.
SceneFile scene_file_for(const std::string& path, const std::string& program);

// The same for a path that may be empty (no --scene-file: none).
inline std::optional<SceneFile> scene_file_if_given(const std::string& path, const std::string& program)
{
    if (path.empty()) return std::nullopt;
    return scene_file_for(path, program);
}

// The camera a run draws with: the file's (or the seed's) at the command line's size.
inline Camera camera_for(const std::optional<SceneFile>& file, int width, int height)
{
    Camera camera = file ? file->camera : Camera{};
    camera.width = width;
    camera.height = height;
    return camera;
}

// The report's words for the file drawn: its path, and its name if it has one.
inline std::string scene_file_line(const std::string& path, const SceneFile& file)
{
    return path + (file.name.empty() ? "" : " (" + file.name + ")");
}

// ---- Writing (scene_writer.cpp)

// A built-in scene as a file: its materials named "material_1", "material_2", ... in the
// order the objects first use them (one name for materials that are equal in every field).
SceneFile scene_file_of(const Scene& scene, const std::string& name, std::optional<int> max_depth);

// The file's text. Every float has the fewest digits that read back to the same float, so the
// text read and written again is the same text.
std::string scene_file_text(const SceneFile& file);

// ---- POV-Ray's scene language (povray.cpp, povray.hpp)

// What the chapter's renderer does with a scene, as far as POV-Ray must know.
enum class PovLighting {
    flat,        // chapter 04: each surface's colour as it is, no lights, no sRGB curve
    unshadowed,  // chapter 05: Phong, every light in front of a surface reaches it
    shadowed,    // chapter 06 on: Phong with hard shadows
};

struct PovSettings {
    std::string title;  // the first comment line
    PovLighting lighting = PovLighting::shadowed;
    bool reflections = false;  // chapter 07 on: mirrors mix (1 - k) local + k reflected
    bool glass = false;        // chapter 09 on: transparency, refraction, Fresnel, absorption
    int max_depth = 0;         // reflected and transmitted rays after the primary one
    float min_weight = 1.0f / 255.0f;  // chapter 07's weight cut-off (POV-Ray's adc_bailout)
};

// The help line of --export-pov, a flag of every chapter from 04 on that draws these scenes.
inline constexpr const char* kExportPovHelp =
    "also write the scene as POV-Ray 3.7 SDL, as this chapter draws it (docs/povray.md)";

// The whole POV-Ray file: the settings, the background, the camera, the lights, the objects.
std::string povray_scene(const Scene& scene, const Camera& camera, const PovSettings& s);

}  // namespace raystep
