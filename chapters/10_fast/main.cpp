// Chapter 10: the fast renderer. Spheres, planes, point lights and mirrors, one SIMD register of
// rays at a time (16 with AVX-512, 8 with AVX2) over every core, and glass in regrouped packets,
// with the kernel chosen from the scene and settings; `--renderer scalar` runs chapter 07's
// renderer instead (chapter 09's for glass), `--compare` runs both, `--exact` drops every shortcut.
#include <sys/resource.h>

#include "chapters/09_refraction/render.hpp"
#include "chapters/10_fast/experiments_lab.hpp"
#include "chapters/10_fast/lanes_figure.hpp"
#include "chapters/10_fast/memory.hpp"
#include "chapters/10_fast/renderer.hpp"
#include "chapters/10_fast/scenes.hpp"
#include "common/image/compare.hpp"
#include "common/scene/scene_files.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/program.hpp"
#include "common/shell/publish.hpp"
#include "common/shell/report.hpp"

using namespace raystep;

namespace {

// User + system CPU time of the whole process so far: on a shared machine it counts only the
// time this program ran, unlike the wall clock.
double cpu_ms()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return (static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1e3 +
            static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e3);
}

// The frame by the scalar renderer, one ray at a time on one thread: chapter 09's when the
// scene has glass, else chapter 07's. Returns which it was.
std::string draw_scalar(const Scene& scene, const Camera& camera, int max_depth, Image& image, Counters& counters)
{
    const DirectionTable table(camera);
    if (has_transparent_objects(scene)) {
        counters = render_glass(scene, camera, table, glass_settings_for(scene, max_depth), 1, image, [] {});
        return "chapter 09's renderer, 1 thread";
    }
    counters = Counters{};
    render_frame(scene, camera, table, trace_settings_for(scene, max_depth), image, counters);
    return "chapter 07's renderer, 1 thread";
}

// How many pixels of b differ from a, and by how many levels at most.
// How full the glass path's packets were: the mean over the secondary depths, regrouped and had
// each primary packet kept its own rays; the same depth by depth, from the primary rays down;
// the shadow packets, regrouped by light and had each packet sent its own; and the most memory
// one thread's band held (its queues, its ray tree and its media).
void report_lanes(Report& report, const fast::LaneTally& lanes)
{
    report.number("secondary_occupancy", "lanes live in secondary packets", 100.0 * lanes.occupancy(-1), "%", 3);
    report.number("unregrouped_occupancy", "... had each packet kept its own rays", 100.0 * lanes.occupancy(-1, false),
                  "%", 3);
    std::string regrouped, kept;
    for (std::size_t d = 0; d < lanes.packets.size() && lanes.packets[d] > 0; ++d) {
        const std::string n = std::to_string(d);
        const double live = 100.0 * lanes.occupancy(static_cast<int>(d));
        const double alone = 100.0 * lanes.occupancy(static_cast<int>(d), false);
        if (d > 0) regrouped += ' ', kept += ' ';
        regrouped += Report::format(live, 3);
        kept += Report::format(alone, 3);
        report.json_only("rays_depth_" + n, static_cast<double>(lanes.lanes[d]));
        report.json_only("occupancy_depth_" + n, live);
        report.json_only("unregrouped_occupancy_depth_" + n, alone);
    }
    report.text("occupancy_by_depth", "% lanes live, depth 0, 1, ...", regrouped);
    report.text("unregrouped_by_depth", "... had each packet kept its own rays", kept);
    report.number("shadow_occupancy", "lanes live in shadow packets", 100.0 * lanes.shadow_occupancy(), "%", 3);
    report.number("unregrouped_shadow_occupancy", "... had each packet sent its own", 100.0 * lanes.shadow_occupancy(false),
                  "%", 3);
    report.measured("band_memory_mb", "glass queues and trees, most per thread",
                    static_cast<double>(lanes.peak_bytes) / 1e6, "MB");
}

void report_difference(Report& report, const Image& a, const Image& b)
{
    const PixelDifferences d = compare_pixels(a, b);
    report.count("pixels_differing", "pixels differing from the scalar renderer's", d.differing);
    report.count("largest_difference", "largest difference, sRGB levels", static_cast<std::uint64_t>(d.largest));
}

