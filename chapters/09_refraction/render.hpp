// Chapter 09's frame: one primary ray a pixel, traced with reflection and refraction, rows
// shared among threads (chapter 08's for_each_row). Every pixel depends on itself alone, so
// the image and the summed counts are the same for any number of threads.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "chapters/08_antialiasing/parallel.hpp"
#include "chapters/09_refraction/refraction.hpp"
#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/maths/checks.hpp"

namespace raystep {

// `row_done` is called after every row (a progress line), from whichever thread drew it.
template <typename RowDone>
Counters render_glass(const Scene& scene, const Camera& camera, const DirectionTable& table,
                   const GlassSettings& settings, int threads, Image& image, RowDone&& row_done)
{
    if (settings.trace.max_depth < 0 || settings.trace.max_depth > kMaxDepthLimit)
        throw SettingError("max depth must be 0 to " + std::to_string(kMaxDepthLimit) + ", got " +
                         std::to_string(settings.trace.max_depth));
    static const SrgbTable srgb;
    std::vector<Counters> tallies(static_cast<std::size_t>(std::max(threads, 1)));
    for_each_row(camera.height, threads, [&](int y, int worker) {
        Counters& tally = tallies[static_cast<std::size_t>(worker)];
        for (int x = 0; x < camera.width; ++x) {
            const Ray ray{camera.eye, table.at(x, y)};
            ++tally.primary_rays;
            srgb.set_pixel(image, x, y, trace_glass(scene, ray, Media{}, 0, 1.0f, settings, tally));
        }
        row_done();
    });
    Counters total;
    for (const Counters& t : tallies) total += t;
    return total;
}

}  // namespace raystep
