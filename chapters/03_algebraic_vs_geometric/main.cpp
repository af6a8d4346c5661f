// Chapter 03: algebraic vs geometric, the precision lab. Five ray-sphere intersections (the
// textbook quadratic, its half-b form, the seed's geometric steps, the robust discriminant
// alone, and the robust form of Ray Tracing Gems ch. 7) in float and double, against a
// binary128 reference: case families, error against run time, the stiff scene, heat maps.
// `cases FILE` runs the learner's own rays. docs/03-algebraic-vs-geometric.md reads all this.
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "chapters/02_closest_hit/closest_hit.hpp"
#include "chapters/03_algebraic_vs_geometric/cases.hpp"
#include "chapters/03_algebraic_vs_geometric/lab.hpp"
#include "chapters/03_algebraic_vs_geometric/pictures.hpp"
#include "common/shell/atomic_file.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/program.hpp"
#include "common/shell/publish.hpp"
#include "common/shell/timing.hpp"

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
    const vec3_t<T> o(c.origin), d(c.direction), center(c.center);
    for (int m = 0; m < kMethodCount; ++m) {
        const std::optional<T> t = intersect_with<T>(m, o, d, center, static_cast<T>(c.radius),
                                                     static_cast<T>(c.tmin));
        out += std::to_string(c.line) + "\t" + std::string(kMethodNames[static_cast<std::size_t>(m)]) +
               "\t" + precision + "\t" + (t ? "hit\t" + format("%.17g", double(*t)) : "miss\tnan") + "\n";
    }
}

int run_cases(const std::string& path, bool allow_special)
{
    const std::vector<Case> cases = read_cases_file(path, allow_special);
    std::string out = "case\tmethod\tprecision\thit\tt\n";
    for (const Case& c : cases) {
        print_method_rows<float>(out, c, "float");
        print_method_rows<double>(out, c, "double");
        const Reference ref = reference_intersect(c);
        out += std::to_string(c.line) + "\treference\tbinary128\t" +
               (ref.hit ? "hit\t" + format("%.17g", double(ref.t)) : "miss\tnan") + "\n";
    }
    std::cout << out;
    return 0;
}
//! endregion

// ---- The table, as text (timings after a "~") and as TSV.
std::string table_text(const std::vector<Row>& rows, const std::string& family)
{
    std::string s = "family      method             prec    cases fragile  wrong  median_rel    max_rel  med_ulps  ns/call\n";
    for (const Row& r : rows) {
        if (family != "all" && r.family != family) continue;
        char line[256];
        std::snprintf(line, sizeof line, "%-11s %-18s %-6s %6d %7d %5.1f%% %11.2e %10.2e %9.3g  ~ %.1f\n",
                      r.family.c_str(), r.method.c_str(), r.precision.c_str(), r.cases, r.fragile,
                      100.0 * r.wrong_share(), r.median_relative, r.max_relative, r.median_ulps,
                      r.ns_per_call);
        s += line;
    }
    return s;
}

std::string table_tsv(const std::vector<Row>& rows)
{
    std::string s = "family\tmethod\tprecision\tcases\tfragile\twrong\twrong_share\tmeasured\t"
                    "median_relative\tmax_relative\tmedian_ulps\tns_per_call\n";
    for (const Row& r : rows) {
        char line[512];
        std::snprintf(line, sizeof line, "%s\t%s\t%s\t%d\t%d\t%d\t%.6g\t%d\t%.6g\t%.6g\t%.6g\t%.4g\n",
                      r.family.c_str(), r.method.c_str(), r.precision.c_str(), r.cases, r.fragile,
                      r.wrong, r.wrong_share(), r.measured, r.median_relative, r.max_relative,
                      r.median_ulps, r.ns_per_call);
        s += line;
    }
    return s;
}

const Row& find_row(const std::vector<Row>& rows, const std::string& family, const std::string& method,
                    const std::string& precision)
{
    for (const Row& r : rows)
        if (r.family == family && r.method == method && r.precision == precision) return r;
    throw std::logic_error("no row " + family + "/" + method + "/" + precision);
}

