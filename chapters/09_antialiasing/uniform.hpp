// Uniform supersampling: the same number of samples in every pixel, placed by one of the
// patterns of chapters/09_antialiasing/patterns.hpp, averaged by a box filter.
#pragma once

#include <functional>
#include <vector>

#include "chapters/09_antialiasing/film.hpp"
#include "chapters/09_antialiasing/parallel.hpp"
#include "chapters/09_antialiasing/patterns.hpp"
#include "chapters/09_antialiasing/radiance.hpp"
#include "common/camera/camera.hpp"

namespace raystep {

// Everything a sample needs to know about the picture.
struct View {
    const Scene& scene;
    Camera camera;
    TraceSettings settings;
};

//! region sample_ray
// The ray through offset (u, v) of pixel (x, y): the camera's direction to the pixel's
// corner plus the offset, normalized per sample (the seed's table of corner directions
// cannot simply be shifted: a unit vector plus an offset is no longer unit length).
inline Ray sample_ray(const Camera& camera, int x, int y, const Offset& offset)
{
    const vec3 through = camera.through_pixel(x, y) + vec3(offset.u, offset.v, 0.0f);
    return {camera.eye, glm::normalize(through)};
}
//! endregion

// n samples of `pattern` in every pixel, into `film` (which starts empty). `pass` seeds the
// pixels' generators (the reference draws other numbers than the images it judges);
// row_done, if given, is called after each row (from the thread that drew it).
inline void render_uniform(const View& view, Pattern pattern, int n, int threads, Film& film,
                           RayTally& tally, int pass = 0,
                           const std::function<void()>& row_done = nullptr)
{
    std::vector<RayTally> tallies(static_cast<std::size_t>(std::max(1, threads)));
    std::vector<std::vector<Offset>> offsets(tallies.size());
    for (auto& o : offsets) o.reserve(static_cast<std::size_t>(n));
    for_each_row(view.camera.height, threads, [&](int y, int worker) {
        RayTally& mine = tallies[static_cast<std::size_t>(worker)];
        std::vector<Offset>& pixel = offsets[static_cast<std::size_t>(worker)];
        for (int x = 0; x < view.camera.width; ++x) {
            Random random = pixel_random(x, y, pass);
            pixel_offsets(pattern, n, random, pixel);
            for (const Offset& o : pixel)
                film.add(x, y, radiance(view.scene, view.settings, sample_ray(view.camera, x, y, o), mine));
        }
        if (row_done) row_done();
    });
    for (const RayTally& t : tallies) add(tally, t);
}

}  // namespace raystep
