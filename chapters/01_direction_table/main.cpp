// Chapter 01: the direction table. Builds the table of unit directions for the seed's camera,
// draws it (each direction as a colour), and measures what it buys: fetching a direction
// against computing and normalizing it, and the table's error against double precision.
// docs/01-direction-table.md walks through this file.
#include <vector>

#include "chapters/01_direction_table/table_lab.hpp"
#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/scene/counters.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/program.hpp"
#include "common/shell/progress.hpp"
#include "common/shell/publish.hpp"
#include "common/shell/report.hpp"

using namespace raystep;

namespace {

constexpr int kComparisonFrames = 21;  // "median of at least 20", and odd: a true middle

// A unit direction as a colour: each component from [-1, 1] to [0, 1]. Left is dark red,
// the top dark green; z, large everywhere, keeps blue bright.
//! region direction_colour
vec3 direction_colour(const vec3& d)
{
    return 0.5f * d + vec3(0.5f);
}
//! endregion

// One "frame" of each way of getting the directions. Each does the same small piece of work
// with every direction (a dot product stored per pixel, as a shader would), so that the
// compiler cannot drop the loop and both pay the same for everything but the direction.
//! region fetch_vs_compute
const vec3 kProbe{0.3f, -0.2f, 0.9f};  // any fixed vector will do: the work done per direction

void fetch_from_table(const DirectionTable& table, std::vector<float>& out)
{
    for (std::size_t i = 0; i < table.size(); ++i) out[i] = glm::dot(table[i], kProbe);
}

void compute_on_the_fly(const Camera& camera, std::vector<float>& out)
{
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x)
            out[static_cast<std::size_t>(x + y * camera.width)] =
                glm::dot(camera.direction(x, y), kProbe);
}
//! endregion

void fetch_with_seed_index(const DirectionTable& table, std::vector<float>& out)
{
    for (int y = 0; y < table.height(); ++y)
        for (int x = 0; x < table.width(); ++x)
            out[seed_index(x, y)] = glm::dot(table[seed_index(x, y)], kProbe);
}

void fetch_with_multiply(const DirectionTable& table, std::vector<float>& out)
{
    for (int y = 0; y < table.height(); ++y)
        for (int x = 0; x < table.width(); ++x)
            out[static_cast<std::size_t>(x + y * 640)] =
                glm::dot(table[static_cast<std::size_t>(x + y * 640)], kProbe);
}

std::uint64_t index_mismatches(const DirectionTable& table)
{
    std::uint64_t mismatches = 0;
    for (int y = 0; y < table.height(); ++y)
        for (int x = 0; x < table.width(); ++x)
            if (seed_index(x, y) != table.index(x, y)) ++mismatches;
    return mismatches;
}

template <typename Pass>
double time_once(Pass&& pass)
{
    Stopwatch watch;
    pass();
    return watch.elapsed_ms();
}

int run(int argc, char** argv)
{
    CommandLine cli(RAYSTEP_CHAPTER, "Builds the seed's table of normalized ray directions, "
                                     "draws it, and measures it against computing directions.");
    Options options;
    if (!cli.parse(argc, argv, options)) return 0;
    check_outputs(options);

    const Camera camera{.width = options.width, .height = options.height};

    // Build the table --frames times: the build time is the median.
    std::vector<DirectionTable> keep;
    const Timing build = time_runs(options.frames, [&] {
        keep.clear();
        keep.emplace_back(camera);
    });
    const DirectionTable& table = keep.front();

    Image image(camera.width, camera.height);
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) image.set(x, y, direction_colour(table.at(x, y)));

    // Fetch against compute, interleaved frame by frame so both see the same machine state.
    std::vector<float> out(table.size());
    const int frames = std::max(kComparisonFrames, options.frames);
    std::vector<double> fetch_ms, compute_ms, shift_ms, multiply_ms;
    const bool seed_width = camera.width == 640;
    Progress progress(RAYSTEP_CHAPTER, "comparison frame", static_cast<std::uint64_t>(frames),
                      options.quiet);
    for (int f = 0; f < frames; ++f) {
        fetch_ms.push_back(time_once([&] { fetch_from_table(table, out); }));
        compute_ms.push_back(time_once([&] { compute_on_the_fly(camera, out); }));
        if (seed_width) {
            shift_ms.push_back(time_once([&] { fetch_with_seed_index(table, out); }));
            multiply_ms.push_back(time_once([&] { fetch_with_multiply(table, out); }));
        }
        progress.advance();
    }
    progress.clear();
    const Timing fetch = summarize(fetch_ms);
    const Timing compute = summarize(compute_ms);
    const TableError error = table_error(table, camera);

    Report report = start_report(RAYSTEP_CHAPTER, "the direction table, one colour per direction",
                                 options);
    report.count("table_entries", "table entries", table.size());
    report.count("table_bytes", "table size, bytes", table.bytes());
    report.measured("build_ms", "table build time, median", build.median_ms, "ms");
    report.count("comparison_frames", "frames per comparison", static_cast<std::uint64_t>(frames));
    report.measured("fetch_ms", "fetch from table, median", fetch.median_ms, "ms/frame");
    report.measured("compute_ms", "compute + normalize, median", compute.median_ms, "ms/frame");
    report.measured("compute_over_fetch", "compute / fetch", compute.median_ms / fetch.median_ms,
                    "x");
    report.number("max_component_error", "max error vs double, absolute",
                  error.max_component_error, "", 3);
    report.count("max_component_ulps", "max error vs double, ulps",
                 static_cast<std::uint64_t>(error.max_component_ulps));
    report.number("max_length_error", "max | |d| - 1 |", error.max_length_error, "", 3);
    if (seed_width) {
        report.count("index_mismatches", "x+(y<<9)+(y<<7) != x+y*640",
                     index_mismatches(table));
        report.measured("shift_index_ms", "index x+(y<<9)+(y<<7), median",
                        median(shift_ms), "ms/frame");
        report.measured("multiply_index_ms", "index x+y*640, median", median(multiply_ms),
                        "ms/frame");
    } else {
        report.text("index_identity", "x+(y<<9)+(y<<7)", "only for width 640: not compared");
    }
    Counters counters;  // this chapter traces no rays: every counter stays 0
    counters.add_to(report);
    report_render_time(report, build);
    publish(options, image, report);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program(RAYSTEP_CHAPTER, [&] { return run(argc, argv); });
}
