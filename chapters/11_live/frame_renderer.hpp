// What the live view asks of a renderer: a camera that moves, a new table of directions for
// each refinement pass, and a frame. This chapter flies chapter 10's renderer over chapter 10's
// scenes; a later chapter hands the window and the headless run a renderer and scenes of its
// own (chapter 12: triangles in packets) through MakeRenderer and SceneMenu, and neither needs
// to know which one draws.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "chapters/10_fast/renderer.hpp"
#include "chapters/10_fast/scenes.hpp"

namespace raystep::live {

class FrameRenderer {
public:
    virtual ~FrameRenderer() = default;
    // The eye and the turn from camera space (looking along +z) to the world.
    virtual void set_view(const vec3& eye, const glm::mat3& turn) = 0;
    // Camera-space directions: the focal length's, jittered for a refinement pass.
    virtual void set_camera_table(fast::DirectionTableSoA table) = 0;
    virtual void render(Image& image, Counters& counters) const = 0;
};

// A renderer for `scene` seen from `camera`; the settings' threads and depth are chapter 10's.
// It keeps what it needs of the scene: the caller's may go once it has returned.
using MakeRenderer =
    std::function<std::unique_ptr<FrameRenderer>(const Scene& scene, const Camera& camera, const fast::Settings& settings)>;

class Chapter10Frames final : public FrameRenderer {
public:
    Chapter10Frames(const Scene& scene, const Camera& camera, const fast::Settings& settings)
        : renderer_(scene, camera, settings)
    {
    }
    void set_view(const vec3& eye, const glm::mat3& turn) override { renderer_.set_view(eye, turn); }
    void set_camera_table(fast::DirectionTableSoA table) override { renderer_.set_camera_table(std::move(table)); }
    void render(Image& image, Counters& counters) const override { renderer_.render(image, counters); }

private:
    fast::Renderer renderer_;  // a copy of the scene of its own
};

inline std::unique_ptr<FrameRenderer> chapter10_frames(const Scene& scene, const Camera& camera,
                                                       const fast::Settings& settings)
{
    return std::make_unique<Chapter10Frames>(scene, camera, settings);
}

// The window's scenes, the ones keys 1 to 6 choose (as many as there are names), and what
// draws them.
struct SceneMenu {
    std::vector<std::string> names;
    std::function<Scene(const std::string& name)> scene;
    MakeRenderer renderer = chapter10_frames;
};

// Chapter 10's scenes, drawn by chapter 10's renderer.
inline SceneMenu chapter10_menu() { return {scene_names(), scene_by_name, chapter10_frames}; }

}  // namespace raystep::live
