// Chapter 07: reflections. Chrome and coloured spheres on a reflective floor, two lights; or,
// with --scene bench, the benchmark scene of chapter 10; or, with --scene mirrors, two mirrors
// facing each other. Reports how many rays each depth traced; with --trace-pixel X,Y, follows
// that one pixel end to end instead and prints every number on the way, with a figure of it.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "chapters/07_reflections/reflections.hpp"
#include "chapters/07_reflections/scenes.hpp"
#include "chapters/07_reflections/trace_figure.hpp"
#include "chapters/07_reflections/trace_lab.hpp"
#include "common/scene/scene_files.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/program.hpp"
#include "common/shell/publish.hpp"
#include "common/shell/report.hpp"

using namespace raystep;

namespace {

static_assert(kSceneFileMostDepth == kMaxDepthLimit, "a scene file's max_depth is this chapter's --max-depth");

std::string how_many(std::size_t n, const std::string& thing)
{
    return std::to_string(n) + " " + thing + (n == 1 ? "" : "s");
}

// "X,Y" as a pixel of the image.
std::array<int, 2> pixel_named(const std::string& text, const Options& options)
{
    const std::size_t comma = text.find(',');
    try {
        if (comma == std::string::npos) throw UsageError("");
        return {parse_int("--trace-pixel", std::string_view(text).substr(0, comma), 0, options.width - 1),
                parse_int("--trace-pixel", std::string_view(text).substr(comma + 1), 0, options.height - 1)};
    } catch (const UsageError&) {
        throw UsageError("--trace-pixel: expected X,Y inside the " + size_text(options.width, options.height) +
                         " image (0 to " + std::to_string(options.width - 1) + ", 0 to " +
                         std::to_string(options.height - 1) + "), got '" + printable(text) + "'");
    }
}

// The report of --trace-pixel: the pixel's trace instead of the frame's counts, and its figure.
void publish_trace(const Options& options, const Scene& scene, const std::string& scene_name, const Camera& camera,
                   const DirectionTable& table, const TraceSettings& settings, const Image& image,
                   const std::array<int, 2>& at, std::vector<ExtraFile> extras)
{
    const TracedPixel traced = trace_pixel(scene, camera, table, settings, at[0], at[1]);
    Report report = start_report(RAYSTEP_CHAPTER, "scene '" + scene_name + "', one pixel traced, reflections to depth " +
                                                      std::to_string(settings.max_depth), options);
    for (const std::string& line : trace_lines(scene, traced)) report.heading(line);
    extras.push_back({beside_out(options.out, "trace.svg"), trace_svg(scene, camera, traced)});
    publish(options, image, report, extras);
}

int run(int argc, char** argv)
{
    CommandLine cli(RAYSTEP_CHAPTER,
                    "Draws spheres and mirrors with recursive reflection, shadows and Phong "
                    "shading; reports the rays traced at each depth.");
    Options options;
    std::string scene_name = "gallery";
    int max_depth = -1;  // -1: the scene's own (4 for gallery and bench, 16 for mirrors)
    cli.add_string("--scene", &scene_name, "NAME",
                   "gallery (default), bench (the chapter 10 benchmark) or mirrors (two facing mirrors)",
                   {"gallery", "bench", "mirrors"});
    cli.add_int("--max-depth", &max_depth, 0, kMaxDepthLimit,
                "reflection depth limit, 0 to " + std::to_string(kMaxDepthLimit) +
                    " (default 4; 16 for mirrors; a scene file's max_depth)");
    std::string trace_at;  // "X,Y", or empty: no pixel traced
    cli.add_string("--trace-pixel", &trace_at, "X,Y",
                   "follow pixel (X, Y) end to end and print every number on the way, instead of the "
                   "counts; also writes its figure beside --out (NAME-trace.svg)");
    std::string pov_path;  // --export-pov PATH; empty: not asked for
    cli.add_output("--export-pov", &pov_path, kExportPovHelp);
    std::string scene_path;
    cli.add_string("--scene-file", &scene_path, "PATH", kSceneFileHelp);
    if (!cli.parse(argc, argv, options)) return 0;
    if (cli.given("--scene") && cli.given("--scene-file")) throw UsageError("--scene-file: not with --scene (one scene at a time)");
    const bool tracing = !trace_at.empty();
    const std::array<int, 2> traced_at = tracing ? pixel_named(trace_at, options) : std::array<int, 2>{0, 0};
    check_outputs(options, {.beside = tracing ? std::vector<std::string>{"trace.svg"} : std::vector<std::string>{}});

    const std::optional<SceneFile> file = scene_file_if_given(scene_path, RAYSTEP_CHAPTER);
    if (file) scene_name = file->name.empty() ? scene_path : file->name;
    const Scene scene = file                      ? file->scene
                        : scene_name == "bench"   ? bench_scene()
                        : scene_name == "mirrors" ? facing_mirrors_scene(0.9f)
                                                  : gallery_scene();
    validate(scene);
    const int scene_depth = file                      ? file->max_depth.value_or(4)
                            : scene_name == "bench"   ? kBenchMaxDepth
                            : scene_name == "mirrors" ? kMaxDepthLimit
                                                      : 4;
    const TraceSettings settings = trace_settings_for(scene, max_depth >= 0 ? max_depth : scene_depth);
    const Camera camera = camera_for(file, options.width, options.height);
    const DirectionTable table(camera);

    Image image(camera.width, camera.height);
    Counters counters;
    const Timing timing = time_runs(options.frames, [&] {
        counters = Counters{};
        render_frame(scene, camera, table, settings, image, counters);
    });
    std::vector<ExtraFile> extras;
    if (!pov_path.empty())
        extras.push_back({pov_path, povray_scene(scene, camera,
                                                 {RAYSTEP_CHAPTER ": scene '" + scene_name + "', reflections to depth " +
                                                      std::to_string(settings.max_depth),
                                                  PovLighting::shadowed, true, false, settings.max_depth,
                                                  settings.min_weight})});
    if (tracing) {
        publish_trace(options, scene, scene_name, camera, table, settings, image, traced_at, extras);
        return 0;
    }
    // What the weight cut-off saved: the same frame with every path traced to the depth limit.
    TraceSettings uncut = settings;
    uncut.min_weight = 0.0f;
    Image uncut_image(camera.width, camera.height);
    Counters uncut_counters;
    render_frame(scene, camera, table, uncut, uncut_image, uncut_counters);

    Report report = start_report(
        RAYSTEP_CHAPTER,
        "scene '" + scene_name + "': " + how_many(count_of<Sphere>(scene), "sphere") + ", " +
            how_many(count_of<Plane>(scene), "plane") + ", " +
            how_many(scene.lights.size(), "light") + ", reflections to depth " +
            std::to_string(settings.max_depth),
        options);
    if (file) report.text("scene_file", "scene file", printable(scene_file_line(scene_path, *file)));
    counters.add_to(report);
    report_render_time(report, timing);
    report.measured("fps", "frames per second (1 thread)", 1000.0 / timing.median_ms, "");
    report.number("brightest_light", "brightest light a ray can bring back", brightest_light(scene), "", 3);
    report.number("min_weight", "weight cut-off", settings.min_weight, "", 3);
    report.count("reflection_rays_uncut", "reflection rays with no cut-off", uncut_counters.reflection_rays);
    report.heading("rays traced at each depth (0: primary)");
    for (int d = 0; d <= settings.max_depth; ++d)
        report.count("rays_depth_" + std::to_string(d), "depth " + std::to_string(d),
                     counters.per_depth[static_cast<std::size_t>(d)]);
    publish(options, image, report, extras);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program(RAYSTEP_CHAPTER, [&] { return run(argc, argv); });
}
