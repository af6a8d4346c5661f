// Chapter 11: live. Chapter 10's renderer in a window, with a camera the keys and the mouse
// fly, the frame rate on screen, and a still view that refines itself (--window); without
// --window, the same frames drawn headless along a scripted path: the benchmark.
#include <iostream>

#include "chapters/10_fast/scenes.hpp"
#include "chapters/11_live/app/file_scene.hpp"
#include "chapters/11_live/app/headless.hpp"
#include "chapters/11_live/app/screenshots.hpp"
#include "chapters/11_live/app/window.hpp"
#include "chapters/11_live/live_lab.hpp"
#include "common/scene/scene_files.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/program.hpp"
#include "common/shell/publish.hpp"

using namespace raystep;

namespace {

struct Choices {
    std::string scene = "chapter07";
    std::string scene_file;  // --scene-file's path, or ""
    std::optional<live::FileScene> file;  // what it holds
    std::string path = "still";
    std::string events;  // the script's path
    std::vector<live::ScriptEvent> script;
    std::string shots = ".";
    int threads = 0;
    int passes = 64;
    bool window = false;
    bool lab = false;
};

// The settings of the built-in scenes, with the window's keys 1-6.
fast::Settings settings_for(const Choices& c)
{
    fast::Settings s;
    s.max_depth = kBenchMaxDepth;
    s.threads = c.threads;
    return s;
}

// The settings of the scene drawn first: a scene file's own depth, or the built-ins'.
fast::Settings first_settings(const Choices& c)
{
    return c.file ? live::settings_for_file(settings_for(c), *c.file) : settings_for(c);
}

// The scene's name in the reports: the built-in's, or the file's (its own name, else its path).
std::string scene_label(const Choices& c) { return c.file ? printable(c.file->name) : c.scene; }

void add_scene_file(Report& report, const Choices& c)
{
    if (c.file) report.text("scene_file", "scene file", printable(c.file->line));
}

int scene_index(const std::string& name)
{
    const std::vector<std::string>& names = scene_names();
    return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

// Counts that depend on when the frames came, printed with "~" as the times are (the JSON
// keeps the number).
struct TimedCounts {
    Report& report;
    void count(const std::string& key, const std::string& label, std::uint64_t value) const
    {
        report.text("", label, "~ " + Report::grouped(value));
        report.json_only(key, static_cast<double>(value));
    }
};

// The frames, their times and the rates that follow; `counts` takes the frame count: the
// report itself, or TimedCounts.
template <typename Counts>
void add_rates(Report& report, Counts& counts, const Timing& timing, std::uint64_t rays_per_frame)
{
    counts.count("frames", "frames rendered", static_cast<std::uint64_t>(timing.runs));
    report.measured("median_ms", "render time, median", timing.median_ms, "ms");
    report.measured("min_ms", "render time, best", timing.min_ms, "ms");
    report.measured("fps", "frames per second, median", 1000.0 / timing.median_ms, "");
    report.measured("best_fps", "frames per second, best", 1000.0 / timing.min_ms, "");
    report.measured("mrays_per_s", "rays per second", static_cast<double>(rays_per_frame) / (timing.median_ms * 1e3), "M");
}

int run_headless(const Options& options, const Choices& c, const Scene& scene)
{
    live::Flight flight;
    flight.path = c.path;
    flight.passes = c.passes;
    flight.events = c.script;
    if (c.file) flight.start = c.file->camera;
    Image image(options.width, options.height);
    Progress progress(RAYSTEP_CHAPTER, "flying the " + c.path + " path, frame",
                      static_cast<std::uint64_t>(options.frames), options.quiet);
    const live::FlightResult r = live::fly(scene, flight, options.frames, first_settings(c), image, progress);
    progress.clear();

    Report report = start_report(RAYSTEP_CHAPTER,
                                 "scene " + scene_label(c) + ", " + std::to_string(count_of<Sphere>(scene)) +
                                     " spheres, path " + c.path + (c.events.empty() ? "" : " with events"),
                                 options);
    add_scene_file(report, c);
    report.text("renderer", "renderer", "chapter 10's, " + fast::lanes_and_threads_text(c.threads));
    r.last.add_to(report);
    const Timing timing = r.live.timing();
    add_rates(report, report, timing, live::rays_of(r.last));
    report.measured("chapter08_ms", c.file ? "chapter 10's frame, the file's camera" : "chapter 10's frame, seed's camera",
                    r.chapter08.median_ms, "ms");
    report.measured("ratio_to_08", "frame time / chapter 10's", timing.median_ms / r.chapter08.median_ms, "");
    report.count("passes", "frames averaged in the image", static_cast<std::uint64_t>(r.passes));
    if (!c.events.empty())
        report.count("input_frames", "frames from input to picture, most",
                     static_cast<std::uint64_t>(r.worst_input_frames));
    publish(options, image, report);
    return 0;
}

int run_window(const Options& options, const Choices& c)
{
    live::WindowSetup setup;
    setup.width = options.width;
    setup.height = options.height;
    setup.scene = c.file ? live::kFileScene : scene_index(c.scene);
    setup.scene_file = c.scene_file;
    if (c.file) setup.file = std::make_shared<const live::FileScene>(*c.file);
    setup.settings = settings_for(c);
    setup.passes = c.passes;
    setup.shots = c.shots;
    setup.quiet = options.quiet;
    setup.events = c.script;
    const live::WindowResult r = live::run_window(setup);
    if (r.signal != 0) {  // killed: no report, no JSON
        live::die_of(r.signal);
        return 128 + r.signal;
    }

    // How many frames were drawn before the quit, which pass of the refinement the last one
    // was, whether a frame was under way when an input came: these depend on the machine's
    // moment, so they carry "~" (the headless run's counts repeat, and carry none).
    Report report = start_report(RAYSTEP_CHAPTER, "the window, scene " + scene_label(c) + " first", options);
    add_scene_file(report, c);
    report.text("renderer", "renderer", "chapter 10's, " + fast::lanes_and_threads_text(c.threads));
    TimedCounts timed{report};
    r.last.add_to(timed);
    add_rates(report, timed, r.timing, live::rays_of(r.last));
    timed.count("input_frames", "frames from input to picture, most", static_cast<std::uint64_t>(r.worst_input_frames));
    report.count("screenshots", "screenshots written", static_cast<std::uint64_t>(r.screenshots));
    if (c.file) {
        report.count("reloads", "scene file read again (F5)", static_cast<std::uint64_t>(r.reloads));
        report.count("failed_reloads", "scene file refused on F5, old scene kept", static_cast<std::uint64_t>(r.failed_reloads));
    }
    publish_report(options, report);
    return r.failed_screenshots > 0 ? 1 : 0;  // each failure was told on stderr as it came
}

int run_lab(const Options& options, const Choices& c, const Scene& scene)
{
    const fast::Settings settings = first_settings(c);
    const live::TableTimes t = live::time_tables(scene, options.width, options.height, settings, options.frames);
    Report report(RAYSTEP_CHAPTER);
    report.heading(std::string(RAYSTEP_CHAPTER) + ": primary directions for a turning camera, scene " + scene_label(c) +
                   ", " + size_text(options.width, options.height) + ", " + std::to_string(options.frames) +
                   " orbit frames, " + fast::lanes_and_threads_text(c.threads));
    report.measured("turn_ms", "turning the whole table (one thread)", t.turn_ms, "ms");
    report.measured("recompute_ms", "recomputing and normalising it (one thread)", t.recompute_ms, "ms");
    report.measured("frame_turned_ms", "frame, each packet turned as it loads", t.frame_turned_ms, "ms");
    report.measured("frame_no_table_ms", "frame, no table (normalised per ray)", t.frame_no_table_ms, "ms");
    report.measured("frame_08_ms", "frame, chapter 10's fixed camera", t.frame_08_ms, "ms");
    const live::AverageGap gap = live::averaging_gap(scene, options.width, options.height, settings, c.passes);
    report.heading("averaging " + std::to_string(c.passes) +
                   " frames of the still view in linear light (what the window does), against averaging the bytes:");
    report.number("share_off", "channels that differ", 100.0 * gap.share_off, "%", 3);
    report.count("most_levels", "largest difference, levels", static_cast<std::uint64_t>(gap.most_levels));
    report.print(std::cout);
    return 0;
}

int run(int argc, char** argv)
{
    CommandLine cli(RAYSTEP_CHAPTER, std::string("Renders chapter 10's scenes live in a window (--window), or "
                                                 "headless along a camera path.\n") + live::key_help(6, true));
    Options options;
    Choices c;
    cli.add_switch("--window", &c.window, "open the window (else: draw --frames frames headless, no display needed)");
    cli.add_string("--scene", &c.scene, "NAME", "chapter07 (default), bench, random50, random500, random5000, glass (keys 1-6)",
                   scene_names());
    cli.add_string("--path", &c.path, "NAME", "headless camera path: still (default: the seed's camera) or orbit",
                   live::path_names());
    cli.add_string("--scene-file", &c.scene_file, "PATH",
                   std::string(kSceneFileHelp) + "; starts from its camera, F5 in the window reads it again");
    cli.add_int("--threads", &c.threads, 0, 256, "render threads (default 0: every core)");
    cli.add_int("--passes", &c.passes, 1, 256, "frames a still view averages (default 64; 1: no refinement)");
    cli.add_string("--events", &c.events, "FILE", "an event script: 'FRAME key NAME', 'FRAME drag DX DY', 'FRAME quit'");
    cli.add_string("--shots", &c.shots, "DIR", "the window's screenshot folder (default: here)");
    cli.add_switch("--lab", &c.lab, "time the three ways to primary directions on the orbit (--frames rounds); no image");
    if (!cli.parse(argc, argv, options)) return 0;
    if (cli.given("--scene") && cli.given("--scene-file")) throw UsageError("--scene-file: not with --scene (one scene at a time)");
    if (c.window) cli.refuse_in_mode("--window", {"--out", "--frames", "--path", "--lab"});
    if (c.lab) cli.refuse_in_mode("--lab", {"--out", "--json", "--path", "--events", "--shots", "--quiet"});
    if (!c.window && cli.given("--shots")) throw UsageError("--shots: needs --window");
    if (!c.events.empty() && c.path != "still") throw UsageError("--events: starts from the seed's camera, so needs --path still");
    if (c.path == "orbit" && cli.given("--passes"))
        throw UsageError("--passes: not used by --path orbit (its camera moves every frame, so no frame is averaged)");
    if (c.window) live::check_shot_folder(c.shots);
    if (!c.events.empty()) c.script = live::read_events(c.events);
    if (!c.window) live::refuse_unused_events(c.script, c.events, options.frames);

    // The file read and checked before any output or window: a file this chapter cannot draw
    // is one line and exit 2, as in every chapter.
    if (!c.scene_file.empty()) c.file = live::read_file_scene(c.scene_file, RAYSTEP_CHAPTER);
    if (!c.lab) check_outputs(options, {.image = !c.window});
    const Scene scene = c.file ? c.file->scene : scene_by_name(c.scene);
    validate(scene);
    if (c.lab) return run_lab(options, c, scene);
    if (c.window) return run_window(options, c);
    return run_headless(options, c, scene);
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program(RAYSTEP_CHAPTER, [&] { return run(argc, argv); });
}
