// bench: every chapter-08 scene rendered by chapter 07's renderer, 08_fast at 1 and 2 threads,
// and Embree 3 (rtcIntersect1 and rtcIntersect16, rtcOccluded for shadows) at 1 and 2 threads,
// with the same shading; then the primary rays' closest hits alone ("hits only": no shading,
// no pixels) for 08_fast and both Embree modes, so the kernels compare apart from shading.
// The glass scene (spheres, glass and a floor plane) has chapter 10's renderer for its scalar
// row and no Embree rows: the bench's Embree renderer draws opaque spheres only. Protocol: one
// warm-up frame each, then --rounds rounds in which every renderer draws one frame in turn
// (interleaved, so a slow spell on this shared machine hits them all); threads pinned to CPUs.
// Prints median and best time, fps, Mrays/s, ns per ray-sphere pair, the ratio to Embree at
// the same thread count, the share of the FLOP limit and the peak memory; --json PATH writes
// the same. docs/performance.md holds its latest table.
#include <algorithm>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "chapters/07_reflections/reflections.hpp"
#include "chapters/08_fast/bench/embree_renderer.hpp"
#include "chapters/08_fast/bench/table_text.hpp"
#include "chapters/08_fast/bench/machine.hpp"
#include "chapters/08_fast/renderer.hpp"
#include "chapters/08_fast/scenes.hpp"
#include "chapters/10_refraction/render.hpp"
#include "common/shell/atomic_file.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/program.hpp"
#include "common/shell/progress.hpp"
#include "common/shell/report.hpp"
#include "common/shell/timing.hpp"

using namespace raystep;
using namespace raystep::bench;