int run(int argc, char** argv)
{
    CommandLine cli(RAYSTEP_CHAPTER, "Renders spheres with shadows and reflections, " +
                                         std::to_string(simd::kLanes) + " rays at a time on every core.");
    Options options;
    std::string scene_name = "chapter07";
    std::string renderer = "fast";
    std::string accel = "auto";
    int threads = 0;
    bool sqrt_always = false;
    bool no_table = false;
    bool exact = false;
    bool steps = false;
    bool crossover = false;
    bool compare = false;
    cli.add_string("--scene", &scene_name, "NAME",
                   "chapter07 (default: 07_reflections' gallery), bench, random50, random500, random5000, "
                   "glass (09_refraction's gallery with glass spheres)",
                   scene_names());
    cli.add_int("--threads", &threads, 0, 256, "render threads (default 0: every core)");
    cli.add_string("--accel", &accel, "KIND",
                   "auto (default: BVH above " + std::to_string(fast::kBvhCrossover) +
                       " spheres), brute or bvh",
                   {"auto", "brute", "bvh"});
    cli.add_string("--renderer", &renderer, "KIND",
                   "fast (default) or scalar (chapter 07's renderer, chapter 09's for glass, one ray at a time)",
                   {"fast", "scalar"});
    cli.add_switch("--sqrt-always", &sqrt_always, "do not skip the square root when no lane hits");
    cli.add_switch("--no-table", &no_table, "normalize each primary direction instead of the table");
    cli.add_switch("--exact", &exact, "no shortcuts: the scalar renderer's image, bit for bit");
    cli.add_switch("--compare", &compare,
                   "also time the scalar renderer on the same frame (--frames runs) and count the pixels that differ");
    cli.add_switch("--steps", &steps,
                   "time each optimisation step (--frames rounds) and print the table; no image");
    cli.add_switch("--crossover", &crossover,
                   "time brute force against the BVH on random scenes (--frames rounds); no image");
    std::string scene_path, write_path, lanes_figure;
    cli.add_string("--scene-file", &scene_path, "PATH", kSceneFileHelp);
    cli.add_output("--lanes-figure", &lanes_figure,
                   "also write, for a scene with glass, how full the packets were at each depth as an SVG");
    cli.add_output("--write-scene-file", &write_path,
                   "write the scene (--scene NAME or --scene-file) as a scene file to PATH, and nothing else");
    if (!cli.parse(argc, argv, options)) return 0;
    if (cli.given("--scene") && cli.given("--scene-file")) throw UsageError("--scene-file: not with --scene (one scene at a time)");
    if (!write_path.empty()) {
        cli.refuse_in_mode("--write-scene-file", {"--out", "--json", "--steps", "--crossover", "--compare", "--lanes-figure"});
        check_outputs(options, {.image = false});  // the scene file alone, found before the scene is made
    }
    if (compare && renderer == "scalar") throw UsageError("--compare: needs the fast renderer, not --renderer scalar");
    // The scalar renderer is chapter 07's (or 09's) on one thread, with none of the fast one's settings.
    if (renderer == "scalar")
        for (const char* flag : {"--threads", "--accel", "--sqrt-always", "--no-table", "--exact", "--lanes-figure"})
            if (cli.given(flag)) throw UsageError(std::string(flag) + ": not used by --renderer scalar");
    // The timing modes write no files and build their own renderers: refuse what they ignore.
    const std::vector<std::string> render_flags{"--out", "--json", "--quiet", "--threads", "--accel",
                                                "--renderer", "--sqrt-always", "--no-table", "--exact", "--compare",
                                                "--lanes-figure"};
    if (steps) {
        cli.refuse_in_mode("--steps", {"--crossover"});
        cli.refuse_in_mode("--steps", render_flags);
    }
    if (crossover) {
        cli.refuse_in_mode("--crossover", {"--scene", "--scene-file"});
        cli.refuse_in_mode("--crossover", render_flags);
    }

    const std::optional<SceneFile> file = scene_file_if_given(scene_path, RAYSTEP_CHAPTER);
    const Scene scene = file ? file->scene : scene_by_name(scene_name);
    validate(scene);
    // A file's own depth, else chapter 09's for glass and chapter 07's for the rest, as for the scenes named here.
    const int depth = file ? file->max_depth.value_or(has_transparent_objects(scene) ? kMaxDepthLimit : kBenchMaxDepth)
                           : max_depth_for(scene_name);
    if (!write_path.empty()) {
        give(options, write_path, scene_file_text(file ? *file : scene_file_of(scene, scene_name, depth)));
        Report report = start_report(RAYSTEP_CHAPTER, "scene " + scene_name + " as a scene file", options);
        report.text("", "scene file written", write_path);
        publish_report(options, report);
        return 0;
    }
    if (file) scene_name = file->name.empty() ? scene_path : file->name;
    const Camera camera = camera_for(file, options.width, options.height);

    fast::Settings settings = exact ? fast::Settings::exact() : fast::Settings{};
    settings.max_depth = depth;
    settings.threads = threads;
    settings.accel = accel == "bvh" ? fast::Accel::bvh
                                    : (accel == "brute" ? fast::Accel::brute : fast::Accel::automatic);
    settings.skip_sqrt = !sqrt_always;
    settings.direction_table = !no_table;

    if (steps || crossover) {
        std::cout << RAYSTEP_CHAPTER << ": " << (steps ? "steps, scene " + scene_name : std::string("crossover"))
                  << ", " << size_text(camera.width, camera.height) << ", " << fast::lanes_text() << ", "
                  << options.frames << " interleaved rounds after a warm-up\n";
        if (steps) {
            const DirectionTable table(camera);
            std::vector<std::unique_ptr<fast::Renderer>> keep;
            std::vector<experiments::Step> list =
                experiments::make_steps(scene, settings.max_depth, camera, table, keep);
            const std::size_t frames = list.size() * static_cast<std::size_t>(options.frames + 1);
            Progress progress(RAYSTEP_CHAPTER, "timing the steps, frame", frames, options.quiet);
            experiments::time_steps(list, camera.width, camera.height, options.frames, progress);
            progress.clear();
            experiments::print_steps(list, std::cout);
            experiments::print_occupancy(list, camera.width, camera.height, std::cout);
        } else {
            const std::vector<int> counts{4, 8, 16, 24, 32, 48, 64, 96, 128};
            const std::size_t pairs = counts.size() * static_cast<std::size_t>(options.frames);
            Progress progress(RAYSTEP_CHAPTER, "timing brute force against the BVH, frame pair", pairs,
                              options.quiet);
            experiments::crossover(camera, counts, options.frames, progress, std::cout);
        }
        return 0;
    }
    check_outputs(options);

    Image image(camera.width, camera.height);
    Counters counters;
    std::string what;
    Timing timing;
    double cpu_before = 0.0;
    bool glass_kernel = false;
    fast::LaneTally lanes;  // the last frame's, when glass went in packets
    if (renderer == "scalar") {
        cpu_before = cpu_ms();
        timing = time_runs(options.frames, [&] { what = draw_scalar(scene, camera, settings.max_depth, image, counters); });
    } else {
        const fast::Renderer fast_renderer(scene, camera, settings);
        what = describe(fast_renderer.kernel()) + (exact ? ", exact" : "") + ", " + fast::lanes_and_threads_text(threads);
        cpu_before = cpu_ms();
        glass_kernel = fast_renderer.kernel().glass;
        if (!lanes_figure.empty() && !fast_renderer.kernel().glass_packets)
            throw UsageError("--lanes-figure: the scene has no glass, so no ray is regrouped (try --scene glass)");
        timing = time_runs(options.frames, [&] {
            counters = Counters{};
            lanes = {};
            fast_renderer.render(image, counters, &lanes);
        });
    }
    const double cpu_per_frame = (cpu_ms() - cpu_before) / options.frames;
    Image scalar_image(camera.width, camera.height);
    Counters scalar_counters;
    std::string scalar_what;
    const Timing scalar_timing = compare ? time_runs(options.frames, [&] {
        scalar_what = draw_scalar(scene, camera, settings.max_depth, scalar_image, scalar_counters);
    }) : Timing{};

    Report report = start_report(RAYSTEP_CHAPTER,
                                 "scene " + scene_name + ", " + std::to_string(count_of<Sphere>(scene)) +
                                     " spheres, " + std::to_string(scene.lights.size()) + " lights",
                                 options);
    if (file) report.text("scene_file", "scene file", printable(scene_file_line(scene_path, *file)));
    report.text("renderer", "renderer", what);
    counters.add_to(report);
    report_render_time(report, timing);
    const double rays = static_cast<double>(counters.primary_rays + counters.shadow_rays +
                                            counters.reflection_rays);
    report.measured("cpu_ms", "CPU time per frame, all threads", cpu_per_frame, "ms");
    report.measured("fps", "frames per second", 1000.0 / timing.median_ms, "");
    report.measured("mrays_per_s", "rays per second", rays / (timing.median_ms * 1e3), "M");
    report.measured("ns_per_test", "time per ray-sphere test",
                    timing.median_ms * 1e6 / static_cast<double>(counters.intersection_tests), "ns");
    if (glass_kernel) {
        report.count("fresnel_terms", "transparent surfaces shaded (Fresnel terms)", counters.fresnel_terms);
        report.count("refraction_rays", "refraction rays", counters.refraction_rays_total());
        report.count("glass_shadow_lanes", "shadow rays blocked, their light through glass", counters.glass_shadow_lanes);
        if (lanes.packets[0] > 0) report_lanes(report, lanes);
        else report.count("glass_lanes", "glass lanes finished by chapter 09's code", counters.glass_lanes);
    }
    if (compare) {
        report.text("scalar_renderer", "scalar renderer", scalar_what);
        report.measured("scalar_ms", "scalar renderer's time, median", scalar_timing.median_ms, "ms");
        report.measured("speedup", "scalar time / this renderer's", scalar_timing.median_ms / timing.median_ms, "");
        report_difference(report, scalar_image, image);
    }
    report.measured("peak_rss_mb", "peak resident memory", fast::peak_rss_mb(), "MB");
    std::vector<ExtraFile> extras;
    if (!lanes_figure.empty()) extras.push_back({lanes_figure, fast::lanes_figure_svg(lanes)});
    publish(options, image, report, extras);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program(RAYSTEP_CHAPTER, [&] { return run(argc, argv); });
}
