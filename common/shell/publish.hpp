// The two ends of every chapter's run around its work: check_outputs, before it, finds where
// every file the mode writes goes (common/shell/output_path.hpp), so that a bad output path
// costs no render; publish, after it, puts the render time in the report, writes the image
// (encoded as PNG in memory), the files beside it and the JSON together
// (common/shell/atomic_file.hpp), then prints the report: a failure in any write stops the
// program before it claims success.
// Introduced in chapter 01.
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <iostream>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include <stb/stb_image_write.h>

#include "common/image/image.hpp"
#include "common/shell/atomic_file.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/output_path.hpp"
#include "common/shell/program.hpp"
#include "common/shell/report.hpp"

namespace raystep {

// The PNG file's bytes (stb_image_write), encoded in memory, so nothing touches the disk
// until the whole file exists.
inline std::string encode_png(const Image& image)
{
    std::string png;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                                   static_cast<std::size_t>(size));
    };
    // The arguments are always valid here, so stb fails only when an allocation does: out
    // of memory, which run_program (common/shell/program.hpp) names as such.
    if (!stbi_write_png_to_func(append, &png, image.width(), image.height(), 3,
                                image.bytes().data(), image.width() * 3))
        throw std::bad_alloc();
    return png;
}

// The files a chapter writes beside its main image: for --out DIR/NAME.png, DIR/NAME-WHAT.EXT
// (the image test compares every docs/images/NAME-*.png too). A chapter names them before
// its work (check_outputs, below) and hands their bytes to publish(), which writes them with
// the main image and the JSON.
// DIR/NAME.png and "linear.png" -> DIR/NAME-linear.png (a --out without .png keeps its name).
inline std::string beside_out(const std::string& out, const std::string& what)
{
    const std::string png = ".png";
    const bool has_png = out.size() >= png.size() && out.compare(out.size() - png.size(), png.size(), png) == 0;
    return (has_png ? out.substr(0, out.size() - png.size()) : out) + "-" + what;
}

struct ExtraFile {
    std::string path;
    std::string bytes;
};

inline ExtraFile extra_png(const std::string& out, const std::string& what, const Image& image)
{
    const std::string path = beside_out(out, what + ".png");
    return {path, encode_png(image)};
}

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

// Hands over the bytes for the output at `path`, which check_outputs must have found.
inline void give(const Options& options, const std::string& path, std::string bytes)
{
    if (!options.plan) throw std::logic_error("publish() without check_outputs() before the work");
    for (Output& o : *options.plan)
        if (o.name.path == path && !o.wanted) {
            o.bytes = std::move(bytes);
            o.wanted = true;
            return;
        }
    throw std::logic_error("'" + printable(path) + "' was not among the outputs checked before the work");
}

inline const std::string kBesideOut = "written beside --out";

// What a mode writes: the image (--out, or NAME.png), and files beside it ("linear.png" is
// NAME-linear.png for --out NAME.png); the output flags given (--json, --plot) always.
struct Writes {
    bool image = true;
    std::vector<std::string> beside = {};
};

// Finds, before any work, where every output goes; throws IoError for one that cannot be
// written, UsageError for two that are one place under two names (the second would replace
// the first) or for files beside an --out that is not a file.
inline void check_outputs(Options& options, const Writes& writes = {})
{
    std::vector<NamedOutput> named;
    if (writes.image) named.push_back({"--out", options.out});
    for (const std::string& what : writes.beside) named.push_back({kBesideOut, beside_out(options.out, what)});
    named.insert(named.end(), options.outputs.begin(), options.outputs.end());
    auto plan = std::make_shared<std::vector<Output>>();
    struct stat stdout_st {};
    const bool stdout_open = ::fstat(STDOUT_FILENO, &stdout_st) == 0;
    for (const NamedOutput& output : named) {
        if (output.role == kBesideOut && !plan->front().target.is_file())
            throw UsageError("--out '" + printable(options.out) + "' is not a file, so '" + printable(output.path) +
                             "' cannot be written beside it");
        Target t = resolve_output(output.path);
        for (const Output& earlier : *plan)
            if (t.same_place_as(earlier.target))
                throw UsageError(output.describe() + " is the same file as " + earlier.name.describe());
        if (!t.is_file() && stdout_open && t.device == stdout_st.st_dev && t.inode == stdout_st.st_ino)
            g_report_muted.store(true);
        plan->push_back({output, std::move(t), "", false});
    }
    options.plan = std::move(plan);
}

// The JSON, if asked for, and every file given so far, put in place; then the report printed.
inline void publish_report(const Options& options, const Report& report)
{
    if (!options.json.empty()) give(options, options.json, report.json());
    if (options.plan) write_outputs(*options.plan);  // without a plan, nothing was given
    if (!options.quiet) report.print(std::cout);
}

// The image, the extra files (each named beside --out, or by its flag, before the work), the
// JSON, then the report.
inline void publish(const Options& options, const Image& image, Report& report,
                    const std::vector<ExtraFile>& extras = {})
{
    give(options, options.out, encode_png(image));
    report.text("image", "image written", options.out + " (" + size_text(image.width(), image.height()) + ")");
    for (const ExtraFile& extra : extras) {
        give(options, extra.path, extra.bytes);
        report.text("", "also written", extra.path);
    }
    publish_report(options, report);
}

}  // namespace raystep
