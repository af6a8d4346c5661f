// Chapter 05: shading. The scene of chapter 04, lit by two point lights with the Phong model,
// written in sRGB; beside it the same image written without the sRGB curve (NAME-linear.png).
#include <cmath>
#include <string>

#include "chapters/04_planes/ground_scene.hpp"
#include "chapters/05_shading/shading.hpp"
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
                    "Draws the chapter 04 scene shaded by two point lights (Phong), encoded to "
                    "sRGB; also writes NAME-linear.png without the sRGB curve.");
    Options options;
    std::string pov_path;  // --export-pov PATH; empty: not asked for
    cli.add_output("--export-pov", &pov_path, kExportPovHelp);
    std::string scene_path;
    cli.add_string("--scene-file", &scene_path, "PATH", kSceneFileHelp);
    if (!cli.parse(argc, argv, options)) return 0;
    check_outputs(options, {.beside = {"linear.png"}});

    const std::optional<SceneFile> file = scene_file_if_given(scene_path, RAYSTEP_CHAPTER);
    const Scene scene = file ? file->scene : ground_scene();
    validate(scene);
    const Camera camera = camera_for(file, options.width, options.height);
    const DirectionTable table(camera);

    Image image(camera.width, camera.height);
    Counters counters;
    const Timing timing = time_runs(options.frames, [&] {
        counters = Counters{};
        render_shaded(scene, camera, table, image, counters);
    });
    Image linear(camera.width, camera.height);
    Counters linear_counters;
    render_shaded(scene, camera, table, linear, linear_counters, Encoding::linear);

    Report report = start_report(
        RAYSTEP_CHAPTER,
        std::to_string(count_of<Sphere>(scene)) + " spheres, " + std::to_string(count_of<Plane>(scene)) +
            " plane, " + std::to_string(scene.lights.size()) + " point lights, Phong, sRGB",
        options);
    if (file) report.text("scene_file", "scene file", printable(scene_file_line(scene_path, *file)));
    counters.add_to(report);
    report_render_time(report, timing);
    report.heading("linear light to an 8-bit pixel: written as it is, or through the sRGB curve");
    for (const float v : {0.01f, 0.05f, 0.2f, 0.5f, 0.8f}) {
        const std::string key = std::to_string(std::lround(v * 100.0f));
        const std::string label = "linear " + Report::format(v, 2);
        report.count("byte_linear_" + key, label + ": byte as it is", to_byte(v));
        report.count("byte_srgb_" + key, label + ": byte in sRGB", to_byte(encode_srgb(v)));
    }
    std::vector<ExtraFile> extras{extra_png(options.out, "linear", linear)};
    if (!pov_path.empty())
        extras.push_back({pov_path, povray_scene(scene, camera, {RAYSTEP_CHAPTER ": the ground scene, Phong, no shadows",
                                                                 PovLighting::unshadowed})});
    publish(options, image, report, extras);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program(RAYSTEP_CHAPTER, [&] { return run(argc, argv); });
}
