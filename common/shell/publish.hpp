// The end of every chapter's run: the render time in the report, the image on disk, the JSON
// beside it, and the report on stdout.
#pragma once

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/shell/cli.hpp"
#include "common/shell/extra_image.hpp"
#include "common/image/image.hpp"
#include "common/shell/report.hpp"
#include "common/shell/timing.hpp"

namespace raystep {

inline std::string size_text(int width, int height)
{
    return std::to_string(width) + "x" + std::to_string(height);
}

// The first rows of every report: what was drawn, and at what size.
inline Report start_report(const std::string& chapter, const std::string& what,
                           const Options& options)
{
    Report report(chapter);
    report.heading(chapter + ": " + what);
    report.count("width", "width", static_cast<std::uint64_t>(options.width));
    report.count("height", "height", static_cast<std::uint64_t>(options.height));
    return report;
}

inline void report_render_time(Report& report, const Timing& timing)
{
    report.count("frames", "frames rendered", static_cast<std::uint64_t>(timing.runs));
    report.measured("median_ms", "render time, median", timing.median_ms, "ms");
    report.measured("min_ms", "render time, best", timing.min_ms, "ms");
}

// Stages the image, the extra files and the JSON (common/shell/atomic_file.hpp), then puts them all
// in place, then prints the report: a failure in any write stops the program before it claims
// success, and leaves none of them behind (a new image beside a missing JSON would look like
// success). The main image is staged first, so an unwritable --out is the error reported.
inline void publish(const Options& options, const Image& image, Report& report,
                    const std::vector<ExtraFile>& extras = {})
{
    StagedFile png(options.out, encode_png(image, options.out));
    report.text("image", "image written", options.out + " (" +
                                              size_text(image.width(), image.height()) + ")");
    std::vector<std::unique_ptr<StagedFile>> staged;
    for (const ExtraFile& extra : extras) {
        staged.push_back(std::make_unique<StagedFile>(extra.path, extra.bytes));
        report.text("", "also written", extra.path);
    }
    std::optional<StagedFile> json;
    if (!options.json.empty()) json.emplace(options.json, report.json());
    png.commit();
    for (auto& file : staged) file->commit();
    if (json) json->commit();
    if (!options.quiet) report.print(std::cout);
}

}  // namespace raystep
