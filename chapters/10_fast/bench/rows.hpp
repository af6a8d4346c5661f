// The rows of one scene's bench table: every renderer built for the scene (chapter 07's or 09's,
// 10_fast at each thread count, Embree 3 in both modes, POV-Ray 3.7, and the hits-only rows),
// then timed in interleaved rounds and each image of ours compared with 10_fast's (and, on the
// glass scene, Embree's with chapter 09's). bench.cpp prints them.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "chapters/07_reflections/reflections.hpp"
#include "chapters/09_refraction/render.hpp"
#include "chapters/10_fast/bench/embree_glass_block.hpp"
#include "chapters/10_fast/bench/embree_renderer.hpp"
#include "chapters/10_fast/bench/machine.hpp"
#include "chapters/10_fast/bench/povray_rows.hpp"
#include "chapters/10_fast/experiments_lab.hpp"
#include "chapters/10_fast/renderer.hpp"
#include "chapters/10_fast/scenes.hpp"
#include "common/image/compare.hpp"
#include "common/shell/progress.hpp"
#include "common/shell/report.hpp"

namespace raystep::bench {

struct Entry {
    std::string name;
    std::string family;  // "scalar", "fast", "embree1", "embree16", "povray"; "-hits" after: hits only
    int threads;
    std::function<void(Image&, Counters&)> render;
    // Set for a renderer that times itself (POV-Ray): the time of the frame just drawn as it
    // measured it, in ms, taken instead of the wall clock around `render`.
    std::function<double()> own_ms;
    double setup_mb = 0.0;  // resident memory the renderer added when built
    std::vector<double> times;
    Counters counters;
    PixelDifferences against_fast;  // its image against 10_fast's
    PixelDifferences against_scalar;  // the glass scene's Embree rows: against chapter 09's

    // Hits-only rows trace the primary rays alone, and compare with hits-only rows.
    bool hits_only() const { return family.size() > 5 && family.substr(family.size() - 5) == "-hits"; }
    // POV-Ray draws its picture into its own file: it is not compared with 10_fast's.
    bool compared() const { return !hits_only() && family != "povray"; }
};

// One scene's rows and everything they draw with. The rows' functions point into it, so it is
// built in place and never moved.
struct SceneBench {
    double start_mb;  // resident memory before the scene: the first row counts the table too
    std::string name;
    Scene scene;
    Camera camera;
    int depth;
    bool glass;
    DirectionTable table;
    TraceSettings limits;
    GlassSettings glass_limits;
    std::vector<std::unique_ptr<fast::Renderer>> fast;  // fast[t - 1] draws with t threads
    std::unique_ptr<EmbreeRenderer> embree;              // the opaque scenes'
    std::unique_ptr<EmbreeGlassRenderer> embree_glass;   // the glass scene's
    std::vector<std::unique_ptr<Entry>> entries;
    std::uint64_t refraction_rays = 0;  // chapter 09's count, not a Counters field
    std::size_t fast_index = 0;         // the first 10_fast row: the image the others are compared with
    PovRayScene povray;                 // POV-Ray's file and runs; none when it is not installed

    SceneBench(const std::string& scene_name, const Camera& cam)
        : start_mb(resident_mb()), name(scene_name), scene(scene_by_name(scene_name)), camera(cam), depth(max_depth_for(scene_name)),
          glass(has_transparent_objects(scene)), table(cam), limits(trace_settings_for(scene, depth)),
          glass_limits(glass_settings_for(scene, depth))
    {
        validate(scene);
    }
    SceneBench(const SceneBench&) = delete;
    SceneBench& operator=(const SceneBench&) = delete;

