// POV-Ray 3.7 in the bench: a renderer that shares no code with ours, on the same scene (exported
// by povray_scene, common/scene/scene_files.hpp, as chapters 04-09 do with --export-pov: the same
// size, one ray a pixel, the same depth and weight cut-off), at the same thread counts (+WT). Its
// row times what POV-Ray's own statistics call its trace time: not its start-up, parsing or the
// building of its bounding boxes (bench/povray_run.hpp runs it). Its files (the .pov, its PNG, its
// log) live in one private temporary folder for the whole run, removed at the end. Without povray
// on PATH, the rows are left out and the table says so.
#pragma once

#include <fstream>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "chapters/10_fast/bench/povray_run.hpp"
#include "common/camera/camera.hpp"
#include "common/scene/scene.hpp"
#include "common/scene/scene_files.hpp"
#include "common/shell/errors.hpp"

namespace raystep::bench {

// POV-Ray for the whole run: the program (empty: not installed) and the temporary folder,
// made when the first scene needs it.
class PovRay {
public:
    PovRay() : program_(find_on_path("povray")) {}

    bool installed() const { return !program_.empty(); }
    const std::string& program() const { return program_; }
    const std::string& folder()
    {
        if (!folder_) folder_ = std::make_unique<TemporaryFolder>("raystep-bench");
        return folder_->path();
    }

private:
    std::string program_;
    std::unique_ptr<TemporaryFolder> folder_;
};

// One scene's POV-Ray: its file in the folder, and the last run at each thread count.
struct PovRayScene {
    std::string file;           // "NAME.pov", in PovRay::folder()
    std::vector<PovRayRun> last;  // last[t - 1]: the latest run with t threads

    bool ran() const { return !last.empty() && !last[0].log.empty(); }
    // The version its banner names ("3.7.0.10.unofficial" prints as "3.7.0.10"), or "3.7".
    std::string version() const
    {
        std::smatch m;
        if (ran() && std::regex_search(last[0].log, m, std::regex("Ray Tracer Version ([0-9]+(\\.[0-9]+)*)")))
            return m[1].str();
        return "3.7";
    }
};

// The scene written for POV-Ray into `folder` as NAME.pov, drawn as the bench draws it: Phong
// with hard shadows, mirrors, glass when `glass` (the scene has some), to `depth` reflections and
// refractions after the primary ray, and the weight cut-off `min_weight`.
inline PovRayScene export_for_povray(const std::string& folder, const std::string& name, const Scene& scene,
                                     const Camera& camera, bool glass, int depth, float min_weight,
                                     int max_threads)
{
    PovRayScene s;
    s.file = name + ".pov";
    s.last.resize(static_cast<std::size_t>(max_threads));
    const PovSettings settings{"bench: scene '" + name + "', depth " + std::to_string(depth), PovLighting::shadowed,
                               true, glass, depth, min_weight};
    std::ofstream out(folder + "/" + s.file, std::ios::binary);
    out << povray_scene(scene, camera, settings);
    out.close();
    if (!out) throw IoError("cannot write " + folder + "/" + s.file);
    return s;
}

}  // namespace raystep::bench
