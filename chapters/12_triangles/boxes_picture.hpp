// The tree at work, drawn: each pixel coloured by how many of the tree's boxes its camera ray
// tested on the way to its closest hit (shadow rays left out). The boxes show through: a ray
// that misses the root box tests one (above and below the band the root box makes across the
// picture), a ray through the root box beside every object a handful, and a ray that meets a
// mesh dozens, one or two a level on its way down to a leaf and the neighbours it also passes
// through. Written beside the chapter's image as NAME-boxes.png; the colours are chapter 08's
// heat ramp, one step per doubling of the count.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "chapters/08_antialiasing/heat_map.hpp"
#include "chapters/12_triangles/scene_bvh.hpp"
#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/image/label.hpp"

namespace raystep {

struct BoxesPicture {
    std::uint64_t rays = 0, boxes = 0;  // camera rays, and the boxes they tested
    std::uint64_t most = 0;             // the most boxes one ray tested
};

// The ramp's steps: up to 1 box (the root alone), up to 8, 16 and 32, and more.
inline constexpr std::uint64_t kBoxSteps[] = {1, 8, 16, 32};

inline int box_step(std::uint64_t boxes)
{
    int step = 0;
    for (const std::uint64_t limit : kBoxSteps) step += boxes > limit;
    return step;
}

inline BoxesPicture draw_boxes_picture(const SceneBvh& bvh, const Camera& camera, const DirectionTable& table,
                                       Image& image)
{
    BoxesPicture picture;
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            Counters counters;
            TreeCounters tree;
            bvh.closest_hit(Ray{camera.eye, table.at(x, y)}, counters, tree);
            ++picture.rays;
            picture.boxes += tree.nodes_visited;
            picture.most = std::max(picture.most, tree.nodes_visited);
            image.set(x, y, heat_colour(box_step(tree.nodes_visited)));
        }
    std::vector<LegendEntry> legend;
    std::uint64_t from = 1;
    for (const std::uint64_t limit : kBoxSteps) {
        legend.push_back({heat_colour(static_cast<int>(legend.size())),
                          from == limit ? std::to_string(limit) : std::to_string(from) + "-" + std::to_string(limit)});
        from = limit + 1;
    }
    legend.push_back({heat_colour(static_cast<int>(legend.size())), "more"});
    const int scale = label_scale(camera.width);
    draw_legend(image, 4 * scale, 4 * scale, "boxes tested:", legend, scale, vec3(0.95f), vec3(0.32f));
    return picture;
}

}  // namespace raystep
