// Chapter 04: planes. The ray-plane intersection (common/shapes/plane.hpp) joins the
// sphere's in the closest-hit loop (common/scene/scene.hpp); the ground is a checkered plane.
// Each pixel still takes the flat colour of what it sees. docs/04-planes.md walks through this;
// ground_lab.hpp measures why the ground is a plane and not a huge sphere.
#pragma once

#include <optional>

#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/scene/counters.hpp"
#include "common/scene/scene.hpp"

namespace raystep {

//! region render_flat
inline void render_flat(const Scene& scene, const Camera& camera, const DirectionTable& table,
                        Image& image, Counters& counters)
{
    for (int y = 0; y < camera.height; ++y) {
        for (int x = 0; x < camera.width; ++x) {
            const Ray ray{camera.eye, table.at(x, y)};
            ++counters.primary_rays;
            const std::optional<Hit> hit = closest_hit(ray, scene, counters);
            image.set(x, y, hit ? colour_at(scene.objects[static_cast<std::size_t>(hit->object)], ray.at(hit->t))
                                : scene.background);
        }
    }
}
//! endregion

}  // namespace raystep
