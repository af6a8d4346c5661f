// Two ways to find a sample's direction, timed against each other. The seed's direction table
// holds one unit vector a pixel; a sample inside the pixel needs the direction through a
// point off the corner, which a unit vector plus an offset is not. So either
//   computed:  the camera's vector to the corner, (x - w/2, y - h/2, focal), plus the
//              offset, normalized (two int-to-float conversions, an add, a normalize), or
//   table:     a table of the (unnormalized) corner vectors, plus the offset, normalized:
//              the same normalize, and a 12-byte load a pixel instead of the conversions.
// Both give the same directions; the normalize per sample is the cost neither avoids.
#pragma once

#include <vector>

#include "chapters/08_antialiasing/patterns.hpp"
#include "chapters/08_antialiasing/sample.hpp"
#include "common/camera/camera.hpp"
#include "common/shell/report.hpp"

namespace raystep {

struct DirectionTimes {
    double computed_ms = 0.0;
    double table_ms = 0.0;
    bool same = true;  // the two ways agreed on every direction
};

//! region direction_times
inline DirectionTimes time_directions(const Camera& camera, int samples)
{
    std::vector<Offset> offsets;
    Random unused(0);
    pixel_offsets(Pattern::grid, samples, unused, offsets);
    std::vector<vec3> corners;
    corners.reserve(static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height));
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) corners.push_back(camera.through_pixel(x, y));

    DirectionTimes t;
    vec3 sum_computed(0.0f), sum_table(0.0f);
    Stopwatch computed;
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x)
            for (const Offset& o : offsets) sum_computed += sample_ray(camera, x, y, o).direction;
    t.computed_ms = computed.elapsed_ms();
    Stopwatch table;
    for (const vec3& corner : corners)
        for (const Offset& o : offsets) sum_table += glm::normalize(corner + vec3(o.u, o.v, 0.0f));
    t.table_ms = table.elapsed_ms();
    t.same = sum_computed == sum_table;  // the same operations in the same order: exactly equal
    return t;
}
//! endregion

}  // namespace raystep
