// The chapter's table: each way of sampling, at each sample count, rendered in turn and
// judged against the reference (chapters/09_antialiasing/image_error.hpp): rays, time, error.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "chapters/09_antialiasing/image_error.hpp"
#include "common/image/image.hpp"

namespace raystep {

struct TableRow {
    std::string method;   // "grid", "stratified", "halton", "adaptive", ...
    int samples = 0;      // samples a pixel (for adaptive: the most a pixel may get)
    double rays_per_pixel = 0.0;  // camera rays, averaged over the image
    double ms = 0.0;      // render time (measured: changes from run to run)
    ImageError error;
};

inline std::string table_header()
{
    return "  method         spp  rays/px   RMSE   max  off>1   edge RMSE  max  off>1     time";
}

// One line of the table; the time comes last, after the "~" that marks measured figures.
inline std::string table_line(const TableRow& row)
{
    char line[200];
    std::snprintf(line, sizeof line, "  %-12s %5d %8.2f %6.2f %5d %5.1f%% %11.2f %4d %5.1f%%   ~ %.0f ms",
                  row.method.c_str(), row.samples, row.rays_per_pixel, row.error.all.rmse,
                  row.error.all.max, 100.0 * row.error.all.share_off, row.error.edges.rmse,
                  row.error.edges.max, 100.0 * row.error.edges.share_off, row.ms);
    return line;
}

}  // namespace raystep