namespace {

struct Entry {
    std::string name;
    std::string family;  // "scalar", "fast", "embree1", "embree16"; "-hits" after: hits only
    int threads;
    std::function<void(Image&, Counters&)> render;
    double setup_mb = 0.0;  // resident memory the renderer added when built
    std::vector<double> times;
    Counters counters;
    std::size_t differs = 0;  // pixels that differ from 08_fast's image
    int worst = 0;
};

int run(int argc, char** argv)
{
    CommandLine cli("bench",
                    "Times chapter 07's renderer, 08_fast and Embree 3 on the chapter-08 scenes.");
    Options options;
    std::string scenes = "bench,random50,random500,random5000,glass";
    int rounds = 7;
    int scalar_limit = 600;
    bool quick = false;
    cli.add_string("--scenes", &scenes, "LIST", "comma-separated scenes (default: bench, the three random ones and glass)");
    cli.add_int("--rounds", &rounds, 1, 1000, "timed rounds after the warm-up (default 7)");
    cli.add_int("--scalar-limit", &scalar_limit, 0, 1000000,
                "skip chapter 07's renderer above this many spheres (default 600)");
    cli.add_switch("--quick", &quick, "one round, no warm-up (a smoke run, e.g. in CI)");
    if (!cli.parse(argc, argv, options)) return 0;
    if (quick) rounds = 1;
    const std::vector<std::string> scene_list = split(scenes);
    for (const std::string& s : scene_list)
        if (std::find(scene_names().begin(), scene_names().end(), s) == scene_names().end())
            throw UsageError("--scenes: unknown scene '" + s + "'");

    const Camera camera{.width = options.width, .height = options.height};
    const int cores = fast::Renderer::default_threads();
    const int max_threads = std::min(2, cores);

    const double peak1 = quick ? 0.0 : measured_peak_gflops(1);
    const double peak2 = quick ? 0.0 : measured_peak_gflops(max_threads);
    const double nominal1 = nominal_peak_gflops(1);
    // The limit is the hardware's: threads x the one-thread peak (the two-thread measurement
    // is printed too, but another program on the second core lowers it).
    auto peak = [&](int threads) { return peak1 > 0.0 ? threads * peak1 : nominal_peak_gflops(threads); };

    std::ostringstream json;
    json << "{\n  \"program\": \"bench\",\n  \"width\": " << camera.width
         << ",\n  \"height\": " << camera.height << ",\n  \"rounds\": " << rounds
         << ",\n  \"flops_per_test\": " << kFlopsPerTest << ",\n  \"cpu_mhz\": " << cpu_mhz()
         << ",\n  \"peak_gflops_nominal_1_thread\": " << nominal1
         << ",\n  \"peak_gflops_measured_1_thread\": " << peak1
         << ",\n  \"peak_gflops_measured_2_threads\": " << peak2 << ",\n  \"scenes\": [";

    std::cout << "bench: " << camera.width << "x" << camera.height << ", " << rounds
              << " interleaved rounds after a warm-up, threads pinned\n";
    std::cout << "FLOP limit: " << kFlopsPerTest
              << " FLOPs per ray-sphere pair (brute force), at a peak of ~ " << fixed(peak(1), 1)
              << " GFLOP/s a thread ("
              << (peak1 > 0.0 ? "measured with FMA chains; " + std::to_string(max_threads) +
                                    " threads measured together: ~ " + fixed(peak2, 1)
                              : std::string(quick ? "nominal: not measured in a quick run"
                                                  : "nominal: no FMA registers to measure with"))
              << ")"
              << "; nominal ~ "
              << fixed(nominal1, 1) << " GFLOP/s per thread at ~ " << fixed(cpu_mhz(), 0)
              << " MHz\n";

    bool first_scene = true;
    for (const std::string& name : scene_list) {
        const Scene scene = scene_by_name(name);
        validate(scene);
        std::vector<std::unique_ptr<Entry>> entries;
        double before = resident_mb();
        auto add = [&](std::string label, std::string family, int threads,
                       std::function<void(Image&, Counters&)> fn) {
            auto e = std::make_unique<Entry>();
            e->name = std::move(label);
            e->family = std::move(family);
            e->threads = threads;
            e->render = std::move(fn);
            const double now = resident_mb();
            e->setup_mb = now - before;
            before = now;
            entries.push_back(std::move(e));
        };

        const DirectionTable table(camera);
        const int depth = max_depth_for(name);
        const bool glass = has_transparent_objects(scene);
        const TraceSettings limits = trace_settings_for(scene, depth);
        const GlassSettings glass_limits = glass_settings_for(scene, depth);
        if (glass)
            add("chapter 10 (scalar, recursive)", "scalar", 1, [&](Image& im, Counters& c) {
                c += render_glass(scene, camera, table, glass_limits, 1, im, [] {}).counters;
            });
        else if (static_cast<int>(scene.spheres.size()) <= scalar_limit)
            add("chapter 07 (scalar, recursive)", "scalar", 1, [&](Image& im, Counters& c) {
                render_frame(scene, camera, table, limits, im, c);
            });
        std::vector<std::unique_ptr<fast::Renderer>> fast_renderers;
        for (int t = 1; t <= max_threads; ++t) {
            fast::Settings s;
            s.max_depth = depth;
            s.threads = t;
            s.pin = true;
            fast_renderers.push_back(std::make_unique<fast::Renderer>(scene, camera, s));
        }
        auto fast_at = [&](int t) { return fast_renderers[static_cast<std::size_t>(t - 1)].get(); };
        for (int t = 1; t <= max_threads; ++t)
            add("08_fast (" + describe(fast_at(t)->kernel()) + ")", "fast", t,
                [r = fast_at(t)](Image& im, Counters& c) { r->render(im, c); });
        const auto embree = glass ? nullptr : std::make_unique<EmbreeRenderer>(scene, camera, depth);
        for (int t = 1; embree && t <= max_threads; ++t)
            add("Embree rtcIntersect1", "embree1", t,
                [&, t](Image& im, Counters& c) { embree->render1(im, c, t, true); });
        for (int t = 1; embree && t <= max_threads; ++t)
            add("Embree rtcIntersect16", "embree16", t,
                [&, t](Image& im, Counters& c) { embree->render16(im, c, t, true); });
        for (int t = 1; t <= max_threads; ++t)
            add("hits only: 08_fast", "fast-hits", t, [r = fast_at(t)](Image&, Counters& c) { r->render_hits(c); });
        for (int t = 1; embree && t <= max_threads; ++t)
            add("hits only: Embree rtcIntersect1", "embree1-hits", t,
                [&, t](Image&, Counters& c) { embree->primary_hits(c, t, true, false); });
        for (int t = 1; embree && t <= max_threads; ++t)
            add("hits only: Embree rtcIntersect16", "embree16-hits", t,
                [&, t](Image&, Counters& c) { embree->primary_hits(c, t, true, true); });
        // Refraction rays are chapter 10's count, not a Counters field: one frame's, untimed.
        std::uint64_t refraction_rays = 0;
        if (glass) {
            Image im(camera.width, camera.height);
            Counters c;
            fast::GlassTally g;
            fast_at(1)->render(im, c, g);
            refraction_rays = g.refraction_rays;
        }

        Progress progress("bench: scene " + name, "frame",
                          entries.size() * static_cast<std::uint64_t>(rounds + (quick ? 0 : 1)), options.quiet);
        std::vector<Image> images(entries.size(), Image(camera.width, camera.height));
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
                entries[i]->times.push_back(watch.elapsed_ms());
                entries[i]->counters = c;
                progress.advance();
            }
        progress.clear();

        // Which image is the fast renderer's (1 thread), to compare the others with.
        std::size_t fast_index = 0;
        for (std::size_t i = 0; i < entries.size(); ++i)
            if (entries[i]->family == "fast") {
                fast_index = i;
                break;
            }
        for (std::size_t i = 0; i < entries.size(); ++i) {
            const auto& a = images[fast_index].bytes();
            const auto& b = images[i].bytes();
            for (std::size_t p = 0; p < a.size(); p += 3) {
                int w = 0;
                for (int k = 0; k < 3; ++k) w = std::max(w, std::abs(int(a[p + k]) - int(b[p + k])));
                entries[i]->differs += w > 0 ? 1 : 0;
                entries[i]->worst = std::max(entries[i]->worst, w);
            }
        }
        auto median_of = [&](const std::string& family, int threads) {
            for (const auto& e : entries)
                if (e->family == family && e->threads == threads) return median(e->times);
            return 0.0;
        };

        const Counters& fc = entries[fast_index]->counters;
        const double rays =
            static_cast<double>(fc.primary_rays + fc.shadow_rays + fc.reflection_rays + refraction_rays);
        const double pairs = rays * static_cast<double>(scene.spheres.size());
        std::cout << "\nscene " << name << ": " << scene.spheres.size() << " spheres, "
                  << scene.lights.size() << " lights, " << Report::grouped(static_cast<std::uint64_t>(rays))
                  << " rays a frame (" << Report::grouped(fc.primary_rays) << " primary, "
                  << Report::grouped(fc.shadow_rays) << " shadow, "
                  << Report::grouped(fc.reflection_rays) << " reflection"
                  << (glass ? ", " + Report::grouped(refraction_rays) + " refraction" : std::string()) << ")\n";
        std::cout << "  " << pad("renderer", 52, true) << pad("thr", 4) << pad("median ms", 11)
                  << pad("best ms", 10) << pad("fps", 9) << pad("Mrays/s", 10)
                  << pad("ns/pair", 10) << pad("x rtc1", 9) << pad("x rtc16", 9)
                  << pad("FLOP lim", 10) << pad("px != fast", 12) << "\n";
        if (!first_scene) json << ",";
        first_scene = false;
        json << "\n    {\"scene\": \"" << name << "\", \"spheres\": " << scene.spheres.size()
             << ", \"rays\": " << static_cast<std::uint64_t>(rays) << ", \"renderers\": [";
        // No Embree rows (the glass scene): no ratio to them, null in the JSON.
        auto ratio = [&](double x) { return embree ? fixed(x, 6) : std::string("null"); };
        auto versus = [&](double x) { return embree ? approx(x, 2) : std::string("-"); };
        for (std::size_t i = 0; i < entries.size(); ++i) {
            const Entry& e = *entries[i];
            const double med = median(e.times);
            const double best = *std::min_element(e.times.begin(), e.times.end());
            const double fps = 1000.0 / med;
            // Hits-only rows trace the primary rays alone, and compare with hits-only rows.
            const bool hits_only = e.family.size() > 5 && e.family.substr(e.family.size() - 5) == "-hits";
            const std::string suffix = hits_only ? "-hits" : "";
            const double mrays = (hits_only ? static_cast<double>(fc.primary_rays) : rays) / (med * 1e3);
            const double row_pairs = hits_only ? static_cast<double>(fc.primary_rays * scene.spheres.size()) : pairs;
            const double ns_pair = med * 1e6 / row_pairs;
            const double x1 = median_of("embree1" + suffix, e.threads) / med;
            const double x16 = median_of("embree16" + suffix, e.threads) / med;
            const double limit_ms = row_pairs * kFlopsPerTest / (peak(e.threads) * 1e9) * 1e3;
            const double share = limit_ms / med;
            std::cout << "  " << pad(e.name, 52, true) << pad(std::to_string(e.threads), 4)
                      << pad(approx(med, 2), 11) << pad(approx(best, 2), 10)
                      << pad(approx(fps, 1), 9) << pad(approx(mrays, 1), 10)
                      << pad(approx(ns_pair, 3), 10) << pad(versus(x1), 9)
                      << pad(versus(x16), 9) << pad(approx(100.0 * share, 1).append("%"), 10)
                      << pad(hits_only ? "-" : std::to_string(e.differs), 12) << "\n";
            json << (i ? "," : "") << "\n      {\"renderer\": \"" << e.name << "\", \"family\": \""
                 << e.family << "\", \"threads\": " << e.threads << ", \"median_ms\": " << med
                 << ", \"min_ms\": " << best << ", \"fps\": " << fps << ", \"mrays_per_s\": " << mrays
                 << ", \"ns_per_pair\": " << ns_pair << ", \"ratio_to_rtcIntersect1\": " << ratio(x1)
                 << ", \"ratio_to_rtcIntersect16\": " << ratio(x16) << ", \"flop_limit_ms\": " << limit_ms
                 << ", \"flop_limit_share\": " << share << ", \"setup_mb\": " << e.setup_mb
                 << ", \"pixels_differing_from_fast\": " << e.differs
                 << ", \"largest_difference\": " << e.worst << ", \"times_ms\": [";
            for (std::size_t k = 0; k < e.times.size(); ++k) json << (k ? ", " : "") << e.times[k];
            json << "]}";
        }
        json << "\n    ]}";
        std::cout << "  FLOP limit (brute force, " << max_threads << " threads): ~ "
                  << fixed(pairs * kFlopsPerTest / (peak(max_threads) * 1e9) * 1e3, 3)
                  << " ms a frame; memory added by building: ";
        for (std::size_t i = 0; i < entries.size(); ++i)
            std::cout << (i ? ", " : "") << entries[i]->family << "/" << entries[i]->threads << "t ~ "
                      << fixed(entries[i]->setup_mb, 1) << " MB";
        std::cout << "\n";
    }
    const double peak_mb = peak_rss_mb();
    std::cout << "\npeak resident memory of the whole run: ~ " << fixed(peak_mb, 1) << " MB\n";
    json << "\n  ],\n  \"peak_rss_mb\": " << peak_mb << "\n}\n";
    if (!options.json.empty()) write_file_atomically(options.json, json.str());
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program("bench", [&] { return run(argc, argv); });
}
