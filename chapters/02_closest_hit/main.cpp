// Chapter 02: the closest hit. Spheres with flat colours, the seed's geometric intersection,
// the direction table for the primary rays. Prints what it traced and how long it took.
#include "chapters/02_closest_hit/closest_hit.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/program.hpp"
#include "common/shell/progress.hpp"
#include "common/shell/publish.hpp"
#include "common/shell/report.hpp"

using namespace raystep;

namespace {

int run(int argc, char** argv)
{
    CommandLine cli(RAYSTEP_CHAPTER,
                    "Draws spheres in flat colours: each pixel takes the closest sphere its ray hits.");
    Options options;
    if (!cli.parse(argc, argv, options)) return 0;
    check_outputs(options);

    const Camera camera{.width = options.width, .height = options.height};
    const DirectionTable table(camera);
    const Scene scene = chapter02_scene();
    validate_spheres_only(scene);

    Image image(camera.width, camera.height);
    Counters counters;
    Progress progress(RAYSTEP_CHAPTER, "frame", static_cast<std::uint64_t>(options.frames),
                      options.quiet);
    const Timing timing = time_runs(options.frames, [&] {
        counters = Counters{};  // count one frame, not all of them
        render(scene, camera, table, image, counters);
        progress.advance();
    });
    progress.clear();

    Report report = start_report(
        RAYSTEP_CHAPTER,
        std::to_string(scene.objects.size()) + " spheres, flat colours, geometric intersection",
        options);
    counters.add_to(report);
    report_render_time(report, timing);
    report.measured("ns_per_test", "time per intersection test",
                    timing.median_ms * 1e6 / static_cast<double>(counters.intersection_tests),
                    "ns");
    publish(options, image, report);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program(RAYSTEP_CHAPTER, [&] { return run(argc, argv); });
}
