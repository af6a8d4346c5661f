// The two measurements docs/10-fast.md is built on, as functions 10_fast runs on request:
//   steps:     the renderer with one trick more per row, from chapter 07's renderer to the
//              final kernel, interleaved rounds, each image compared with chapter 07's;
//   crossover: brute force against the BVH on random scenes of growing size, to place the
//              switch (kernel.hpp, kBvhCrossover).
// Times are printed after a "~" (measured); everything else is deterministic.
#pragma once

#include <algorithm>
#include <cstdio>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "chapters/07_reflections/reflections.hpp"
#include "chapters/09_refraction/render.hpp"
#include "chapters/10_fast/renderer.hpp"
#include "chapters/10_fast/scenes.hpp"
#include "common/image/compare.hpp"
#include "common/shell/progress.hpp"
#include "common/shell/report.hpp"

namespace raystep::experiments {

struct Step {
    std::string what;
    std::function<void(Image&, Counters&)> render;
    std::vector<double> times;
    PixelDifferences against_first;  // its image against the first row's
    const fast::Renderer* renderer = nullptr;  // the step's renderer, when it is 10_fast
};

inline std::string cell(const std::string& s, std::size_t width, bool left = false)
{
    if (s.size() >= width) return s + " ";
    return left ? s + std::string(width - s.size(), ' ') : std::string(width - s.size(), ' ') + s;
}

inline std::string fixed(double v, int decimals)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
    return buffer;
}

// Renders every step once (warm-up), then `rounds` rounds of one frame per step.
inline void time_steps(std::vector<Step>& steps, int width, int height, int rounds, Progress& progress)
{
    std::vector<Image> images(steps.size(), Image(width, height));
    for (int r = -1; r < rounds; ++r)
        for (std::size_t i = 0; i < steps.size(); ++i) {
            Counters c;
            Stopwatch watch;
            steps[i].render(images[i], c);
            if (r >= 0) steps[i].times.push_back(watch.elapsed_ms());
            progress.advance();
        }
    for (std::size_t i = 0; i < steps.size(); ++i)
        steps[i].against_first = compare_pixels(images[0], images[i]);
}

//! region steps
// One trick more per row. The exact ones keep chapter 07's image (09's, with glass); the shortcuts may move a
// pixel by a level, and the table shows how many do.
inline std::vector<Step> make_steps(const Scene& scene, int max_depth, const Camera& camera,
                                    const DirectionTable& table,
                                    std::vector<std::unique_ptr<fast::Renderer>>& keep)
{
    std::vector<Step> steps;
    if (has_transparent_objects(scene)) {  // chapter 09's renderer draws glass
        const GlassSettings limits = glass_settings_for(scene, max_depth);
        steps.push_back({"chapter 09's renderer: one ray at a time",
                         [&scene, &camera, &table, limits](Image& im, Counters& c) {
                             c += render_glass(scene, camera, table, limits, 1, im, [] {});
                         }, {}, {}});
    } else if (count_of<Sphere>(scene) <= 600) {  // chapter 07's renderer is affordable
        const TraceSettings limits = trace_settings_for(scene, max_depth);
        steps.push_back({"chapter 07's renderer: one ray at a time",
                         [&scene, &camera, &table, limits](Image& im, Counters& c) {
                             render_frame(scene, camera, table, limits, im, c);
                         }, {}, {}});
    }
    auto add_step = [&](std::string what, const fast::Settings& s) {
        keep.push_back(std::make_unique<fast::Renderer>(scene, camera, s));
        const fast::Renderer* r = keep.back().get();
        steps.push_back({std::move(what), [r](Image& im, Counters& c) { r->render(im, c); }, {}, {}, r});
    };
    const std::string lanes = std::to_string(simd::kLanes);  // 16 with AVX-512, 8 with AVX2
    fast::Settings s = fast::Settings::exact();
    s.max_depth = max_depth;
    s.threads = 1;
    s.shading.whole_power = false;
    s.accel = fast::Accel::brute;
    s.skip_sqrt = s.direction_table = s.eye_terms = s.cones = s.packed_pixels = s.sky_bytes = false;
    s.glass_in_packets = false;  // glass lanes to chapter 09's code, one at a time, until its own step
    add_step("+ " + lanes + " rays a packet, SoA spheres, SIMD hits and shading", s);
    s.skip_sqrt = true;
    add_step("+ no sqrt or division where no lane can hit", s);
    s.direction_table = true;
    add_step("+ primary directions from the table", s);
    s.eye_terms = true;
    add_step("+ eye - centre terms once per sphere", s);
    s.cones = true;
    add_step("+ no test of a sphere outside a packet's cone", s);
    s.packed_pixels = true;
    add_step("+ " + lanes + " pixels' bytes written at once", s);
    s.sky_bytes = true;
    add_step("+ a packet that sees only the sky: its bytes copied", s);
    s.divide_once = true;
    add_step("+ 1/(d.d) once per ray, not divisions per sphere", s);
    s.shading.whole_power = true;
    add_step("+ x^shininess for " + lanes + " lanes at once, not lane by lane", s);
    s.shading.rsqrt = true;
    add_step("+ rsqrt and a Newton step, not sqrt and divisions", s);
    if (fast::choose_kernel(scene, fast::Settings{}).glass) {
        s.glass_in_packets = true;
        add_step("+ glass rays regrouped into full packets, depth by depth", s);
    }
    // Last of the shading shortcuts: before the regrouping, glass lanes shade in chapter 09's
    // code, which calls std::pow whatever this says.
    s.shading.squarings_past_255 = true;
    add_step("+ x^shininess past 255 squared too, not std::pow", s);
    if (fast::choose_kernel(scene, fast::Settings{}).bvh) {
        s.accel = fast::Accel::automatic;
        add_step("+ BVH (more than " + std::to_string(fast::kBvhCrossover) + " spheres)", s);
    }
    s.threads = 2;
    s.rows_per_task = 1;
    add_step("+ 2 threads, taking rows one at a time", s);
    s.rows_per_task = fast::Settings{}.rows_per_task;
    add_step("+ " + std::to_string(s.rows_per_task) + " rows at a time: the table read in order", s);
    return steps;
}
//! endregion

