// povray_compare: a chapter's picture against POV-Ray's picture of the same scene.
//   povray_compare CASE [--size WxH] [--out SIDE_BY_SIDE.png] [--work DIR]
// runs the chapter (beside this program) with --export-pov, renders the exported scene with
// POV-Ray (povray on PATH), and measures how far the two pictures differ in each region
// (tests/tools/povray_regions.hpp): the RMSE in sRGB levels, the share of pixels off by more
// than 3 levels, the largest difference. Each region has a bound (docs/povray.md says why);
// a region over its bound is an error, exit 1. Without povray it prints a line starting
// "SKIP: " and exits 0. --out writes ours, POV-Ray's and their difference side by side.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/image/image.hpp"
#include "common/image/label.hpp"
#include "common/shell/atomic_file.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/publish.hpp"
#include "povray_run.hpp"
#include "common/shell/program.hpp"
#include "povray_cases.hpp"
#include "povray_regions.hpp"

using namespace raystep;
using namespace raystep::regions;

namespace {

struct Stats {
    std::uint64_t pixels = 0, over = 0;
    double squares = 0.0;
    int largest = 0;

    double rmse() const { return pixels ? std::sqrt(squares / (3.0 * double(pixels))) : 0.0; }
    double share() const { return pixels ? double(over) / double(pixels) : 0.0; }
};

void add_pixel(Stats& s, const std::uint8_t* a, const std::uint8_t* b)
{
    int most = 0;
    for (int c = 0; c < 3; ++c) {
        const int d = std::abs(int(a[c]) - int(b[c]));
        s.squares += double(d) * d;
        most = std::max(most, d);
    }
    ++s.pixels;
    s.over += most > 3;
    s.largest = std::max(s.largest, most);
}

// Each region's figures, and each glass object's apart.
struct Measured {
    std::array<Stats, kRegions> regions{};
    std::map<int, Stats> glass_objects;
};

Measured measure(const Image& ours, const Image& theirs, const RegionMap& map)
{
    Measured m;
    for (int y = 0; y < ours.height(); ++y)
        for (int x = 0; x < ours.width(); ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(ours.width()) +
                                  static_cast<std::size_t>(x);
            add_pixel(m.regions[index(map.region[i])], ours.pixel(x, y), theirs.pixel(x, y));
            if (map.region[i] == Region::glass) add_pixel(m.glass_objects[map.object[i]], ours.pixel(x, y), theirs.pixel(x, y));
        }
    return m;
}

// Ours, POV-Ray's, and their difference (8 times, in grey) side by side, each labelled.
Image side_by_side(const Image& ours, const Image& theirs)
{
    const int w = ours.width(), h = ours.height();
    Image out(3 * w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::uint8_t* a = ours.pixel(x, y);
            const std::uint8_t* b = theirs.pixel(x, y);
            int most = 0;
            for (int c = 0; c < 3; ++c) most = std::max(most, std::abs(int(a[c]) - int(b[c])));
            const auto grey = static_cast<std::uint8_t>(std::min(255, 8 * most));
            out.set_bytes(x, y, a[0], a[1], a[2]);
            out.set_bytes(w + x, y, b[0], b[1], b[2]);
            out.set_bytes(2 * w + x, y, grey, grey, grey);
        }
    const int scale = label_scale(w), margin = 6 * scale;
    const vec3 ink(0.92f, 0.92f, 0.88f), plate(0.06f, 0.07f, 0.09f);
    draw_plated_label(out, margin, margin, "raystep", scale, ink, plate);
    draw_plated_label(out, w + margin, margin, "POV-Ray 3.7", scale, ink, plate);
    draw_plated_label(out, 2 * w + margin, margin, "difference x 8", scale, ink, plate);
    return out;
}

std::string this_folder()
{
    return std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
}

std::string fixed(double v, int digits)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
    return buffer;
}

// One row of the table; false when the region is over its bound (none: never).
bool print_row(const std::string& name, const Stats& s, const Bound* b)
{
    const bool within = !b || (s.rmse() <= b->rmse && s.share() <= b->share);
    const std::string bound = b ? fixed(b->rmse, 1) + ", " + fixed(100.0 * b->share, 0) + " %" : "-";
    std::printf("  %-10s %8llu %7s %9s %% %8d   %s%s\n", name.c_str(), static_cast<unsigned long long>(s.pixels),
                fixed(s.rmse(), 2).c_str(), fixed(100.0 * s.share(), 2).c_str(), s.largest, bound.c_str(),
                within ? "" : "   OVER");
    if (!within) std::cerr << "povray_compare: " << name << " is over its bound\n";
    return within;
}

