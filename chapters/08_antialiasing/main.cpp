// Chapter 08: anti-aliasing. Renders chapter 07's gallery with rays spread inside each pixel
// (adaptively, by default: more rays only where the picture needs them) and measures what
// every way of sampling buys: judged against a reference image of many samples (computed
// once, then cached), in rays, time and the error a viewer sees.
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "chapters/08_antialiasing/crops.hpp"
#include "chapters/08_antialiasing/directions_lab.hpp"
#include "chapters/08_antialiasing/heat_map.hpp"
#include "chapters/08_antialiasing/methods_lab.hpp"
#include "chapters/08_antialiasing/plot_lab.hpp"
#include "chapters/08_antialiasing/reference_lab.hpp"
#include "chapters/08_antialiasing/scenes.hpp"
#include "chapters/08_antialiasing/table_lab.hpp"
#include "common/scene/scene_files.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/program.hpp"
#include "common/shell/publish.hpp"

using namespace raystep;

namespace {

struct Choices {
    std::string scene = "gallery";
    Method method{"adaptive", 16, true};
    std::string checker = "filtered";
    AdaptiveSettings adaptive;
    int threads = 0;
    int reference_samples = 256;
    std::string reference_folder;
    std::string table = "short";
    std::string plot;  // an SVG of error against time; empty: none
    std::string scene_file;  // --scene-file; empty: none
};

void require_square(const std::string& flag, int n)
{
    if (grid_side(n) == 0)
        throw UsageError(flag + ": " + std::to_string(n) +
                         " is not a square number of samples (1, 4, 9, 16, ...)");
}

void add_flags(CommandLine& cli, Choices& c)
{
    cli.add_string("--scene", &c.scene, "NAME",
                   "gallery (default, chapter 07's) or specks (features thinner than a pixel)",
                   {"gallery", "specks"});
    cli.add_string("--method", &c.method.sampling, "NAME",
                   "the image's sampling: adaptive (default), grid, stratified or halton",
                   {"adaptive", "grid", "stratified", "halton"});
    cli.add_int("--spp", &c.method.samples, 1, 256,
                "samples a pixel for grid, stratified, halton: 1 to 256 (default 16; a square for grid and stratified)");
    cli.add_int("--threshold", &c.adaptive.threshold, 1, 255,
                "adaptive: refine where a neighbourhood spans more sRGB levels than this (default 4)");
    cli.add_int("--rounds", &c.adaptive.rounds, 1, 4,
                "adaptive: rounds of refinement, of 4, 16, 64, 256 samples (default 2)");
    cli.add_string("--checker", &c.checker, "HOW",
                   "the floor's checker: filtered over each sample's footprint (default) or point",
                   {"filtered", "point"});
    cli.add_int("--threads", &c.threads, 0, 64, "render threads (default 0: every core)");
    cli.add_string("--table", &c.table, "WHICH",
                   "the error table: short (default), long (also 64 samples and Halton) or none",
                   {"short", "long", "none"});
    cli.add_int("--reference-spp", &c.reference_samples, 16, 1024,
                "the reference's stratified samples a pixel, a square (default 256)");
    cli.add_string("--reference-cache", &c.reference_folder, "DIR",
                   "where references are cached (default: reference/ beside the program)");
    cli.add_output("--plot", &c.plot, "also write the table's error against time as an SVG");
    cli.add_string("--scene-file", &c.scene_file, "PATH", kSceneFileHelp);
}

// Flags that do nothing in the run asked for are refused rather than ignored.
void refuse_unused(const CommandLine& cli, const std::vector<std::string>& flags, const std::string& why)
{
    for (const std::string& flag : flags)
        if (cli.given(flag)) throw UsageError(std::string(flag).append(": not used ").append(why));
}

void refuse_unused_flags(const CommandLine& cli, const Choices& c)
{
    const bool adaptive = c.method.sampling == "adaptive";
    if (adaptive) refuse_unused(cli, {"--spp"}, "by --method adaptive (its samples follow --threshold and --rounds)");
    // The table's adaptive rows read --threshold and --rounds too.
    if (!adaptive && c.table == "none")
        refuse_unused(cli, {"--threshold", "--rounds"}, "by --method " + c.method.sampling + " with --table none");
    if (c.table == "none")
        refuse_unused(cli, {"--reference-spp", "--reference-cache"}, "with --table none (no table, no reference)");
}

// A scene file's name in the reference cache: a hash of everything it draws (the file as the
// writer prints it, camera and depth included), so an edited file is never judged against the
// reference of its earlier self.
std::string reference_name(const SceneFile& file)
{
    std::uint64_t hash = 14695981039346656037ull;  // FNV-1a, 64 bits
    for (const char ch : scene_file_text(file)) hash = (hash ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
    return std::string("file-") + hex;
}

void report_adaptive(Report& report, const AdaptiveStats& stats, const AdaptiveSettings& settings)
{
    report.count("pixels_refined", "pixels refined", stats.pixels_refined);
    report.heading("pixels by the camera rays they received");
    for (int r = 0; r <= settings.rounds; ++r)
        report.count("pixels_with_" + std::to_string(rays_after_round(r)) + "_rays",
                     std::to_string(rays_after_round(r)) + " rays",
                     stats.histogram[static_cast<std::size_t>(r)]);
}

// The table's rows; the image already drawn stands in for its own row.
std::vector<TableRow> table_rows(const View& view, const Choices& c, const Rendered& drawn,
                                 const Image& reference)
{
    const std::vector<bool> edges = edge_mask(reference);
    const std::vector<bool> horizon = horizon_mask(reference.width(), reference.height());
    std::vector<TableRow> rows;
    for (const Method& m : table_methods(c.table == "long")) {
        const bool is_drawn = m.label() == c.method.label() &&
                              (m.sampling == "adaptive" || m.samples == c.method.samples);
        rows.push_back(table_row(m, is_drawn ? Rendered(drawn) : render_method(view, m, c.adaptive, c.threads),
                                 reference, edges, horizon));
    }
    return rows;
}

void report_table(Report& report, const std::vector<TableRow>& rows)
{
    report.heading("error against the reference, in sRGB levels (all pixels, then edge pixels)");
    report.heading(table_header());
    for (const TableRow& row : rows) {
        report.heading(table_line(row));
        const std::string key = row.method.label() + "_" + std::to_string(row.method.samples) + "_";
        report.json_only(key + "rmse", row.error.all.rmse);
        report.json_only(key + "edge_rmse", row.error.edges.rmse);
        report.json_only(key + "rays_per_pixel", row.rays_per_pixel);
        report.json_only(key + "ms", row.ms);
    }
    report.heading("the far floor alone (left and right fifths, the 1/16 of the height below the horizon)");
    for (const TableRow& row : rows) {
        const bool adaptive = row.method.sampling == "adaptive";
        report.number(row.method.label() + "_" + std::to_string(row.method.samples) + "_horizon_rmse",
                      row.method.label() + (adaptive ? "" : " " + std::to_string(row.method.samples)) + ", RMSE",
                      row.horizon.rmse, "", 3);
    }
    const TableRow* adaptive = find_row(rows, "adaptive+box", 0);
    const TableRow* uniform16 = find_row(rows, "stratified", 16);
    if (adaptive == nullptr || uniform16 == nullptr) return;
    report.heading("adaptive+box against stratified sampling");
    report.number("adaptive_share_of_uniform16", "its rays, as a share of stratified-16's",
                  100.0 * adaptive->rays_per_pixel / uniform16->rays_per_pixel, "%", 3);
    report.number("adaptive_error_ratio", "its RMSE over stratified-16's",
                  adaptive->error.all.rmse / uniform16->error.all.rmse, "", 3);
    if (const auto equal = uniform_rays_for(rows, adaptive->error.all.rmse)) {
        report.number("uniform_rays_at_equal_error",
                      std::string("stratified rays a pixel for the same RMSE") +
                          (equal->extrapolated ? " (extrapolated)" : ""),
                      equal->rays_per_pixel, "", 3);
        report.number("rays_saved_at_equal_error", "rays saved at equal error",
                      100.0 * (1.0 - adaptive->rays_per_pixel / equal->rays_per_pixel), "%", 3);
    }
}

void report_directions(Report& report, const Camera& camera)
{
    const DirectionTimes t = time_directions(camera, 16);
    report.heading("directions for 16 samples a pixel");
    report.measured("directions_computed_ms", "computed per sample", t.computed_ms, "ms");
    report.measured("directions_table_ms", "from a table of corners", t.table_ms, "ms");
    if (!t.same) throw std::logic_error("the two ways to a sample's direction disagree");
}

int run(int argc, char** argv)
{
    CommandLine cli(RAYSTEP_CHAPTER,
                    "Draws chapter 07's gallery with several rays a pixel, where the picture "
                    "needs them, and measures each way of sampling against a reference.");
    Options options;
    Choices c;
    add_flags(cli, c);
    if (!cli.parse(argc, argv, options)) return 0;
    if (c.method.sampling == "grid" || c.method.sampling == "stratified") require_square("--spp", c.method.samples);
    require_square("--reference-spp", c.reference_samples);
    if (!c.plot.empty() && c.table == "none") throw UsageError("--plot: needs the table (not --table none)");
    refuse_unused_flags(cli, c);
    c.method.filtered = c.checker == "filtered";
    if (c.threads == 0) c.threads = default_threads();
    if (c.reference_folder.empty()) c.reference_folder = default_reference_folder();
    Writes writes;  // the heat map of adaptive sampling, the crops beside the table
    if (c.method.sampling == "adaptive") writes.beside.push_back("samples.png");
    if (c.table != "none") writes.beside.push_back("crops.png");
    check_outputs(options, writes);

    if (cli.given("--scene") && cli.given("--scene-file")) throw UsageError("--scene-file: not with --scene (one scene at a time)");
    const std::optional<SceneFile> file = scene_file_if_given(c.scene_file, RAYSTEP_CHAPTER);
    const std::string reference_scene = file ? reference_name(*file) : c.scene;
    if (file) c.scene = file->name.empty() ? c.scene_file : file->name;
    const Scene scene = file ? file->scene : scene_named(c.scene);
    validate(scene);
    // Chapter 07's depth and cut-off, as for the gallery, unless the file says otherwise.
    const View view{scene, camera_for(file, options.width, options.height), trace_settings_for(scene, file ? file->max_depth.value_or(4) : 4)};

    Rendered drawn;
    std::vector<double> times;
    for (int frame = 0; frame < options.frames; ++frame) {
        drawn = render_method(view, c.method, c.adaptive, c.threads);
        times.push_back(drawn.ms);
    }
    const Timing timing = summarize(times);

    const bool adaptive = c.method.sampling == "adaptive";
    Report report = start_report(
        RAYSTEP_CHAPTER,
        "scene '" + c.scene + "', " + c.method.sampling + " sampling, " +
            (adaptive ? "threshold " + std::to_string(c.adaptive.threshold) + " levels"
                      : std::to_string(c.method.samples) + " samples a pixel") +
            ", " + c.checker + " checker",
        options);
    if (file) report.text("scene_file", "scene file", printable(scene_file_line(c.scene_file, *file)));
    drawn.tally.add_to(report);
    report_render_time(report, timing);
    report.json_only("threads", c.threads);  // the machine's, so not in the printed table
    std::vector<ExtraFile> extras;
    std::optional<Reference> reference;  // cached only once the run's own files are written
    if (adaptive) {
        report_adaptive(report, drawn.stats, c.adaptive);
        extras.push_back(extra_png(options.out, "samples",
                                   heat_map(drawn.stats, options.width, options.height, c.adaptive.rounds)));
    }
    if (c.table != "none") {
        const ReferenceKey key{reference_scene, options.width, options.height, c.reference_samples};
        reference.emplace(obtain_reference(view, key, c.threads, c.reference_folder, options.quiet));
        report.text("", "reference", std::to_string(c.reference_samples) + " stratified samples a pixel, " + key.file_name());
        report.measured("reference_ms", "reference render time (0: cached)", reference->ms, "ms");
        if (!reference->not_cached().empty()) report.text("", "reference not cached", reference->not_cached());
        const std::vector<TableRow> rows = table_rows(view, c, drawn, reference->image);
        report_table(report, rows);
        const TableRow* one = find_row(rows, "grid", 1);
        const TableRow* sixteen = find_row(rows, "stratified", 16);
        const TableRow* best = find_row(rows, "adaptive+box", 0);
        const TableRow* filtered = find_row(rows, "grid+box", 1);
        // The specks are faint (averaged over a pixel, their brightest pixels are about 110 of
        // 255): their row is shown twice as bright, and says so.
        const std::vector<CropRow> windows =
            !file && c.scene == "specks" ? std::vector<CropRow>{{kSpecksWindow, "specks, brightness x2", 2.0f}}
                                : std::vector<CropRow>{{kEdgeWindow, "the red sphere's edge"},
                                                       {kHorizonWindow, "the floor at the horizon"}};
        if (one && sixteen && best && filtered)
            extras.push_back(extra_png(options.out, "crops",
                                       crops({{&one->image, "1 ray"}, {&sixteen->image, "stratified 16"},
                                              {&best->image, "adaptive+box"}, {&filtered->image, "grid+box, 1 ray"},
                                              {&reference->image, "reference, " + std::to_string(c.reference_samples)}},
                                             windows, 8)));
        if (!c.plot.empty()) extras.push_back({c.plot, error_time_svg(rows)});
        report_directions(report, Camera{.width = options.width, .height = options.height});  // the seed's: the lab times the table, not the view
    }
    publish(options, drawn.image, report, extras);
    if (reference) reference->keep();
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program(RAYSTEP_CHAPTER, [&] { return run(argc, argv); });
}
