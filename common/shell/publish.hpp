// The end of every chapter's run: the render time in the report, the image on disk, the JSON
// beside it, and the report on stdout.
// Introduced in chapter 01.
#pragma once

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/shell/atomic_file.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/extra_image.hpp"
#include "common/shell/output_path.hpp"
#include "common/image/image.hpp"
#include "common/shell/png.hpp"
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

// Every file a run writes, as messages name them: the image, each extra file, the JSON.
inline std::vector<NamedOutput> outputs_of(const Options& options,
                                          const std::vector<ExtraFile>& extras)
{
    std::vector<NamedOutput> outputs{{"--out", options.out}};
    for (const ExtraFile& extra : extras)
        outputs.push_back({"written beside --out", extra.path});
    if (!options.json.empty()) outputs.push_back({"--json", options.json});
    return outputs;
}

// Checks where every file goes (two names for one file is an error: the second would
// replace the first), stages the image, the extra files and the JSON
// (common/shell/atomic_file.hpp), then puts them all in place at once, then prints the
// report: a failure in any write stops the program before it claims success, and leaves
// every earlier file as it was (a new image beside a missing JSON would look like success).
// The main image is staged first, so an unwritable --out is the error reported.
inline void publish(const Options& options, const Image& image, Report& report,
                    const std::vector<ExtraFile>& extras = {})
{
    std::vector<OutputTarget> targets = resolve_outputs(outputs_of(options, extras));
    std::vector<std::unique_ptr<StagedFile>> staged;
    staged.push_back(std::make_unique<StagedFile>(std::move(targets[0]),
                                                  encode_png(image, options.out)));
    report.text("image", "image written", options.out + " (" +
                                              size_text(image.width(), image.height()) + ")");
    for (std::size_t i = 0; i < extras.size(); ++i) {
        staged.push_back(std::make_unique<StagedFile>(std::move(targets[i + 1]), extras[i].bytes));
        report.text("", "also written", extras[i].path);
    }
    if (!options.json.empty())
        staged.push_back(std::make_unique<StagedFile>(std::move(targets.back()), report.json()));
    std::vector<StagedFile*> files;
    files.reserve(staged.size());
    for (auto& file : staged) files.push_back(file.get());
    commit_all(files);
    if (!options.quiet) report.print(std::cout);
}

}  // namespace raystep
