// libFuzzer target: the command line, then a render through the chapters' own code at the
// size it asked for (small sizes only, where layouts computed by division reach zero).
// Bytes -> an argv as in fuzz_cli.cpp (words split at NUL bytes); the first byte picks the
// chapter's code path. Properties: parse() returns or throws UsageError; every chapter's
// renderer fills a width x height image at any legal size from 1x1 with no memory error,
// no undefined behaviour and no NaN colour (Image::set throws on one, and anything thrown
// is a finding); the PNG encoder takes the result.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_words.hpp"
#include "chapters/02_closest_hit/closest_hit.hpp"
#include "chapters/03_algebraic_vs_geometric/pictures_lab.hpp"
#include "chapters/04_planes/planes.hpp"
#include "chapters/05_shading/shading.hpp"
#include "chapters/06_shadows/anyhit_lab.hpp"
#include "chapters/06_shadows/shadows.hpp"
#include "chapters/07_reflections/reflections.hpp"
#include "chapters/07_reflections/scenes.hpp"
#include "chapters/04_planes/ground_scene.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/publish.hpp"

using namespace raystep;

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail)
{
    std::cerr << "fuzz_render: " << what << ": " << detail << "\n";
    std::abort();
}

// Renders with chapter `which`'s code into an image of the camera's size.
Image render_chapter(int which, const Camera& camera)
{
    const DirectionTable table(camera);
    Image image(camera.width, camera.height);
    Counters counters;
    switch (which) {
    case 0: render(chapter02_scene(), camera, table, image, counters); break;
    case 1: return stiff_image(camera.width, camera.height);  // chapter 03's composite
    case 2: return scene_image(kMethodCount - 1, camera, table, chapter02_scene());
    case 3: render_flat(ground_scene(), camera, table, image, counters); break;
    case 4: render_shaded(ground_scene(), camera, table, image, counters, Encoding::linear); break;
    case 5: render_shadowed(ground_scene(), camera, table, image, counters); break;
    case 6: render_shadowed(canopy_scene(ground_scene()), camera, table, image, counters); break;
    default: render_frame(gallery_scene(), camera, table, TraceSettings{}, image, counters); break;
    }
    return image;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0) return 0;
    silence_stdout();

    FuzzedCommandLine line = command_line_from(data, size, "fuzz_render");
    if (line.words.size() > 16) return 0;

    CommandLine cli("fuzz_render", "renders what the command line asks for");
    Options options;
    try {
        if (!cli.parse(line.argc(), line.argv.data(), options)) return 0;
    } catch (const UsageError&) {
        return 0;
    }
    // Small images only: many executions a second, and the sizes where layouts break.
    if (options.width > 96 || options.height > 96) return 0;

    const int which = data[0] % 8;
    const Camera camera{.width = options.width, .height = options.height};
    const Image image = render_chapter(which, camera);
    if (image.width() != camera.width || image.height() != camera.height)
        fail("wrong image size", std::to_string(image.width()) + "x" + std::to_string(image.height()));
    const std::string png = encode_png(image);
    if (png.size() < 8) fail("no PNG", std::to_string(png.size()) + " bytes");
    return 0;
}