// The table (every region, then each glass object with its own bound); true when every bound holds.
bool report(const Case& c, const Measured& m, const std::string& version, const Camera& camera)
{
    std::printf("povray_compare: %s (%s) against POV-Ray %s, %dx%d\n", c.what.c_str(),
                c.program.empty() ? "drawn here" : c.program.c_str(), version.c_str(), camera.width,
                camera.height);
    std::printf("  %-10s %8s %7s %11s %8s   %s\n", "region", "pixels", "RMSE", "> 3 levels", "largest",
                "bound: RMSE, > 3 levels");
    bool ok = true;
    for (std::size_t r = 0; r < kRegions; ++r) {
        if (m.regions[r].pixels == 0) continue;
        const Bound* b = r == index(Region::glass) ? nullptr : r == index(Region::edges) ? &kEdges : &kSame;
        ok = print_row(kNames[r], m.regions[r], b) && ok;
    }
    for (const auto& [object, stats] : m.glass_objects) {
        std::string name = " ";  // appended: g++ 12 warns falsely on " " + std::string (GCC bug 105651)
        name += object_name(c.scene, object);
        const Bound b = glass_bound(c.scene, object);
        ok = print_row(name, stats, &b) && ok;
    }
    std::printf(ok ? "every region within its bound\n" : "some regions over their bounds\n");
    return ok;
}

// Our picture and the exported scene in `work` (ours.png, scene.pov): by the chapter's own
// program with --export-pov, or for a changed scene by the chapter's renderer here.
void draw_ours(const Case& c, const Camera& camera, const std::string& work)
{
    if (c.program.empty()) {
        Image image(camera.width, camera.height);
        c.draw(c.scene, camera, image);
        write_file_atomically(work + "/ours.png", encode_png(image));
        write_file_atomically(work + "/scene.pov", povray_scene(c.scene, camera, c.drawn));
        return;
    }
    const std::vector<std::string> args{"--size", std::to_string(camera.width) + "x" + std::to_string(camera.height),
                                        "--quiet", "--out", "ours.png", "--export-pov", "scene.pov"};
    if (run_in(work, this_folder() + "/" + c.program, args, work + "/chapter.log") != 0)
        throw IoError(c.program + " failed; its output is in " + work + "/chapter.log");
}

// A folder for the files: `work`, or a new temporary one.
std::string work_folder(const std::string& work)
{
    if (!work.empty()) {
        std::filesystem::create_directories(work);
        return std::filesystem::absolute(work).string();
    }
    std::string pattern = (std::filesystem::temp_directory_path() / "povray_compare.XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw IoError("cannot make a temporary folder");
    return pattern;
}

int run(int argc, char** argv)
{
    CommandLine cli("povray_compare", "Compares a chapter's picture with POV-Ray's picture of the same scene.");
    cli.allow_positionals("CASE (ground-flat, ground-phong, ground, ground-checkered, gallery, glass, glass-clear or glass-solid)", 1);
    std::string work;
    cli.add_string("--work", &work, "DIR", "keep the files in DIR (default: a temporary folder, removed)");
    Options options;
    if (!cli.parse(argc, argv, options)) return 0;
    if (options.positionals.size() != 1) throw UsageError("expected one CASE (see --help)");
    const Case c = make_case(options.positionals[0]);
    const std::string povray = find_on_path("povray");
    if (povray.empty()) {
        std::printf("SKIP: povray not found (Debian's povray; ./raystep deps installs it)\n");
        return 0;
    }
    check_outputs(options, {.image = cli.given("--out")});  // before the work, as every chapter does
    const bool temporary = work.empty();
    work = work_folder(work);
    const Camera camera{.width = options.width, .height = options.height};
    draw_ours(c, camera, work);
    const PovRayRun pov = run_povray(povray, work, "scene.pov", "povray.png", camera.width, camera.height, 2);
    std::smatch m;
    const bool named = std::regex_search(pov.log, m, std::regex("Ray Tracer Version ([0-9]+(\\.[0-9]+)*)"));
    const Image ours = read_png(work + "/ours.png"), theirs = read_png(work + "/povray.png");
    const bool ok = report(c, measure(ours, theirs, region_map(c.scene, camera, c.drawn)),
                           named ? m[1].str() : "(unknown version)", camera);
    if (cli.given("--out")) {
        give(options, options.out, encode_png(side_by_side(ours, theirs)));
        write_outputs(*options.plan);
    }
    if (temporary) std::filesystem::remove_all(work);
    return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program("povray_compare", [&] { return run(argc, argv); });
}
