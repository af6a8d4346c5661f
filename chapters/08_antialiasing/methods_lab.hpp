// The ways of sampling a pixel this chapter compares, each rendered into an 8-bit image.
#pragma once

#include <string>

#include "chapters/08_antialiasing/adaptive.hpp"
#include "chapters/08_antialiasing/uniform.hpp"
#include "common/image/image.hpp"
#include "common/shell/report.hpp"

namespace raystep {

struct Method {
    std::string sampling;  // "grid", "stratified", "halton" or "adaptive"
    int samples = 1;       // samples a pixel (adaptive: ignored, its settings decide)
    bool filtered = false; // the checker filtered over each sample's footprint

    std::string label() const { return sampling + (filtered ? "+box" : ""); }
};

struct Rendered {
    Image image{1, 1};
    Counters tally;
    AdaptiveStats stats;  // adaptive only
    double ms = 0.0;      // render time (measured)
};

inline Pattern pattern_named(const std::string& name)
{
    return name == "grid" ? Pattern::grid : name == "halton" ? Pattern::halton : Pattern::stratified;
}

inline Rendered render_method(const View& scene_view, const Method& method,
                              const AdaptiveSettings& adaptive, int threads)
{
    View view = scene_view;
    view.filter_checker = method.filtered;
    Rendered out;
    Film film(view.camera.width, view.camera.height);
    Stopwatch watch;
    if (method.sampling == "adaptive")
        render_adaptive(view, adaptive, threads, film, out.tally, out.stats);
    else
        render_uniform(view, pattern_named(method.sampling), method.samples, threads, film, out.tally);
    out.image = film.developed();
    out.ms = watch.elapsed_ms();
    return out;
}

}  // namespace raystep
