// Chapter 09: anti-aliasing. Renders chapter 07's gallery with several samples a pixel, and
// measures what they buy: every way of sampling, judged against a reference image of many
// samples (computed once, then cached), in rays, time and error as a viewer sees it.
#include <string>
#include <vector>

#include "chapters/09_antialiasing/image_error.hpp"
#include "chapters/09_antialiasing/reference.hpp"
#include "chapters/09_antialiasing/scenes.hpp"
#include "chapters/09_antialiasing/table.hpp"
#include "chapters/09_antialiasing/uniform.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/program.hpp"
#include "common/shell/publish.hpp"
#include "common/shell/timing.hpp"

using namespace raystep;

namespace {

struct Choices {
    std::string scene = "gallery";
    std::string method = "stratified";
    int samples = 16;
    int threads = 0;
    int reference_samples = 256;
    std::string reference_folder;
    std::string table = "short";
};

Pattern pattern_named(const std::string& name)
{
    return name == "grid" ? Pattern::grid : name == "halton" ? Pattern::halton : Pattern::stratified;
}

void require_square(const std::string& flag, int n)
{
    if (grid_side(n) == 0)
        throw UsageError(flag + ": " + std::to_string(n) +
                         " is not a square number of samples (1, 4, 9, 16, ...)");
}

Image render_image(const View& view, const std::string& method, int samples, int threads,
                   RayTally& tally)
{
    Film film(view.camera.width, view.camera.height);
    render_uniform(view, pattern_named(method), samples, threads, film, tally);
    return film.developed();
}

TableRow measure(const View& view, const std::string& method, int samples, int threads,
                 const Image& reference, const std::vector<bool>& edges)
{
    RayTally tally;
    Stopwatch watch;
    const Image image = render_image(view, method, samples, threads, tally);
    const double ms = watch.elapsed_ms();
    const double pixels = static_cast<double>(view.camera.width) * view.camera.height;
    return {method, samples, static_cast<double>(tally.counters.primary_rays) / pixels, ms,
            image_error(image, reference, edges)};
}

std::vector<TableRow> error_table(const View& view, const Choices& c, const Image& reference)
{
    const std::vector<bool> edges = edge_mask(reference);
    std::vector<int> counts{1, 4, 16};
    if (c.table == "long") counts.push_back(64);
    std::vector<TableRow> rows;
    rows.push_back(measure(view, "grid", 1, c.threads, reference, edges));
    for (const char* method : {"grid", "stratified", "halton"})
        for (int n : counts)
            if (n > 1) rows.push_back(measure(view, method, n, c.threads, reference, edges));
    return rows;
}

void report_table(Report& report, const std::vector<TableRow>& rows)
{
    report.heading("error against the reference, in sRGB levels (all pixels, then edge pixels)");
    report.heading(table_header());
    for (const TableRow& row : rows) {
        report.heading(table_line(row));
        const std::string key = row.method + "_" + std::to_string(row.samples) + "_";
        report.json_only(key + "rmse", row.error.all.rmse);
        report.json_only(key + "edge_rmse", row.error.edges.rmse);
        report.json_only(key + "rays_per_pixel", row.rays_per_pixel);
        report.json_only(key + "ms", row.ms);
    }
}

int run(int argc, char** argv)
{
    CommandLine cli(RAYSTEP_CHAPTER,
                    "Draws chapter 07's gallery with several samples a pixel and measures, "
                    "against a reference of many, the error each way of sampling leaves.");
    Options options;
    Choices c;
    cli.add_string("--scene", &c.scene, "NAME", "gallery (default)", {"gallery"});
    cli.add_string("--method", &c.method, "NAME", "grid, stratified (default) or halton",
                   {"grid", "stratified", "halton"});
    cli.add_int("--spp", &c.samples, 1, 256, "samples a pixel, 1 to 256 (default 16; a square for grid and stratified)");
    cli.add_int("--threads", &c.threads, 0, 64, "render threads (default 0: every core)");
    cli.add_int("--reference-spp", &c.reference_samples, 16, 1024,
                "the reference's samples a pixel, a square (default 256)");
    cli.add_string("--reference-cache", &c.reference_folder, "DIR",
                   "where the reference is cached (default: reference/ beside the program)");
    cli.add_string("--table", &c.table, "WHICH",
                   "short (default: 1, 4 and 16 samples), long (also 64) or none",
                   {"short", "long", "none"});
    if (!cli.parse(argc, argv, options)) return 0;
    if (c.method != "halton") require_square("--spp", c.samples);
    require_square("--reference-spp", c.reference_samples);
    if (c.threads == 0) c.threads = default_threads();
    if (c.reference_folder.empty()) c.reference_folder = default_reference_folder();

    const Scene scene = gallery_scene();
    validate(scene);
    const View view{scene, Camera{.width = options.width, .height = options.height}, TraceSettings{}};

    RayTally tally;
    Image image(options.width, options.height);
    const Timing timing = time_runs(options.frames, [&] {
        tally = RayTally{};
        image = render_image(view, c.method, c.samples, c.threads, tally);
    });

    Report report = start_report(RAYSTEP_CHAPTER,
                                 "scene '" + c.scene + "', " + c.method + " sampling, " +
                                     std::to_string(c.samples) + " samples a pixel",
                                 options);
    tally.counters.add_to(report);
    report_render_time(report, timing);
    report.count("threads", "threads", static_cast<std::uint64_t>(c.threads));
    if (c.table != "none") {
        const ReferenceKey key{c.scene, options.width, options.height, c.reference_samples};
        const Reference reference = obtain_reference(view, key, c.threads, c.reference_folder, options.quiet);
        report.text("", "reference", std::to_string(c.reference_samples) + " stratified samples a pixel, " + reference.source);
        if (reference.ms > 0.0) report.measured("reference_ms", "reference render time", reference.ms, "ms");
        report_table(report, error_table(view, c, reference.image));
    }
    publish(options, image, report);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program(RAYSTEP_CHAPTER, [&] { return run(argc, argv); });
}
