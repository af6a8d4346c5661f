// Chapter 03: algebraic vs geometric, the precision lab. Six ray-sphere intersections (the
// textbook quadratic, its half-b form, the seed's geometric steps, the robust discriminant
// alone, the robust form of Ray Tracing Gems ch. 7, and that form on rescaled inputs) in float
// and double, against a binary128 reference: case families, error against run time, the stiff
// scene, heat maps, and the verdict. `cases FILE` runs the learner's own rays.
// docs/03-algebraic-vs-geometric.md reads all this.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "chapters/02_closest_hit/closest_hit.hpp"
#include "chapters/03_algebraic_vs_geometric/cases_lab.hpp"
#include "chapters/03_algebraic_vs_geometric/methods.hpp"
#include "chapters/03_algebraic_vs_geometric/pictures_lab.hpp"
#include "chapters/03_algebraic_vs_geometric/plot_lab.hpp"
#include "chapters/03_algebraic_vs_geometric/precision_lab.hpp"
#include "common/shell/atomic_file.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/program.hpp"
#include "common/shell/progress.hpp"
#include "common/shell/publish.hpp"
#include "common/shell/report.hpp"

using namespace raystep;

namespace {

constexpr int kTimedPasses = 9;  // ns per call: the median of 9 passes of ~20,000 calls

// DIR/NAME.png -> DIR/NAME-<what>.<extension>
std::string format(const char* pattern, double value)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, pattern, value);
    return buffer;
}

// ---- cases FILE: every method in both precisions, and the reference, for each ray.
//! region cases_mode
template <typename T>
void print_method_rows(std::string& out, const Case& c, const char* precision)
{
    const vec3_t<T> o(c.origin), d(c.direction), centre(c.centre);
    for (int m = 0; m < kMethodCount; ++m) {
        const std::optional<T> t = intersect_with<T>(m, o, d, centre, static_cast<T>(c.radius),
                                                     static_cast<T>(c.tmin));
        out += std::to_string(c.line) + "\t" + std::string(kMethodNames[static_cast<std::size_t>(m)]) +
               "\t" + precision + "\t" + (t ? "hit\t" + format("%.17g", double(*t)) : "miss\tnan") + "\n";
    }
}

int run_cases(const std::string& path, bool allow_special)
{
    std::error_code no_size;
    const std::uintmax_t bytes = std::filesystem::file_size(path, no_size);
    std::vector<Case> cases;
    {
        Progress reading(RAYSTEP_CHAPTER, "byte of the cases file", no_size ? 0 : bytes, false);
        cases = read_cases_file(path, allow_special, &reading);
    }
    Progress solving(RAYSTEP_CHAPTER, "case", cases.size(), false);
    std::string out = "case\tmethod\tprecision\thit\tt\n";
    for (const Case& c : cases) {
        print_method_rows<float>(out, c, "float");
        print_method_rows<double>(out, c, "double");
        const Reference ref = reference_intersect(c);
        out += std::to_string(c.line) + "\treference\tbinary128\t" +
               (ref.hit ? "hit\t" + format("%.17g", double(ref.t)) : "miss\tnan") + "\n";
        solving.advance();
    }
    solving.clear();
    std::cout << out;
    return 0;
}
//! endregion

// Flags that would do nothing in the chosen mode are refused rather than silently ignored.
void refuse_unused_flags(int argc, char** argv, bool cases_mode)
{
    const std::vector<std::string> lab_only = {"--out", "--json", "--frames", "--size", "--family", "--quiet"};
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        const std::string name(arg.substr(0, arg.find('=')));
        if (cases_mode && std::find(lab_only.begin(), lab_only.end(), name) != lab_only.end())
            throw UsageError(name + " does nothing with 'cases FILE' (it prints its table on stdout)");
        if (!cases_mode && name == "--special")
            throw UsageError("--special does nothing without 'cases FILE'");
    }
}

// The report: the frame counters and time, the lab's size, each method's errors on the
// chapter-02 scene, and the figures the chapter's text names.
Report lab_report(const Options& options, const Counters& counters, const Timing& timing,
                  const std::vector<Family>& families, const std::vector<Row>& rows,
                  const std::vector<double>& worst, const std::vector<std::uint64_t>& wrong)
{
    Report report = start_report(RAYSTEP_CHAPTER, std::to_string(kMethodCount) +
                                 " intersection methods x float/double against binary128", options);
    counters.add_to(report);
    report_render_time(report, timing);
    std::size_t case_count = 0;
    for (const Family& f : families) case_count += f.cases.size();
    report.count("cases", "lab cases (" + std::to_string(families.size()) + " families)", case_count);
    for (int m = 0; m < kMethodCount; ++m) {
        const std::string name(kMethodNames[static_cast<std::size_t>(m)]);
        report.count("scene_wrong_pixels_" + name, "scene pixels wrong, " + name + " float",
                     wrong[static_cast<std::size_t>(m)]);
        report.number("scene_worst_ulps_" + name, "scene worst error, " + name + " float",
                      worst[static_cast<std::size_t>(m)], "ulps", 3);
    }
    for (const char* name : {"algebraic", "geometric", "robust", "robust_scaled"}) {
        const Row& r = find_row(rows, "far_unit", name, "float");
        report.number(std::string("far_unit_wrong_") + name, std::string("far_unit rays wrong, ") + name + " float",
                      100.0 * r.wrong_share(), "%", 3);
    }
    for (const char* name : {"robust", "robust_scaled"}) {
        const Row& r = find_row(rows, "extreme", name, "float");
        report.number(std::string("extreme_wrong_") + name, std::string("extreme rays wrong, ") + name + " float",
                      100.0 * r.wrong_share(), "%", 3);
    }
    const double robust_ns = find_row(rows, "scene", "robust", "float").ns_per_call;
    const double scaled_ns = find_row(rows, "scene", "robust_scaled", "float").ns_per_call;
    const double geometric_ns = find_row(rows, "scene", "geometric", "float").ns_per_call;
    report.measured("robust_ns", "robust float, scene rays", robust_ns, "ns per call");
    report.measured("robust_scaled_ns", "robust_scaled float, scene rays", scaled_ns, "ns per call");
    report.measured("geometric_ns", "geometric float, scene rays", geometric_ns, "ns per call");
    report.measured("robust_vs_geometric", "robust / geometric, float", robust_ns / geometric_ns, "x");
    report.measured("robust_scaled_vs_robust", "robust_scaled / robust, float", scaled_ns / robust_ns, "x");
    return report;
}

