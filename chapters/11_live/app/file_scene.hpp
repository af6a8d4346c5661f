// --scene-file PATH in chapter 11: the file read and checked as every chapter from 04 on reads
// it (common/scene/scene_files.hpp), with what the window and the headless run take from it:
// the scene, the depth to draw it to, and the camera to start from. The window reads the same
// path again on F5 (chapters/11_live/app/event_loop.hpp).
#pragma once

#include <optional>
#include <string>

#include "chapters/07_reflections/scenes.hpp"
#include "chapters/09_refraction/glass_shadows.hpp"
#include "chapters/10_fast/renderer.hpp"
#include "chapters/11_live/look_camera.hpp"
#include "common/scene/scene_files.hpp"

namespace raystep::live {

struct FileScene {
    Scene scene;
    int max_depth = kBenchMaxDepth;
    Camera camera;      // the file's, at the seed's 640x480 (only its eye, turn and focal count)
    LookCamera start;   // the live camera it gives
    std::string name;   // the file's own name for its scene, else the path
    std::string line;   // the report's words: the path, and the name if the file has one
};

// Reads and checks PATH; every problem is a SettingError with the line the command line prints.
inline FileScene read_file_scene(const std::string& path, const std::string& program)
{
    const SceneFile file = scene_file_for(path, program);
    validate(file.scene);
    FileScene f;
    f.scene = file.scene;
    // A file's own depth, else chapter 09's for glass and chapter 07's for the rest, as chapter 10 does.
    f.max_depth = file.max_depth.value_or(has_transparent_objects(file.scene) ? kMaxDepthLimit : kBenchMaxDepth);
    f.camera = file.camera;
    f.start = look_camera_of(file.camera);
    f.name = file.name.empty() ? path : file.name;
    f.line = scene_file_line(path, file);
    return f;
}

// `settings` with the file's depth.
inline fast::Settings settings_for_file(fast::Settings settings, const FileScene& f)
{
    settings.max_depth = f.max_depth;
    return settings;
}

}  // namespace raystep::live
