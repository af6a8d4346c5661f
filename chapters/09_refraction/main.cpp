// Chapter 09: refraction. Chapter 07's gallery with a solid, a hollow and a coloured glass
// sphere in front, drawn with reflection and refraction (Fresnel's exact formula by default);
// or, with --scene chapter07, the gallery alone, which draws chapter 07's image. Reports the
// rays of each kind and depth, Fresnel exact against Schlick (pixels and time), the precision
// of cos(theta_t) near the critical angle, and where transmitted rays must start.
#include <optional>
#include <string>

#include "chapters/09_refraction/difference_map.hpp"
#include "chapters/09_refraction/render.hpp"
#include "chapters/09_refraction/report_lab.hpp"
#include "chapters/09_refraction/scenes.hpp"
#include "common/scene/scene_files.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/program.hpp"
#include "common/shell/progress.hpp"
#include "common/shell/publish.hpp"
#include "common/shell/report.hpp"

using namespace raystep;

namespace {

struct Choices {
    std::string scene = "glass";
    int max_depth = kMaxDepthLimit;  // the weight cut-off ends nearly every glass path before
    std::string fresnel = "exact";
    int threads = 0;
    std::string plot;  // the precision figure as SVG; empty: none
    std::string pov_path;  // --export-pov: the scene as POV-Ray SDL; empty: none
    std::string scene_file;  // --scene-file; empty: none
};

void add_flags(CommandLine& cli, Choices& c)
{
    cli.add_string("--scene", &c.scene, "NAME",
                   "glass (default: chapter 07's gallery and three glass spheres) or chapter07 (the gallery alone)",
                   {"glass", "chapter07"});
    cli.add_int("--max-depth", &c.max_depth, 0, kMaxDepthLimit,
                "depth limit of reflected and transmitted rays, 0 to " + std::to_string(kMaxDepthLimit) +
                    " (default " + std::to_string(kMaxDepthLimit) + "; 4 for chapter07, as chapter 07 draws it)");
    cli.add_string("--fresnel", &c.fresnel, "MODEL", "the image's Fresnel term: exact (default) or schlick",
                   {"exact", "schlick"});
    cli.add_int("--threads", &c.threads, 0, 64, "render threads (default 0: every core)");
    cli.add_output("--plot", &c.plot, "also write the error of cos(theta_t) near the critical angle as an SVG");
    cli.add_output("--export-pov", &c.pov_path, kExportPovHelp);
    cli.add_string("--scene-file", &c.scene_file, "PATH", kSceneFileHelp);
}

struct Drawn {
    Image image;
    Counters tally;
    Timing timing;
};

Drawn draw(const Scene& scene, const Camera& camera, const GlassSettings& settings, int threads,
           int frames, Progress& progress)
{
    const DirectionTable table(camera);
    Drawn d{Image(camera.width, camera.height), {}, {}};
    d.timing = time_runs(frames, [&] {
        d.tally = render_glass(scene, camera, table, settings, threads, d.image, [&] { progress.advance(); });
    });
    return d;
}

int run(int argc, char** argv)
{
    CommandLine cli(RAYSTEP_CHAPTER,
                    "Draws glass spheres with refraction, Fresnel reflection and total internal "
                    "reflection; measures Fresnel's two forms, cos(theta_t)'s precision and ray offsets.");
    Options options;
    Choices c;
    add_flags(cli, c);
    if (!cli.parse(argc, argv, options)) return 0;
    if (c.threads == 0) c.threads = default_threads();
    if (cli.given("--scene") && cli.given("--scene-file")) throw UsageError("--scene-file: not with --scene (one scene at a time)");
    const std::optional<SceneFile> file = scene_file_if_given(c.scene_file, RAYSTEP_CHAPTER);
    const bool gallery_only = !file && c.scene == "chapter07";
    if (gallery_only && cli.given("--fresnel"))
        throw UsageError("--fresnel: not used by --scene chapter07 (it has no glass, so no Fresnel term)");
    if (gallery_only && !cli.given("--max-depth")) c.max_depth = 4;  // chapter 07's depth
    if (file && !cli.given("--max-depth")) c.max_depth = file->max_depth.value_or(kMaxDepthLimit);
    if (file) c.scene = file->name.empty() ? c.scene_file : file->name;

    const Scene scene = file ? file->scene : gallery_only ? gallery_scene() : glass_gallery_scene();
    validate(scene);
    GlassSettings settings = glass_settings_for(scene, c.max_depth);
    settings.fresnel = c.fresnel == "exact" ? FresnelModel::exact : FresnelModel::schlick;
    const Camera camera = camera_for(file, options.width, options.height);
    Writes writes;  // the difference map of the Fresnel comparison, for a scene with glass
    if (settings.glass_shadows) writes.beside.push_back("fresnel.png");
    check_outputs(options, writes);

    const std::uint64_t rows = static_cast<std::uint64_t>(camera.height);
    Progress progress(RAYSTEP_CHAPTER, "row", rows * static_cast<std::uint64_t>(options.frames), options.quiet);
    progress.phase("the image", "row", rows * static_cast<std::uint64_t>(options.frames));
    const Drawn drawn = draw(scene, camera, settings, c.threads, options.frames, progress);
    // The same frame with the other Fresnel form, for the comparison (a scene without glass
    // has no Fresnel term to compare).
    std::optional<Drawn> compared;
    if (settings.glass_shadows) {
        GlassSettings other = settings;
        other.fresnel = settings.fresnel == FresnelModel::exact ? FresnelModel::schlick : FresnelModel::exact;
        progress.phase("the other Fresnel form", "row", rows * static_cast<std::uint64_t>(options.frames));
        compared = draw(scene, camera, other, c.threads, options.frames, progress);
    }
    progress.phase("the labs", "step", 1);
    const LabFigures labs = run_labs();
    progress.clear();

    Report report = start_report(
        RAYSTEP_CHAPTER,
        "scene '" + c.scene + "': " + std::to_string(count_of<Sphere>(scene)) + " spheres, " +
            std::to_string(count_of<Plane>(scene)) + " plane, " + std::to_string(scene.lights.size()) +
            " lights, depth " + std::to_string(settings.trace.max_depth) + ", Fresnel " + c.fresnel +
            (settings.glass_shadows ? ", shadows through glass" : ", no glass"),
        options);
    if (file) report.text("scene_file", "scene file", printable(scene_file_line(c.scene_file, *file)));
    drawn.tally.add_to(report);
    report_render_time(report, drawn.timing);
    report.json_only("threads", c.threads);
    report_glass_counts(report, drawn.tally, settings.trace.max_depth);
    if (compared)
        report_fresnel_comparison(report, c.fresnel, drawn.image, drawn.timing, compared->image, compared->timing,
                                  drawn.tally.fresnel_terms, labs.fresnel_times);
    report_labs(report, labs);
    std::vector<ExtraFile> extras;
    if (compared) extras.push_back(extra_png(options.out, "fresnel", difference_map(drawn.image, compared->image)));
    if (!c.plot.empty()) extras.push_back({c.plot, cos_t2_error_svg(kGlassToAir)});
    if (!c.pov_path.empty())
        extras.push_back({c.pov_path, povray_scene(scene, camera,
                                                   {RAYSTEP_CHAPTER ": scene '" + c.scene + "', depth " +
                                                        std::to_string(settings.trace.max_depth),
                                                    PovLighting::shadowed, true, true, settings.trace.max_depth,
                                                    settings.trace.min_weight})});
    publish(options, drawn.image, report, extras);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program(RAYSTEP_CHAPTER, [&] { return run(argc, argv); });
}
