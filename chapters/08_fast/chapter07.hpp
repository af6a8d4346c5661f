// Chapter 07's renderer (render_frame, one ray at a time, recursive) on a chapter-08 scene:
// the scalar renderer 08_fast is checked against and timed against.
#pragma once

#include "chapters/07_reflections/reflections.hpp"
#include "chapters/08_fast/scenes.hpp"

namespace raystep {

class Chapter07Renderer {
public:
    explicit Chapter07Renderer(const SphereScene& s) : scene_(to_scene(s))
    {
        settings_.max_depth = s.max_depth;
    }

    void render(const Camera& camera, const DirectionTable& table, Image& image,
                Counters& counters) const
    {
        DepthCounts per_depth{};
        render_frame(scene_, camera, table, settings_, image, counters, per_depth);
    }

private:
    Scene scene_;
    TraceSettings settings_;
};

}  // namespace raystep
