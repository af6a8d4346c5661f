// bench: every chapter-10 scene rendered by chapter 07's renderer, 10_fast at 1 and 2 threads,
// and Embree 3 (rtcIntersect1 and rtcIntersect16, rtcOccluded for shadows) at 1 and 2 threads,
// with the same shading; POV-Ray 3.7 on the same scene at 1 and 2 threads, timed by its own
// trace time (bench/povray_rows.hpp; left out when povray is not installed); then the primary
// rays' closest hits alone ("hits only": no shading, no pixels) for 10_fast and both Embree
// modes, so the kernels compare apart from shading.
// The glass scene (spheres, glass and a floor plane) has chapter 09's renderer for its scalar
// row and Embree rows with chapter 09's shading (bench/embree_glass.hpp: rtcIntersect1
// recursive, rtcIntersect16 on each depth's rays regrouped), their images and ray counts
// checked against chapter 09's on a line under the table; no hits-only Embree rows. Protocol: one
// warm-up frame each, then --rounds rounds in which every renderer draws one frame in turn
// (interleaved, so a slow spell on this shared machine hits them all); our threads pinned to
// CPUs (POV-Ray's are its own).
// Prints median and best time, fps, Mrays/s, ns per ray-sphere pair, the ratio to Embree at
// the same thread count, the share of the FLOP limit and the peak memory; --json PATH writes
// the same. docs/performance.md holds its latest table.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "chapters/10_fast/bench/machine.hpp"
#include "chapters/10_fast/bench/glass_check.hpp"
#include "chapters/10_fast/bench/rows.hpp"
#include "chapters/10_fast/bench/table_text.hpp"
#include "chapters/10_fast/memory.hpp"
#include "common/shell/atomic_file.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/program.hpp"
#include "common/shell/report.hpp"

using namespace raystep;
using namespace raystep::bench;

namespace {

struct BenchOptions {
    Options options;
    std::string scenes = "bench,random50,random500,random5000,glass";
    int rounds = 7;
    int scalar_limit = 600;
    bool quick = false;
};

// The command line into `o`; false when it asked for the help text only.
bool parse(int argc, char** argv, BenchOptions& o)
{
    CommandLine cli("bench",
                    "Times chapter 07's (or 09's) renderer, 10_fast, Embree 3 and POV-Ray 3.7 on chapter 10's scenes.");
    cli.add_string("--scenes", &o.scenes, "LIST", "comma-separated scenes (default: bench, the three random ones and glass)");
    cli.add_int("--rounds", &o.rounds, 1, 1000, "timed rounds after the warm-up (default 7)");
    cli.add_int("--scalar-limit", &o.scalar_limit, 0, 1000000,
                "skip chapter 07's renderer above this many spheres (default 600)");
    cli.add_switch("--quick", &o.quick, "one round, no warm-up (a smoke run, e.g. in CI)");
    if (!cli.parse(argc, argv, o.options)) return false;
    if (o.quick) o.rounds = 1;
    for (const std::string& s : split(o.scenes))
        if (std::find(scene_names().begin(), scene_names().end(), s) == scene_names().end())
            throw UsageError("--scenes: unknown scene '" + s + "'");
    return true;
}

// The machine's peak FLOP rate: measured with FMA chains (not in a quick run), and nominal, at
// the clock measured (not in a quick run either) or else the one /proc/cpuinfo reports.
struct Peaks {
    double measured1 = 0.0, measured_together = 0.0, nominal1 = 0.0;
    double clock_mhz = 0.0;
    bool clock_measured = false;