// Deterministic columns first, padded; the measured ones after, unpadded (a measured number's
// width must not move anything docsync compares: only the numbers after a "~" are masked).
inline void print_steps(const std::vector<Step>& steps, std::ostream& out)
{
    out << cell("step", 56, true) << cell("px != first", 12) << cell("levels", 7)
        << "   median, best, x previous row, x first row\n";
    double previous = 0.0, first = 0.0;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const double med = median(steps[i].times);
        const double best = *std::min_element(steps[i].times.begin(), steps[i].times.end());
        if (i == 0) first = previous = med;
        out << cell(steps[i].what, 56, true) << cell(std::to_string(steps[i].against_first.differing), 12)
            << cell(std::to_string(steps[i].against_first.largest), 7) << "   ~" << fixed(med, 2) << " ms, ~"
            << fixed(best, 2) << " ms, x ~" << fixed(previous / med, 2) << ", x ~"
            << fixed(first / med, 2) << "\n";
        previous = med;
    }
}

// For a scene with glass: how full the last step's packets were, regrouped and not (one frame
// more, untimed).
inline void print_occupancy(const std::vector<Step>& steps, int width, int height, std::ostream& out)
{
    const fast::Renderer* r = steps.back().renderer;
    if (r == nullptr || !r->kernel().glass_packets) return;
    Image image(width, height);
    Counters c;
    fast::LaneTally lanes;
    r->render(image, c, &lanes);
    out << "lanes live in the last row's secondary packets: " << fixed(100.0 * lanes.occupancy(-1), 1)
        << " % regrouped, " << fixed(100.0 * lanes.occupancy(-1, false), 1)
        << " % had each packet kept its own rays\n";
}

// Brute force and the BVH, 1 thread, on random scenes of `counts` spheres (plus the ground).
inline void crossover(const Camera& camera, const std::vector<int>& counts, int rounds,
                      Progress& progress, std::ostream& out)
{
    out << cell("spheres", 9) << cell("tests brute", 14) << cell("tests BVH", 12)
        << "   brute ms, BVH ms, brute / BVH\n";
    for (int n : counts) {
        const Scene scene = random_scene(n);
        fast::Settings s;
        s.threads = 1;
        s.accel = fast::Accel::brute;
        const fast::Renderer brute(scene, camera, s);
        s.accel = fast::Accel::bvh;
        const fast::Renderer bvh(scene, camera, s);
        Image image(camera.width, camera.height);
        Counters cb, cv;
        brute.render(image, cb);
        bvh.render(image, cv);
        std::vector<double> tb, tv;
        for (int r = 0; r < rounds; ++r) {
            Counters c;
            Stopwatch w1;
            brute.render(image, c);
            tb.push_back(w1.elapsed_ms());
            Stopwatch w2;
            bvh.render(image, c);
            tv.push_back(w2.elapsed_ms());
            progress.advance();
        }
        progress.clear();  // the row starts on a clean line
        out << cell(std::to_string(count_of<Sphere>(scene)), 9)
            << cell(Report::grouped(cb.intersection_tests), 14)
            << cell(Report::grouped(cv.intersection_tests), 12) << "   ~" << fixed(median(tb), 2)
            << " ms, ~" << fixed(median(tv), 2) << " ms, ~" << fixed(median(tb) / median(tv), 2) << "\n";
    }
}

}  // namespace raystep::experiments
