// Chapter 06: shadows. The chapter 05 scene with shadow rays; beside it NAME-acne.png, the same
// image with shadow rays started at the raw hit point. Then two measurements: any-hit against
// closest-hit for the shadow rays, and rays spawned from spheres of every size.
#include <algorithm>
#include <string>

#include "chapters/04_planes/ground_scene.hpp"
#include "chapters/06_shadows/acne_lab.hpp"
#include "chapters/06_shadows/anyhit_lab.hpp"
#include "chapters/06_shadows/shadows.hpp"
#include "common/scene/scene_files.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/program.hpp"
#include "common/shell/publish.hpp"
#include "common/shell/report.hpp"

using namespace raystep;

namespace {

std::string percent(std::uint64_t part, std::uint64_t whole)
{
    return Report::format(whole ? 100.0 * double(part) / double(whole) : 0.0, 3) + " %";
}

int run(int argc, char** argv)
{
    CommandLine cli(RAYSTEP_CHAPTER,
                    "Draws the chapter 05 scene with shadows; also writes NAME-acne.png with "
                    "shadow rays started at the raw hit point. Measures any-hit against "
                    "closest-hit, and spawned rays on spheres of every size.");
    Options options;
    std::string pov_path;  // --export-pov PATH; empty: not asked for
    cli.add_output("--export-pov", &pov_path, kExportPovHelp);
    std::string scene_path;
    cli.add_string("--scene-file", &scene_path, "PATH", kSceneFileHelp);
    if (!cli.parse(argc, argv, options)) return 0;
    check_outputs(options, {.beside = {"acne.png"}});

    const std::optional<SceneFile> file = scene_file_if_given(scene_path, RAYSTEP_CHAPTER);
    const Scene scene = file ? file->scene : ground_scene();
    validate(scene);
    const Camera camera = camera_for(file, options.width, options.height);
    const DirectionTable table(camera);

    Image image(camera.width, camera.height);
    Counters counters;
    const Timing timing = time_runs(options.frames, [&] {
        counters = Counters{};
        render_shadowed(scene, camera, table, image, counters);
    });
    Image acne(camera.width, camera.height);
    Counters acne_counters;
    render_shadowed(scene, camera, table, acne, acne_counters, ShadowOrigin::naive);

    Report report = start_report(
        RAYSTEP_CHAPTER,
        std::to_string(count_of<Sphere>(scene)) + " spheres, " + std::to_string(count_of<Plane>(scene)) +
            " plane, " + std::to_string(scene.lights.size()) + " point lights, shadows",
        options);
    if (file) report.text("scene_file", "scene file", printable(scene_file_line(scene_path, *file)));
    counters.add_to(report);
    report_render_time(report, timing);

    // Any-hit against closest-hit: the same shadow rays, the same answers, different work.
    compare_shadow_queries(report, "", "this scene", scene, camera, table);
    if (!scene.objects.empty()) {  // the canopy takes the scene's first material
        const Scene canopy = canopy_scene(scene);
        validate(canopy);
        compare_shadow_queries(report, "canopy_", "under a canopy of " +
                                                       std::to_string(count_of<Sphere>(canopy)) + " spheres",
                               canopy, camera, table);
    }
    const OffsetRange offsets = frame_offsets(scene, camera, table);
    report.number("offset_smallest", "origin offset, smallest", offsets.smallest, "units", 3);
    report.number("offset_largest", "origin offset, largest", offsets.largest, "units", 3);

    // Spawned rays: spheres of radius r with centres 100 r from the origin, a scene scaled up
    // or down as a whole. A fixed epsilon suits one scale; the error-bound offset suits all.
    report.heading("rays spawned outward from spheres of radius r, centres 100 r away");
    report.heading("(fixed epsilon " + Report::format(kFixedEpsilon, 3) +
                   "; a blocker one radius away along the normal)");
    for (const double r : {1e-4, 1e-2, 1.0, 1e2, 1e4}) {
        const SpawnStats s = spawn_trials(7, 20, r, r, 100.0 * r, 100.0 * r, 50, 20);
        const std::string tag = "r = " + Report::format(r, 1) + ": ";
        const std::string key = "r" + Report::format(r, 1);
        report.count(key + "_rays", tag + "rays spawned", s.rays);
        report.text(key + "_naive", tag + "self-hits, raw point", percent(s.naive_self_hits, s.rays));
        report.text(key + "_epsilon", tag + "self-hits, fixed epsilon",
                    percent(s.epsilon_self_hits, s.rays));
        report.text(key + "_offset", tag + "self-hits, offset", percent(s.offset_self_hits, s.rays));
        report.text(key + "_epsilon_missed", tag + "blockers missed, fixed epsilon",
                    percent(s.epsilon_missed, s.blockers));
        report.text(key + "_offset_missed", tag + "blockers missed, offset",
                    percent(s.offset_missed, s.blockers));
    }
    std::vector<ExtraFile> extras{extra_png(options.out, "acne", acne)};
    if (!pov_path.empty())
        extras.push_back({pov_path, povray_scene(scene, camera, {RAYSTEP_CHAPTER ": the ground scene, Phong and shadows",
                                                                 PovLighting::shadowed})});
    publish(options, image, report, extras);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program(RAYSTEP_CHAPTER, [&] { return run(argc, argv); });
}