int run(int argc, char** argv)
{
    CommandLine cli(RAYSTEP_CHAPTER,
                    "Measures five ray-sphere intersections in float and double against a binary128\n"
                    "reference: error against run time per case family, the stiff scene, heat maps.\n"
                    "'cases FILE' instead prints every method's answer for your own rays (lines of\n"
                    "ox oy oz dx dy dz cx cy cz r [tmin]; '#' starts a comment).");
    Options options;
    std::string family = "all";
    std::vector<std::string> choices = {"all", "none"};
    for (const char* name : {"scene", "far_unit", "rtg_ortho", "tiny", "ground", "grazing", "surface",
                             "inside", "behind", "non_unit", "translated", "extreme", "special"})
        choices.emplace_back(name);
    cli.add_string("--family", &family, "NAME",
                   "print the table for one case family only (all, none, or a family name)", choices);
    bool special = false;
    cli.add_switch("--special", &special,
                   "cases mode: accept NaN, infinity and values too large for a float");
    cli.allow_positionals("[cases FILE]", 2);
    if (!cli.parse(argc, argv, options)) return 0;
    if (!options.positionals.empty()) {
        if (options.positionals[0] != "cases" || options.positionals.size() != 2)
            throw UsageError("expected 'cases FILE', got '" + options.positionals[0] + "' (see --help)");
        return run_cases(options.positionals[1], special);
    }

    // The lab: every family, every method, both precisions.
    const std::vector<Family> families = make_families();
    const std::vector<Row> rows = run_lab(families, kTimedPasses);

    // The pictures.
    const Camera camera{.width = options.width, .height = options.height};
    const DirectionTable table(camera);
    const FlatScene scene = chapter02_scene();
    const SceneAnswers answers = scene_reference(camera, table, scene);
    std::vector<ExtraFile> extras;  // written with the main image by publish()
    std::vector<double> worst(kMethodCount);
    std::vector<std::uint64_t> wrong(kMethodCount);
    for (int m = 0; m < kMethodCount; ++m) {
        const std::string name(kMethodNames[static_cast<std::size_t>(m)]);
        extras.push_back(extra_png(options.out, "scene-" + name, scene_image(m, camera, table, scene)));
        extras.push_back(extra_png(options.out, "heat-" + name,
                                   heat_image(m, camera, table, scene, answers,
                                              worst[static_cast<std::size_t>(m)],
                                              wrong[static_cast<std::size_t>(m)])));
    }
    const Image stiff = stiff_image(options.width, options.height);
    extras.push_back({extra_image_path(options.out, "table", "tsv"), table_tsv(rows)});
    extras.push_back({extra_image_path(options.out, "plot", "svg"), error_time_svg(rows, families)});

    // The frame time the chapter reports: the chapter-02 scene with the robust form in float.
    Counters counters;
    const Timing timing = time_runs(options.frames, [&] {
        counters = Counters{};
        for (int y = 0; y < camera.height; ++y)
            for (int x = 0; x < camera.width; ++x) {
                ++counters.primary_rays;
                counters.intersection_tests += scene.spheres.size();
                if (closest_with(kRobust, camera.eye, table.at(x, y), scene.spheres).object >= 0)
                    ++counters.hits;
            }
    });

    Report report = start_report(RAYSTEP_CHAPTER,
                                 "5 intersection methods x float/double against binary128", options);
    counters.add_to(report);
    report_render_time(report, timing);
    std::size_t case_count = 0;
    for (const Family& f : families) case_count += f.cases.size();
    report.count("cases", "lab cases (13 families)", case_count);
    for (int m = 0; m < kMethodCount; ++m) {
        const std::string name(kMethodNames[static_cast<std::size_t>(m)]);
        report.count("scene_wrong_pixels_" + name, "scene pixels wrong, " + name + " float",
                     wrong[static_cast<std::size_t>(m)]);
        report.number("scene_worst_ulps_" + name, "scene worst error, " + name + " float",
                      worst[static_cast<std::size_t>(m)], "ulps", 3);
    }
    for (const char* name : {"algebraic", "geometric", "robust"}) {
        const Row& r = find_row(rows, "far_unit", name, "float");
        report.number(std::string("far_unit_wrong_") + name, std::string("far_unit rays wrong, ") + name + " float",
                      100.0 * r.wrong_share(), "%", 3);
    }
    const double robust_ns = find_row(rows, "scene", "robust", "float").ns_per_call;
    const double geometric_ns = find_row(rows, "scene", "geometric", "float").ns_per_call;
    report.measured("robust_ns", "robust float, scene rays", robust_ns, "ns per call");
    report.measured("geometric_ns", "geometric float, scene rays", geometric_ns, "ns per call");
    report.measured("robust_vs_geometric", "robust / geometric, float", robust_ns / geometric_ns, "x");
    publish(options, stiff, report, extras);
    if (!options.quiet && family != "none") std::cout << '\n' << table_text(rows, family);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program(RAYSTEP_CHAPTER, [&] { return run(argc, argv); });
}
