// The chapter's table: each way of sampling, at each sample count, judged against the
// reference (chapters/08_antialiasing/image_error.hpp): rays, time, error. And what the
// table says about adaptive sampling: how many rays uniform sampling needs for its error.
#pragma once

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "chapters/08_antialiasing/image_error.hpp"
#include "chapters/08_antialiasing/methods_lab.hpp"

namespace raystep {

struct TableRow {
    Method method;
    double rays_per_pixel = 0.0;  // camera rays, averaged over the image
    double ms = 0.0;              // render time (measured: changes from run to run)
    ImageError error;
    ErrorFigures horizon;         // over the far floor alone (horizon_mask)
    Image image{1, 1};            // kept for the crops
};

//! region table_methods
// short: one ray, 4 and 16 on a grid and stratified, adaptive, and both with the filtered
// checker. long: also 64 samples, Halton, and stratified-16 with the filtered checker.
inline std::vector<Method> table_methods(bool long_table)
{
    std::vector<Method> methods{{"grid", 1}};
    std::vector<std::string> patterns{"grid", "stratified"};
    std::vector<int> counts{4, 16};
    if (long_table) {
        patterns.push_back("halton");
        counts.push_back(64);
    }
    for (const std::string& p : patterns)
        for (int n : counts) methods.push_back({p, n});
    methods.push_back({"adaptive", 1});
    methods.push_back({"grid", 1, true});
    if (long_table) methods.push_back({"stratified", 16, true});
    methods.push_back({"adaptive", 1, true});
    return methods;
}
//! endregion

inline TableRow table_row(const Method& method, Rendered&& rendered, const Image& reference,
                          const std::vector<bool>& edges, const std::vector<bool>& horizon)
{
    const double pixels = static_cast<double>(rendered.image.width()) * rendered.image.height();
    const ErrorFigures far = image_error(rendered.image, reference, horizon).edges;  // the masked part
    return {method, static_cast<double>(rendered.tally.primary_rays) / pixels,
            rendered.ms, image_error(rendered.image, reference, edges), far, std::move(rendered.image)};
}

inline const TableRow* find_row(const std::vector<TableRow>& rows, const std::string& label, int samples)
{
    for (const TableRow& row : rows)
        if (row.method.label() == label && (row.method.sampling == "adaptive" || row.method.samples == samples))
            return &row;
    return nullptr;
}

//! region equal_error
// The rays a pixel uniform stratified sampling (its one-ray row: the pixel centre) would need
// for `rmse`: on a log-log scale error falls along a straight line between table rows, so
// the line through the two rows that bracket `rmse` (or the last two, past the end) is read.
struct EqualError {
    double rays_per_pixel = 0.0;
    bool extrapolated = false;
};

inline std::optional<EqualError> uniform_rays_for(const std::vector<TableRow>& rows, double rmse)
{
    std::vector<const TableRow*> line{find_row(rows, "grid", 1)};
    for (int n : {4, 16, 64})
        if (const TableRow* row = find_row(rows, "stratified", n)) line.push_back(row);
    if (line.size() < 2 || line[0] == nullptr || !(rmse > 0.0)) return std::nullopt;
    std::size_t i = 1;
    while (i + 1 < line.size() && line[i]->error.all.rmse > rmse) ++i;
    const double x0 = std::log(line[i - 1]->rays_per_pixel), x1 = std::log(line[i]->rays_per_pixel);
    const double y0 = std::log(line[i - 1]->error.all.rmse), y1 = std::log(line[i]->error.all.rmse);
    if (y0 == y1) return std::nullopt;
    const double x = x0 + (std::log(rmse) - y0) * (x1 - x0) / (y1 - y0);
    return EqualError{std::exp(x), rmse < line.back()->error.all.rmse || rmse > line.front()->error.all.rmse};
}
//! endregion

inline std::string table_header()
{
    return "  method            spp  rays/px   RMSE   max  off>1   edge RMSE  max  off>1     time";
}

// One line of the table; the time comes last, after the "~" that marks measured figures.
inline std::string table_line(const TableRow& row)
{
    const std::string spp = row.method.sampling == "adaptive" ? "-" : std::to_string(row.method.samples);
    char line[200];
    std::snprintf(line, sizeof line, "  %-15s %4s %8.2f %6.2f %5d %5.1f%% %11.2f %4d %5.1f%%   ~ %.0f ms",
                  row.method.label().c_str(), spp.c_str(), row.rays_per_pixel, row.error.all.rmse,
                  row.error.all.max, 100.0 * row.error.all.share_off, row.error.edges.rmse,
                  row.error.edges.max, 100.0 * row.error.edges.share_off, row.ms);
    return line;
}

}  // namespace raystep
