// Chapter 12's scene in chapter 11's window (--window): the window and its keys are chapter
// 11's, the frames are drawn by the packet renderer (packet_render.hpp), handed to the window
// through chapter 11's FrameRenderer. The window has one scene here, this chapter's, and no
// scene file: its help line leaves out the scene keys and F5, which do nothing.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "chapters/11_live/frame_renderer.hpp"
#include "chapters/12_triangles/packet_render.hpp"

namespace raystep {

class PacketFrames final : public live::FrameRenderer {
public:
    PacketFrames(const Scene& scene, std::shared_ptr<const CornerNormals> normals, const Camera& camera, int threads)
        : scene_(scene), normals_(std::move(normals)), renderer_(scene_, camera, threads, normals_.get())
    {
    }
    void set_view(const vec3& eye, const glm::mat3& turn) override { renderer_.set_view(eye, turn); }
    void set_camera_table(fast::DirectionTableSoA table) override { renderer_.set_camera_table(std::move(table)); }
    void render(Image& image, Counters& counters) const override { renderer_.render(image, counters); }

private:
    Scene scene_;  // first: renderer_ holds references to it and to the normals
    std::shared_ptr<const CornerNormals> normals_;
    PacketRenderer renderer_;
};

// The window's one scene, chapter 12's (with its corner normals), drawn in packets.
inline live::SceneMenu triangle_menu(const Scene& scene, const std::shared_ptr<const CornerNormals>& normals)
{
    live::SceneMenu menu;
    menu.names = {"triangles"};
    menu.scene = [scene](const std::string&) { return scene; };
    menu.renderer = [normals](const Scene& s, const Camera& camera, const fast::Settings& settings) {
        return std::make_unique<PacketFrames>(s, normals, camera, settings.threads);
    };
    return menu;
}

}  // namespace raystep