int run(int argc, char** argv)
{
    CommandLine cli(RAYSTEP_CHAPTER,
                    "Measures six ray-sphere intersections in float and double against a binary128\n"
                    "reference: error against run time per case family, the stiff scene, heat maps,\n"
                    "and a verdict. 'cases FILE' instead prints every method's answer for your own\n"
                    "rays (lines of ox oy oz dx dy dz cx cy cz r [tmin]; '#' starts a comment).");
    Options options;
    std::string family = "all";
    std::vector<std::string> choices = {"all", "none"};
    for (std::string_view name : kFamilyNames) choices.emplace_back(name);
    cli.add_string("--family", &family, "NAME",
                   "print the table for one case family only (all, none, or a family name)", choices);
    bool special = false;
    cli.add_switch("--special", &special,
                   "cases mode: accept NaN, infinity and values too large for a float");
    cli.allow_positionals("[cases FILE]", 2);
    if (!cli.parse(argc, argv, options)) return 0;
    if (!options.positionals.empty()) {
        if (options.positionals[0] != "cases" || options.positionals.size() != 2)
            throw UsageError("expected 'cases FILE', got '" + printable(options.positionals[0]) +
                             "' (see --help)");
        refuse_unused_flags(argc, argv, true);
        return run_cases(options.positionals[1], special);
    }
    refuse_unused_flags(argc, argv, false);
    std::vector<std::string> beside{"table.tsv", "plot.svg"};  // and each method's two pictures
    for (const std::string_view name : kMethodNames)
        beside.insert(beside.end(), {"scene-" + std::string(name) + ".png", "heat-" + std::string(name) + ".png"});
    check_outputs(options, {.beside = beside});

    // The lab: every family, every method, both precisions.
    std::vector<Family> families;
    std::vector<Row> rows;
    {
        Progress progress(RAYSTEP_CHAPTER, "references and sensitivities, family", kFamilyNames.size(),
                          options.quiet);
        families = make_families(3, &progress);
    }
    {
        Progress progress(RAYSTEP_CHAPTER, "judging and timing, family", families.size(), options.quiet);
        rows = run_lab(families, kTimedPasses, &progress);
    }

    // The pictures.
    const Camera camera{.width = options.width, .height = options.height};
    const DirectionTable table(camera);
    const Scene scene = chapter02_scene();
    const std::vector<Sphere> spheres = shapes_of<Sphere>(scene);
    std::vector<ExtraFile> extras;  // written with the main image by publish()
    std::vector<double> worst(kMethodCount);
    std::vector<std::uint64_t> wrong(kMethodCount);
    Image stiff(1, 1);
    {
        Progress progress(RAYSTEP_CHAPTER, "picture", 2 * kMethodCount + 2, options.quiet);
        const SceneAnswers answers = scene_reference(camera, table, scene);
        progress.advance();
        for (int m = 0; m < kMethodCount; ++m) {
            const std::string name(kMethodNames[static_cast<std::size_t>(m)]);
            extras.push_back(extra_png(options.out, "scene-" + name, scene_image(m, camera, table, scene)));
            progress.advance();
            extras.push_back(extra_png(options.out, "heat-" + name,
                                       heat_image(m, camera, table, scene, answers,
                                                  worst[static_cast<std::size_t>(m)],
                                                  wrong[static_cast<std::size_t>(m)])));
            progress.advance();
        }
        stiff = stiff_image(options.width, options.height);
    }
    extras.push_back({beside_out(options.out, "table.tsv"), table_tsv(rows)});
    extras.push_back({beside_out(options.out, "plot.svg"), error_time_svg(rows, families)});

    // The frame time the chapter reports: the chapter-02 scene with the robust form in float.
    Counters counters;
    const Timing timing = time_runs(options.frames, [&] {
        counters = Counters{};
        for (int y = 0; y < camera.height; ++y)
            for (int x = 0; x < camera.width; ++x) {
                ++counters.primary_rays;
                counters.intersection_tests += spheres.size();
                if (closest_with(kRobust, camera.eye, table.at(x, y), spheres).object >= 0)
                    ++counters.hits;
            }
    });

    Report report = lab_report(options, counters, timing, families, rows, worst, wrong);
    publish(options, stiff, report, extras);
    if (!options.quiet) std::cout << '\n' << verdict_text(rows, families);
    if (!options.quiet && family != "none") std::cout << '\n' << table_text(rows, family);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program(RAYSTEP_CHAPTER, [&] { return run(argc, argv); });
}
