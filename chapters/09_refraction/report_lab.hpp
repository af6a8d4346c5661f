// Chapter 09's report: the rays of each kind and depth, Fresnel exact against Schlick (over the
// angle, and on the image against its cost), the precision of cos^2(theta_t) near the critical
// angle, and the spawn trials of transmitted rays. What is measured lives in precision_lab.hpp
// and spawn_lab.hpp; this file runs it and prints it.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "chapters/09_refraction/precision_lab.hpp"
#include "chapters/09_refraction/refraction.hpp"
#include "chapters/09_refraction/spawn_lab.hpp"
#include "common/image/compare.hpp"
#include "common/image/image.hpp"
#include "common/shell/report.hpp"

namespace raystep {

inline constexpr float kGlassToAir = 1.5f;  // eta for light leaving glass into air

inline std::string percent(std::uint64_t part, std::uint64_t whole)
{
    return Report::format(whole ? 100.0 * double(part) / double(whole) : 0.0, 3) + " %";
}

inline void report_glass_counts(Report& report, const Counters& t, int max_depth)
{
    report.count("fresnel_terms", "transparent surfaces shaded (Fresnel terms)", t.fresnel_terms);
    report.count("total_internal_reflections", "total internal reflections", t.total_internal_reflections);
    report.heading("rays traced at each depth (0: primary), and how many of them were transmitted");
    for (int d = 0; d <= max_depth; ++d) {
        const std::size_t i = static_cast<std::size_t>(d);
        report.text("", "depth " + std::to_string(d),
                    Report::grouped(t.per_depth[i]) + " rays, " +
                        Report::grouped(t.refraction_rays[i]) + " transmitted");
        report.json_only("rays_depth_" + std::to_string(d), double(t.per_depth[i]));
        report.json_only("refraction_rays_depth_" + std::to_string(d), double(t.refraction_rays[i]));
    }
}

// The cost of one Fresnel term, each form: a million cosines, in and out of glass, timed in
// turn five times (the machine is shared: the medians, and their ratio, are what to read).
struct FresnelTimes {
    double exact_ns = 0.0;
    double schlick_ns = 0.0;
};

inline FresnelTimes time_fresnel()
{
    constexpr int kCalls = 1 << 20;
    std::vector<float> cosines(kCalls);
    for (int i = 0; i < kCalls; ++i) cosines[std::size_t(i)] = float(i) / float(kCalls);
    volatile float sink = 0.0f;  // keeps the loops from being optimised away
    auto ns_per_call = [&](float (*f)(float, float, float)) {
        Stopwatch watch;
        float sum = 0.0f;
        for (const float c : cosines) sum += f(1.0f, 1.5f, c) + f(1.5f, 1.0f, c);
        sink = sink + sum;
        return watch.elapsed_ms() * 1e6 / (2.0 * kCalls);
    };
    std::vector<double> exact, schlick;
    for (int round = 0; round < 5; ++round) {
        exact.push_back(ns_per_call(fresnel_exact));
        schlick.push_back(ns_per_call(fresnel_schlick));
    }
    return {median(exact), median(schlick)};
}

// The two images of one scene, exact Fresnel and Schlick's: how many pixels differ, by how
// many levels at most, and what each cost: the whole frame, one term, and the frame's terms.
inline void report_fresnel_comparison(Report& report, const std::string& drawn_model, const Image& drawn,
                                      const Timing& drawn_time, const Image& other, const Timing& other_time,
                                      std::uint64_t fresnel_terms, const FresnelTimes& cost)
{
    const PixelDifferences d = compare_pixels(drawn, other);
    const bool exact_drawn = drawn_model == "exact";
    const Timing& exact = exact_drawn ? drawn_time : other_time;
    const Timing& schlick = exact_drawn ? other_time : drawn_time;
    report.heading("the image with Fresnel exact against Schlick");
    report.text("fresnel_pixels_differing", "pixels differing",
                percent(d.differing, std::uint64_t(drawn.width()) * std::uint64_t(drawn.height())));
    report.count("fresnel_largest_difference", "largest difference, sRGB levels", std::uint64_t(d.largest));
    report.measured("fresnel_exact_ms", "render time, exact", exact.median_ms, "ms");
    report.measured("fresnel_schlick_ms", "render time, Schlick", schlick.median_ms, "ms");
    report.measured("fresnel_exact_ns", "one Fresnel term, exact", cost.exact_ns, "ns");
    report.measured("fresnel_schlick_ns", "one Fresnel term, Schlick", cost.schlick_ns, "ns");
    report.measured("fresnel_extra_ms", "exact's extra time, this frame's terms",
                    double(fresnel_terms) * (cost.exact_ns - cost.schlick_ns) * 1e-6, "ms");
}

struct LabFigures {
    std::vector<std::array<double, 5>> cos_errors;  // one row per delta of kDeltas
    std::vector<RefractSpawnStats> spawns;          // one row per radius of kSpawnRadii
    FresnelTimes fresnel_times;
};

inline constexpr std::array<double, 4> kDeltas{1e-1, 1e-3, 1e-5, 1e-6};
inline constexpr std::array<double, 6> kSpawnRadii{1e-4, 1e-3, 1.0, 1e2, 1e4, 1e6};

inline LabFigures run_labs()
{
    LabFigures f;
    for (const double delta : kDeltas) f.cos_errors.push_back(worst_cos_t2_error(kGlassToAir, delta));
    for (const double r : kSpawnRadii)
        f.spawns.push_back(refract_spawn_trials(10, 20, r, r, 100.0 * r, 100.0 * r, 100, 1.5f));
    f.fresnel_times = time_fresnel();
    return f;
}

inline void report_labs(Report& report, const LabFigures& f)
{
    report.heading("Fresnel reflectance, exact and Schlick's, air to glass (1.0 to 1.5) and back");
    for (const double degrees : {0.0, 30.0, 60.0, 80.0, 89.0}) {
        const float c = static_cast<float>(std::cos(degrees * M_PI / 180.0));
        const std::string a = Report::format(degrees, 3);
        report.text("fresnel_in_" + a, "into glass at " + a + " degrees",
                    Report::format(fresnel_exact(1.0f, 1.5f, c), 4) + " exact, " +
                        Report::format(fresnel_schlick(1.0f, 1.5f, c), 4) + " Schlick");
    }
    for (const double degrees : {0.0, 30.0, 40.0, 41.5, 41.8}) {
        const float c = static_cast<float>(std::cos(degrees * M_PI / 180.0));
        const std::string a = Report::format(degrees, 3);
        report.text("fresnel_out_" + a, "out of glass at " + a + " degrees",
                    Report::format(fresnel_exact(1.5f, 1.0f, c), 4) + " exact, " +
                        Report::format(fresnel_schlick(1.5f, 1.0f, c), 4) + " Schlick");
    }
    for (const bool into : {true, false}) {
        const float n1 = into ? 1.0f : 1.5f, n2 = into ? 1.5f : 1.0f;
        double gap = 0.0, at = 0.0;
        for (int i = 0; i <= 90000; ++i) {  // every thousandth of a degree
            const float c = static_cast<float>(std::cos(i * M_PI / 180000.0));
            const double g = std::abs(double(fresnel_exact(n1, n2, c)) - double(fresnel_schlick(n1, n2, c)));
            if (g > gap) gap = g, at = i / 1000.0;
        }
        report.text(into ? "fresnel_gap_in" : "fresnel_gap_out",
                    std::string("largest gap, ") + (into ? "into" : "out of") + " glass",
                    Report::format(gap, 3) + " at " + Report::format(at, 4) + " degrees");
    }
    report.heading("cos^2(theta_t), glass to air: worst relative error in units of 2^-24, at angles");
    report.heading("delta to 2 delta below the critical angle (41.81 degrees)");
    for (std::size_t i = 0; i < kDeltas.size(); ++i) {
        std::string row;
        for (std::size_t k = 0; k < 5; ++k)
            row += std::string(k ? ", " : "") + cos_forms()[k].name + " " + Report::format(f.cos_errors[i][k], 2);
        report.text("", "delta " + Report::format(kDeltas[i], 1) + " rad", row);
        for (std::size_t k = 0; k < 5; ++k)
            report.json_only(std::string("cos_error_") + cos_forms()[k].name + "_" + Report::format(kDeltas[i], 1),
                             f.cos_errors[i][k]);
    }
    report.heading("transmitted rays on glass spheres of radius r, centres 100 r away, in and out");
    report.heading("(failures: the own surface found again, or a ray going in that misses the far side;");
    report.heading("fixed epsilon " + Report::format(kFixedEpsilon, 3) + ")");
    for (std::size_t i = 0; i < kSpawnRadii.size(); ++i) {
        const RefractSpawnStats& s = f.spawns[i];
        const std::string tag = "r = " + Report::format(kSpawnRadii[i], 1) + ": ";
        const std::string key = "refract_r" + Report::format(kSpawnRadii[i], 1);
        report.text(key, tag + Report::grouped(s.rays) + " rays, failed",
                    "raw " + percent(s.naive_failures, s.rays) + ", epsilon " +
                        percent(s.epsilon_failures, s.rays) + ", offset " + percent(s.offset_failures, s.rays));
    }
}

}  // namespace raystep
