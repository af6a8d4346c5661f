// Uniform supersampling: the same number of samples in every pixel, placed by one of the
// patterns of chapters/08_antialiasing/patterns.hpp, averaged by a box filter.
#pragma once

#include <cmath>
#include <functional>
#include <vector>

#include "chapters/08_antialiasing/film.hpp"
#include "chapters/08_antialiasing/parallel.hpp"
#include "chapters/08_antialiasing/patterns.hpp"
#include "chapters/08_antialiasing/sample.hpp"

namespace raystep {


// n samples of `pattern` in every pixel, into `film` (which starts empty). `pass` seeds the
// pixels' generators (the reference draws other numbers than the images it judges);
// row_done, if given, is called after each row (from the thread that drew it).
inline void render_uniform(const View& view, Pattern pattern, int n, int threads, Film& film,
                           Counters& tally, int pass = 0,
                           const std::function<void()>& row_done = nullptr)
{
    std::vector<Counters> tallies(static_cast<std::size_t>(std::max(1, threads)));
    std::vector<std::vector<Offset>> offsets(tallies.size());
    for (auto& o : offsets) o.reserve(static_cast<std::size_t>(n));
    const int k = grid_side(n);
    const float spacing = k > 0 ? 1.0f / static_cast<float>(k) : 1.0f / std::sqrt(static_cast<float>(n));
    for_each_row(view.camera.height, threads, [&](int y, int worker) {
        Counters& mine = tallies[static_cast<std::size_t>(worker)];
        std::vector<Offset>& pixel = offsets[static_cast<std::size_t>(worker)];
        for (int x = 0; x < view.camera.width; ++x) {
            Random random = pixel_random(x, y, pass);
            pixel_offsets(pattern, n, random, pixel);
            for (const Offset& o : pixel) film.add(x, y, sample(view, x, y, o, spacing, mine));
        }
        if (row_done) row_done();
    });
    for (const Counters& t : tallies) tally += t;
}

}  // namespace raystep
