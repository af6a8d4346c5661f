// The precision lab: every method of the list in float and double over every case family,
// judged against the reference and timed, as rows of one table; the table as text and TSV,
// and the verdict the chapter opens with. docs/03-algebraic-vs-geometric.md reads all this.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "chapters/03_algebraic_vs_geometric/families_lab.hpp"
#include "chapters/03_algebraic_vs_geometric/judging_lab.hpp"
#include "chapters/03_algebraic_vs_geometric/methods.hpp"
#include "chapters/03_algebraic_vs_geometric/timing_lab.hpp"
#include "common/shell/progress.hpp"

namespace raystep {

// Every family x method x precision: for each family, its rows for every method in float,
// then in double. passes = 0 skips the timing (the tests). `progress`, if given, advances by
// one per family.
inline std::vector<Row> run_lab(const std::vector<Family>& families, int passes,
                                Progress* progress = nullptr)
{
    std::vector<Row> rows;
    for (const Family& family : families) {
        if (progress) progress->advance();
        if (family.cases.empty()) continue;
        const std::size_t first = rows.size();
        const Inputs<float> f = inputs_in<float>(family.cases);
        const Inputs<double> d = inputs_in<double>(family.cases);
        for_each_method([&](const auto& m, int) { rows.push_back(evaluate(family.cases, f, m.name, m.intersect)); });
        for_each_method([&](const auto& m, int) { rows.push_back(evaluate(family.cases, d, m.name, m.intersect)); });
        for (std::size_t i = first; i < rows.size(); ++i) rows[i].family = family.name;
        if (passes > 0) time_family(family.cases, passes, &rows[first]);
    }
    return rows;
}

inline const Row& find_row(const std::vector<Row>& rows, const std::string& family,
                           std::string_view method, const std::string& precision)
{
    for (const Row& r : rows)
        if (r.family == family && r.method == method && r.precision == precision) return r;
    throw std::logic_error("no row " + family + "/" + std::string(method) + "/" + precision);
}

// ---- The table, as text (timings after a "~") and as TSV.
inline std::string table_text(const std::vector<Row>& rows, const std::string& family)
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

inline std::string table_tsv(const std::vector<Row>& rows)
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

// ---- The verdict, in float (what the later chapters render in). Its words rest on the error
// figures, which are the same on every run; the times are printed after a "~", as measured
// (and unpadded: a docs check masks the numbers, not the spaces around them), and no word
// depends on which of two close times came out ahead.
//! region verdict
inline std::string verdict_text(const std::vector<Row>& rows, const std::vector<Family>& families)
{
    std::string s = "verdict, float: rays wrong and median error (the same every run), ns per call (~, this run)\n";
    s += "  method             scene: wrong  med_ulps   far_unit: wrong  med_ulps   ns/call (scene, far_unit)\n";
    char line[256];
    for (std::string_view method : kMethodNames) {
        const Row& scene = find_row(rows, "scene", method, "float");
        const Row& far = find_row(rows, "far_unit", method, "float");
        std::snprintf(line, sizeof line, "  %-18s %12.1f%% %9.3g %16.1f%% %9.3g   ~ %.1f, %.1f\n",
                      std::string(method).c_str(), 100.0 * scene.wrong_share(), scene.median_ulps,
                      100.0 * far.wrong_share(), far.median_ulps, scene.ns_per_call, far.ns_per_call);
        s += line;
    }
    s += "  families with any ray wrong:\n";
    for (std::string_view method : kMethodNames) {
        int bad = 0;
        const Row* worst = nullptr;
        for (const Family& f : families) {
            const Row& r = find_row(rows, f.name, method, "float");
            bad += r.wrong > 0;
            if (r.wrong > 0 && (!worst || r.wrong_share() > worst->wrong_share())) worst = &r;
        }
        std::snprintf(line, sizeof line, "    %-18s %2d of %zu", std::string(method).c_str(), bad, families.size());
        s += line;
        if (worst) {
            std::snprintf(line, sizeof line, " (worst: %s, %.1f %%)", worst->family.c_str(), 100.0 * worst->wrong_share());
            s += line;
        }
        s += "\n";
    }
    // The methods by rays wrong over every family: the most accurate first (a stable sort keeps
    // the list's order between equals).
    std::vector<std::pair<int, std::string_view>> ranked;
    int total = 0;
    for (const Family& f : families) total += static_cast<int>(f.cases.size());
    for (std::string_view method : kMethodNames) {
        int wrong = 0;
        for (const Family& f : families) wrong += find_row(rows, f.name, method, "float").wrong;
        ranked.emplace_back(wrong, method);
    }
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    s += "  rays wrong of " + std::to_string(total) + ", fewest first:";
    for (const auto& [wrong, method] : ranked) {
        // Appended piece by piece: " " + std::string makes g++ 12 warn falsely (-Wrestrict,
        // GCC bug 105651), which -Werror turns into a failed build.
        s += ' ';
        s += method;
        s += ' ';
        s += std::to_string(wrong);
        s += ',';
    }
    s.back() = '\n';
    const Row& geometric = find_row(rows, "scene", "geometric", "float");
    s += "  time / geometric's, scene rays:";
    for (std::string_view method : kMethodNames) {
        if (method == "geometric") continue;
        std::snprintf(line, sizeof line, " %s ~ %.2f", std::string(method).c_str(),
                      find_row(rows, "scene", method, "float").ns_per_call / geometric.ns_per_call);
        s += line;
    }
    int faster = 0;
    for (const Family& f : families)
        faster += find_row(rows, f.name, "algebraic", "float").ns_per_call <
                  find_row(rows, f.name, "geometric", "float").ns_per_call;
    std::snprintf(line, sizeof line, "\n  families where algebraic is faster than geometric: ~ %d of %zu\n",
                  faster, families.size());
    return s + line;
}
//! endregion

}  // namespace raystep