    const Counters& fast_counters() const { return entries[fast_index]->counters; }
    double rays() const
    {
        const Counters& c = fast_counters();
        return static_cast<double>(c.primary_rays + c.shadow_rays + c.reflection_rays + refraction_rays);
    }
    double median_of(const std::string& family, int threads) const
    {
        for (const auto& e : entries)
            if (e->family == family && e->threads == threads) return median(e->times);
        return 0.0;
    }
    const Entry* entry(const std::string& family, int threads) const
    {
        for (const auto& e : entries)
            if (e->family == family && e->threads == threads) return e.get();
        return nullptr;
    }
};

// The renderers and the rows of one scene, in the table's order, each row with the memory its
// renderer added when built. POV-Ray's rows when `povray` is installed.
void build_rows(SceneBench& b, int max_threads, int scalar_limit, PovRay& povray)
{
    double before = b.start_mb;
    auto add = [&](std::string label, std::string family, int threads, std::function<void(Image&, Counters&)> fn) {
        auto e = std::make_unique<Entry>();
        e->name = std::move(label);
        e->family = std::move(family);
        e->threads = threads;
        e->render = std::move(fn);
        const double now = resident_mb();
        e->setup_mb = now - before;
        before = now;
        b.entries.push_back(std::move(e));
    };
    if (b.glass)
        add("chapter 09 (scalar, recursive)", "scalar", 1, [&b](Image& im, Counters& c) {
            c += render_glass(b.scene, b.camera, b.table, b.glass_limits, 1, im, [] {});
        });
    else if (count_of<Sphere>(b.scene) <= scalar_limit)
        add("chapter 07 (scalar, recursive)", "scalar", 1,
            [&b](Image& im, Counters& c) { render_frame(b.scene, b.camera, b.table, b.limits, im, c); });
    for (int t = 1; t <= max_threads; ++t) {
        fast::Settings s;
        s.max_depth = b.depth;
        s.threads = t;
        s.pin = true;
        b.fast.push_back(std::make_unique<fast::Renderer>(b.scene, b.camera, s));
    }
    b.fast_index = b.entries.size();
    for (int t = 1; t <= max_threads; ++t) {
        const fast::Renderer* r = b.fast[static_cast<std::size_t>(t - 1)].get();
        add("10_fast (" + describe(r->kernel()) + ")", "fast", t, [r](Image& im, Counters& c) { r->render(im, c); });
    }
    if (b.glass) {
        b.embree_glass = std::make_unique<EmbreeGlassRenderer>(b.scene, b.camera, b.depth);
        const EmbreeGlassRenderer* r = b.embree_glass.get();
        for (int t = 1; t <= max_threads; ++t)
            add("Embree rtcIntersect1 (chapter 09's shading)", "embree1", t,
                [r, t](Image& im, Counters& c) { r->render1(im, c, t, true); });
        for (int t = 1; t <= max_threads; ++t)
            add("Embree rtcIntersect16, regrouped", "embree16", t,
                [r, t](Image& im, Counters& c) { r->render16(im, c, t, true); });
    } else {
        b.embree = std::make_unique<EmbreeRenderer>(b.scene, b.camera, b.depth);
    }
    EmbreeRenderer* embree = b.embree.get();
    for (int t = 1; embree && t <= max_threads; ++t)
        add("Embree rtcIntersect1", "embree1", t, [embree, t](Image& im, Counters& c) { embree->render1(im, c, t, true); });
    for (int t = 1; embree && t <= max_threads; ++t)
        add("Embree rtcIntersect16", "embree16", t,
            [embree, t](Image& im, Counters& c) { embree->render16(im, c, t, true); });
    if (povray.installed())
        b.povray = export_for_povray(povray.folder(), b.name, b.scene, b.camera, b.glass, b.depth,
                                     b.limits.min_weight, max_threads);
    for (int t = 1; povray.installed() && t <= max_threads; ++t) {
        PovRayRun* run = &b.povray.last[static_cast<std::size_t>(t - 1)];
        add("POV-Ray 3.7 (its trace time)", "povray", t, [&b, &povray, run, t](Image&, Counters&) {
            try {
                *run = run_povray(povray.program(), povray.folder(), b.povray.file, b.name + ".png", b.camera.width,
                                  b.camera.height, t);
            } catch (const IoError& e) {  // the folder goes as the error ends the run
                throw IoError(std::string(e.what()) + " (the folder is removed as the bench stops)");
            }
        });
        b.entries.back()->own_ms = [run] { return 1000.0 * run->trace_seconds; };
    }
    for (int t = 1; t <= max_threads; ++t) {
        const fast::Renderer* r = b.fast[static_cast<std::size_t>(t - 1)].get();
        add("hits only: 10_fast", "fast-hits", t, [r](Image&, Counters& c) { r->render_hits(c); });
    }
    for (int t = 1; embree && t <= max_threads; ++t)
        add("hits only: Embree rtcIntersect1", "embree1-hits", t,
            [embree, t](Image&, Counters& c) { embree->primary_hits(c, t, true, false); });
    for (int t = 1; embree && t <= max_threads; ++t)
        add("hits only: Embree rtcIntersect16", "embree16-hits", t,
            [embree, t](Image&, Counters& c) { embree->primary_hits(c, t, true, true); });
    if (b.glass) {  // one frame's refraction rays, untimed
        Image im(b.camera.width, b.camera.height);
        Counters c;
        b.fast[0]->render(im, c);
        b.refraction_rays = c.refraction_rays_total();
    }
}

// A warm-up frame per row (not in a quick run), then `rounds` rounds in which every row draws
// one frame in turn; then the last image of each of our rows compared with 10_fast's.
void time_rows(SceneBench& b, int rounds, bool quick, bool quiet)
{
    auto& entries = b.entries;
    Progress progress("bench: scene " + b.name, "frame",
                      entries.size() * static_cast<std::uint64_t>(rounds + (quick ? 0 : 1)), quiet);
    std::vector<Image> images(entries.size(), Image(b.camera.width, b.camera.height));
    if (!quick)
        for (std::size_t i = 0; i < entries.size(); ++i) {
            Counters c;
            entries[i]->render(images[i], c);
            progress.advance();
        }
    for (int round = 0; round < rounds; ++round)
        for (std::size_t i = 0; i < entries.size(); ++i) {
            Counters c;
            Stopwatch watch;
            entries[i]->render(images[i], c);
            const double wall_ms = watch.elapsed_ms();
            entries[i]->times.push_back(entries[i]->own_ms ? entries[i]->own_ms() : wall_ms);
            entries[i]->counters = c;
            progress.advance();
        }
    progress.clear();
    for (std::size_t i = 0; i < entries.size(); ++i)
        if (entries[i]->compared()) entries[i]->against_fast = compare_pixels(images[b.fast_index], images[i]);
    // The glass scene's Embree rows are chapter 09's shading with other searches: their images
    // are held against chapter 09's too (its row is the first).
    const bool scalar_first = !entries.empty() && entries[0]->family == "scalar";
    for (std::size_t i = 0; b.glass && scalar_first && i < entries.size(); ++i)
        if (entries[i]->family == "embree1" || entries[i]->family == "embree16")
            entries[i]->against_scalar = compare_pixels(images[0], images[i]);
}

}  // namespace raystep::bench