    // The limit is the hardware's: threads x the one-thread peak (the measurement of all threads
    // together is printed too, but another program on the second core lowers it).
    double at(int threads) const { return measured1 > 0.0 ? threads * measured1 : threads * nominal1; }
};

Peaks measure_peaks(bool quick, int max_threads)
{
    Peaks p;
    p.measured1 = quick ? 0.0 : measured_peak_gflops(1);
    p.measured_together = quick ? 0.0 : measured_peak_gflops(max_threads);
    const double measured_clock = quick ? 0.0 : measured_clock_mhz();
    p.clock_measured = measured_clock > 0.0;
    p.clock_mhz = p.clock_measured ? measured_clock : cpu_mhz();
    p.nominal1 = nominal_peak_gflops(1, p.clock_mhz);
    return p;
}

void print_header(const Camera& camera, const BenchOptions& o, const Peaks& peaks, int max_threads,
                  std::ostringstream& json)
{
    json << "{\n  \"program\": \"bench\",\n  \"width\": " << camera.width
         << ",\n  \"height\": " << camera.height << ",\n  \"rounds\": " << o.rounds
         << ",\n  \"flops_per_test\": " << kFlopsPerTest << ",\n  \"cpu_mhz\": " << cpu_mhz()
         << ",\n  \"clock_mhz_measured\": " << (peaks.clock_measured ? peaks.clock_mhz : 0.0)
         << ",\n  \"peak_gflops_nominal_1_thread\": " << peaks.nominal1
         << ",\n  \"peak_gflops_measured_1_thread\": " << peaks.measured1
         << ",\n  \"peak_gflops_measured_2_threads\": " << peaks.measured_together << ",\n  \"scenes\": [";
    const std::string how = peaks.measured1 > 0.0
                                ? "measured with FMA chains; " + std::to_string(max_threads) +
                                      " threads measured together: ~ " + fixed(peaks.measured_together, 1)
                                : std::string(o.quick ? "nominal: not measured in a quick run"
                                                      : "nominal: no FMA registers to measure with");
    std::cout << "bench: " << camera.width << "x" << camera.height << ", " << o.rounds
              << " interleaved rounds after a warm-up, threads pinned\n";
    std::cout << "FLOP limit: " << kFlopsPerTest << " FLOPs per ray-sphere pair (brute force), at a peak of ~ "
              << fixed(peaks.at(1), 1) << " GFLOP/s a thread (" << how << "); nominal ~ "
              << fixed(peaks.nominal1, 1) << " GFLOP/s per thread at ~ " << fixed(peaks.clock_mhz, 0) << " MHz"
              << (peaks.clock_measured ? " (measured; /proc/cpuinfo says ~ " + fixed(cpu_mhz(), 0) + ")"
                                       : std::string(" (/proc/cpuinfo's)"))
              << "\n";
}

// "~a / b" to `decimals`, or "-" when either time is missing (0: not run, or too short for
// POV-Ray's statistics, which count whole milliseconds).
std::string ratio_text(double a, double b, int decimals)
{
    return a > 0.0 && b > 0.0 ? approx(a / b, decimals) : std::string("-");
}

std::string json_ratio(double a, double b)
{
    return a > 0.0 && b > 0.0 ? fixed(a / b, 6) : std::string("null");
}

// POV-Ray's line under the table: its rays beside ours, and its trace time against chapter
// 07's (or 09's) and 10_fast's at each thread count, from this run. Its object in the JSON.
void print_povray(const SceneBench& b, bool installed, int max_threads, std::ostringstream& json)
{
    if (!installed) {
        std::cout << "  " << pad("POV-Ray 3.7", 52, true) << "povray not installed (skipped)\n";
        json << ",\n     \"povray\": {\"installed\": false}";
        return;
    }
    const PovRayRays& r = b.povray.last[0].rays;
    const Entry* scalar = b.entry("scalar", 1);
    const std::string scalar_name = scalar ? scalar->name.substr(0, scalar->name.find(" (")) : "chapter 07";
    const double scalar_ms = scalar ? median(scalar->times) : 0.0;
    std::cout << "  POV-Ray " << b.povray.version() << ": " << Report::grouped(r.total()) << " rays a frame ("
              << Report::grouped(r.camera()) << " camera, " << Report::grouped(r.shadow) << " shadow, "
              << Report::grouped(r.reflected) << " reflected, " << Report::grouped(r.refracted) << " refracted"
              << (r.transmitted ? ", " + Report::grouped(r.transmitted) + " transmitted" : std::string())
              << "), ours " << Report::grouped(static_cast<std::uint64_t>(b.rays())) << "\n  its trace time is "
              << (scalar ? ratio_text(b.median_of("povray", 1), scalar_ms, 2) + " x " + scalar_name + "'s (1 thread), "
                         : std::string());
    for (int t = 1; t <= max_threads; ++t)
        std::cout << (t > 1 ? ", " : "") << ratio_text(b.median_of("povray", t), b.median_of("fast", t), 1)
                  << " x 10_fast's (" << t << (t == 1 ? " thread)" : " threads)");
    std::cout << (scalar ? "" : " (" + scalar_name + " not run)") << "; CPU time of its last trace:";
    for (int t = 1; t <= max_threads; ++t) {
        const PovRayRun& run = b.povray.last[static_cast<std::size_t>(t - 1)];
        std::cout << (t > 1 ? "," : "") << " ~" << fixed(1000.0 * run.trace_cpu_seconds, 0) << " ms over "
                  << run.trace_threads << (run.trace_threads == 1 ? " thread" : " threads") << " in ~"
                  << fixed(1000.0 * run.trace_seconds, 0) << " ms";
    }
    std::cout << "\n";
    json << ",\n     \"povray\": {\"installed\": true, \"version\": \"" << b.povray.version()
         << "\", \"rays\": " << r.total() << ", \"camera_rays\": " << r.camera() << ", \"shadow_rays\": " << r.shadow
         << ", \"reflected_rays\": " << r.reflected << ", \"refracted_rays\": " << r.refracted
         << ", \"transmitted_rays\": " << r.transmitted << ", \"our_rays\": " << static_cast<std::uint64_t>(b.rays())
         << ", \"time_over_scalar\": " << json_ratio(b.median_of("povray", 1), scalar_ms)
         << ", \"time_over_fast\": [";
    for (int t = 1; t <= max_threads; ++t)
        json << (t > 1 ? ", " : "") << json_ratio(b.median_of("povray", t), b.median_of("fast", t));
    json << "], \"last_trace_cpu_ms\": [";
    for (int t = 1; t <= max_threads; ++t)
        json << (t > 1 ? ", " : "") << 1000.0 * b.povray.last[static_cast<std::size_t>(t - 1)].trace_cpu_seconds;
    json << "]}";
}

// The scene's table on stdout and its object in the JSON.
void print_scene(const SceneBench& b, const Peaks& peaks, int max_threads, bool povray, bool first,
                 std::ostringstream& json)
{
    const Counters& fc = b.fast_counters();
    const double rays = b.rays();
    const double pairs = rays * static_cast<double>(count_of<Sphere>(b.scene));
    std::cout << "\nscene " << b.name << ": " << count_of<Sphere>(b.scene) << " spheres, " << b.scene.lights.size()
              << " lights, " << Report::grouped(static_cast<std::uint64_t>(rays)) << " rays a frame ("
              << Report::grouped(fc.primary_rays) << " primary, " << Report::grouped(fc.shadow_rays) << " shadow, "
              << Report::grouped(fc.reflection_rays) << " reflection"
              << (b.glass ? ", " + Report::grouped(b.refraction_rays) + " refraction" : std::string()) << ")\n";
    std::cout << "  " << pad("renderer", 52, true) << pad("thr", 4) << pad("median ms", 11) << pad("best ms", 10)
              << pad("fps", 9) << pad("Mrays/s", 10) << pad("ns/pair", 10) << pad("x rtc1", 9) << pad("x rtc16", 9)
              << pad("FLOP lim", 10) << pad("px != fast", 12) << "\n";
    json << (first ? "" : ",") << "\n    {\"scene\": \"" << b.name << "\", \"spheres\": " << count_of<Sphere>(b.scene)
         << ", \"rays\": " << static_cast<std::uint64_t>(rays) << ", \"renderers\": [";
    // No Embree row to hold a row against (the glass scene's hits-only rows): x is 0, no
    // ratio, null in the JSON. A time of 0 (POV-Ray's, under a millisecond): no rate, no ratio.
    auto ratio = [](double x) { return x > 0.0 && std::isfinite(x) ? fixed(x, 6) : std::string("null"); };
    auto versus = [](double x) { return x > 0.0 && std::isfinite(x) ? approx(x, 2) : std::string("-"); };
    auto shown = [](double x, int decimals) { return std::isfinite(x) ? approx(x, decimals) : std::string("-"); };
    auto number = [](double x) {
        std::ostringstream text;
        if (std::isfinite(x)) text << x; else text << "null";
        return text.str();
    };
    for (std::size_t i = 0; i < b.entries.size(); ++i) {
        const Entry& e = *b.entries[i];
        const double med = median(e.times);
        const double best = *std::min_element(e.times.begin(), e.times.end());
        const double fps = 1000.0 / med;
        const std::string suffix = e.hits_only() ? "-hits" : "";
        const double primary = static_cast<double>(fc.primary_rays);
        // POV-Ray's rows: the rays it counted itself.
        const double row_rays = e.hits_only()           ? primary
                                : e.family == "povray" ? static_cast<double>(b.povray.last[0].rays.total())
                                                        : rays;
        const double mrays = row_rays / (med * 1e3);
        const double row_pairs = row_rays * static_cast<double>(count_of<Sphere>(b.scene));
        const double ns_pair = med * 1e6 / row_pairs;
        const double x1 = b.median_of("embree1" + suffix, e.threads) / med;
        const double x16 = b.median_of("embree16" + suffix, e.threads) / med;
        const double limit_ms = row_pairs * kFlopsPerTest / (peaks.at(e.threads) * 1e9) * 1e3;
        const double share = limit_ms / med;
        std::cout << "  " << pad(e.name, 52, true) << pad(std::to_string(e.threads), 4) << pad(approx(med, 2), 11)
                  << pad(approx(best, 2), 10) << pad(shown(fps, 1), 9) << pad(shown(mrays, 1), 10)
                  << pad(shown(ns_pair, 3), 10) << pad(versus(x1), 9) << pad(versus(x16), 9)
                  << pad(shown(100.0 * share, 1).append(std::isfinite(share) ? "%" : ""), 10)
                  << pad(e.compared() ? std::to_string(e.against_fast.differing) : "-", 12) << "\n";
        json << (i ? "," : "") << "\n      {\"renderer\": \"" << e.name << "\", \"family\": \"" << e.family
             << "\", \"threads\": " << e.threads << ", \"median_ms\": " << med << ", \"min_ms\": " << best
             << ", \"fps\": " << number(fps) << ", \"mrays_per_s\": " << number(mrays)
             << ", \"ns_per_pair\": " << number(ns_pair) << ", \"ratio_to_rtcIntersect1\": " << ratio(x1)
             << ", \"ratio_to_rtcIntersect16\": " << ratio(x16) << ", \"flop_limit_ms\": " << limit_ms
             << ", \"flop_limit_share\": " << number(share) << ", \"setup_mb\": " << e.setup_mb
             << ", \"pixels_differing_from_fast\": "
             << (e.compared() ? std::to_string(e.against_fast.differing) : std::string("null"))
             << ", \"largest_difference\": "
             << (e.compared() ? std::to_string(e.against_fast.largest) : std::string("null")) << ", \"times_ms\": [";
        for (std::size_t k = 0; k < e.times.size(); ++k) json << (k ? ", " : "") << e.times[k];
        json << "]}";
    }
    json << "\n    ]";
    if (b.glass) print_against_chapter09(b, json);
    print_povray(b, povray, max_threads, json);
    json << "}";
    std::cout << "  FLOP limit (brute force, " << max_threads << " threads): ~ "
              << fixed(pairs * kFlopsPerTest / (peaks.at(max_threads) * 1e9) * 1e3, 3)
              << " ms a frame; memory added by building: ";
    bool listed = false;  // not POV-Ray's: its memory is another process's
    for (const auto& e : b.entries) {
        if (e->family == "povray") continue;
        std::cout << (listed ? ", " : "") << e->family << "/" << e->threads << "t ~ " << fixed(e->setup_mb, 1) << " MB";
        listed = true;
    }
    std::cout << "\n";
}

int run(int argc, char** argv)
{
    BenchOptions o;
    if (!parse(argc, argv, o)) return 0;
    const Camera camera{.width = o.options.width, .height = o.options.height};
    const int max_threads = std::min(2, fast::Renderer::default_threads());
    const Peaks peaks = measure_peaks(o.quick, max_threads);
    std::ostringstream json;
    print_header(camera, o, peaks, max_threads, json);
    bool first = true;
    PovRay povray;  // its temporary folder is removed when the run ends, or an error ends it
    for (const std::string& name : split(o.scenes)) {
        SceneBench b(name, camera);
        build_rows(b, max_threads, o.scalar_limit, povray);
        time_rows(b, o.rounds, o.quick, o.options.quiet);
        print_scene(b, peaks, max_threads, povray.installed(), first, json);
        first = false;
    }
    const double peak_mb = fast::peak_rss_mb();
    std::cout << "\npeak resident memory of the whole run: ~ " << fixed(peak_mb, 1) << " MB\n";
    json << "\n  ],\n  \"peak_rss_mb\": " << peak_mb << "\n}\n";
    if (!o.options.json.empty()) write_file_atomically(o.options.json, json.str());
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program("bench", [&] { return run(argc, argv); });
}
