// Chapter 04: planes. Spheres on a checkered ground plane in flat colours, and the numbers
// that show why the ground is a plane and not a huge sphere.
#include "chapters/04_planes/ground_lab.hpp"
#include "chapters/04_planes/ground_scene.hpp"
#include "chapters/04_planes/planes.hpp"
#include "common/scene/scene_files.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/program.hpp"
#include "common/shell/publish.hpp"
#include "common/shell/report.hpp"

using namespace raystep;

namespace {

int run(int argc, char** argv)
{
    CommandLine cli(RAYSTEP_CHAPTER,
                    "Draws spheres on a checkered ground plane in flat colours, and compares the "
                    "plane with a sphere of radius 1e6 as the ground.");
    Options options;
    std::string pov_path;  // --export-pov PATH; empty: not asked for
    cli.add_output("--export-pov", &pov_path, kExportPovHelp);
    std::string scene_path;
    cli.add_string("--scene-file", &scene_path, "PATH", kSceneFileHelp);
    if (!cli.parse(argc, argv, options)) return 0;
    check_outputs(options);

    const std::optional<SceneFile> file = scene_file_if_given(scene_path, RAYSTEP_CHAPTER);
    const Scene scene = file ? file->scene : ground_scene();
    validate(scene);
    const Camera camera = camera_for(file, options.width, options.height);
    const DirectionTable table(camera);

    Image image(camera.width, camera.height);
    Counters counters;
    const Timing timing = time_runs(options.frames, [&] {
        counters = Counters{};  // count one frame, not all of them
        render_flat(scene, camera, table, image, counters);
    });

    Report report = start_report(
        RAYSTEP_CHAPTER,
        std::to_string(count_of<Sphere>(scene)) + " spheres and " +
            std::to_string(count_of<Plane>(scene)) + " plane, flat colours, robust intersection",
        options);
    if (file) report.text("scene_file", "scene file", printable(scene_file_line(scene_path, *file)));
    counters.add_to(report);
    report_render_time(report, timing);

    // Always at the seed's 640x480, whatever --size: these figures do not depend on it.
    report.heading("the ground as a plane y = 200, or as a float sphere of radius 1e6 touching it");
    report.heading("(rays of the centre column at 640x480; errors against the same ray in double)");
    const Camera seed_camera;
    for (const int row : {479, 400, 300, 260, 245}) {
        const GroundError e = ground_error(seed_camera, row, kGroundY);
        const std::string r = std::to_string(row);
        if (!e.plane_hit) continue;  // not for these rows, all below the horizon
        report.number("t_row_" + r, "row " + r + ": t, plane hit", e.t, "", 6);
        report.number("plane_ulps_row_" + r, "row " + r + ": plane, error", e.plane_ulps, "ulp", 2);
        if (!e.sphere_hit) {  // not for these rows; nearer the horizon the sphere curves away
            report.text("sphere_row_" + r, "row " + r + ": sphere", "missed (it curves away)");
            continue;
        }
        report.number("sphere_t_row_" + r, "row " + r + ": t, sphere hit", e.sphere_t, "", 6);
        report.number("sphere_robust_ulps_row_" + r, "row " + r + ": sphere, robust, error",
                      e.robust_ulps, "ulp", 3);
        report.number("sphere_algebraic_ulps_row_" + r, "row " + r + ": sphere, textbook, error",
                      e.algebraic_ulps, "ulp", 3);
        report.number("sphere_robust_units_row_" + r, "row " + r + ": sphere, robust, error",
                      e.robust_units, "units", 2);
    }
    std::vector<ExtraFile> extras;
    if (!pov_path.empty())
        extras.push_back({pov_path, povray_scene(scene, camera, {RAYSTEP_CHAPTER ": the ground scene in flat colours",
                                                                 PovLighting::flat})});
    publish(options, image, report, extras);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program(RAYSTEP_CHAPTER, [&] { return run(argc, argv); });
}
