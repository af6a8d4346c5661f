// chapters/07_reflections/trace_lab.hpp: the traced pixel is the pixel render_frame() draws.
#include <doctest/doctest.h>

#include <cstring>
#include <string>
#include <vector>

#include "chapters/07_reflections/reflections.hpp"
#include "chapters/07_reflections/scenes.hpp"
#include "chapters/07_reflections/trace_figure.hpp"
#include "chapters/07_reflections/trace_lab.hpp"

using namespace raystep;

namespace {

bool same_bits(const vec3& a, const vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every pixel of a small frame of `scene`: the trace arrives at trace()'s colour to the bit,
// and at the bytes render_frame() wrote.
void check_every_pixel(const Scene& scene, int max_depth)
{
    const Camera camera{.width = 80, .height = 60};
    const DirectionTable table(camera);
    const TraceSettings settings = trace_settings_for(scene, max_depth);
    Image image(camera.width, camera.height);
    Counters counters;
    render_frame(scene, camera, table, settings, image, counters);
    int differ = 0, reflected = 0;
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            const TracedPixel p = trace_pixel(scene, camera, table, settings, x, y);
            Counters unused;
            const vec3 traced = trace(scene, Ray{camera.eye, table.at(x, y)}, 0, 1.0f, settings, unused);
            const std::uint8_t* drawn = image.pixel(x, y);
            differ += !same_bits(p.linear, traced) || p.bytes[0] != drawn[0] || p.bytes[1] != drawn[1] ||
                      p.bytes[2] != drawn[2];
            reflected += p.steps.size() > 1;
        }
    CHECK(differ == 0);
    CHECK(reflected > 0);  // the frame has paths that the trace follows past their first hit
}

}  // namespace

TEST_CASE("traced pixel: every pixel of the gallery, the bench and the facing mirrors is render_frame's")
{
    check_every_pixel(gallery_scene(), 4);
    check_every_pixel(bench_scene(), 4);
    check_every_pixel(facing_mirrors_scene(0.9f), kMaxDepthLimit);
    check_every_pixel(gallery_scene(), 1);  // the depth limit cuts mirrors that would go on
}

TEST_CASE("traced pixel: the path of the page's pixel, and its lines")
{
    const Scene scene = gallery_scene();
    const Camera camera{};
    const DirectionTable table(camera);
    const TracedPixel p = trace_pixel(scene, camera, table, trace_settings_for(scene, 4), 212, 346);
    // The floor, whose reflection meets the green sphere: one light reaches the floor and one is
    // blocked by the red sphere; at the green sphere one light is behind it.
    REQUIRE(p.steps.size() == 2);
    REQUIRE(p.steps[0].hit);
    CHECK(std::holds_alternative<Plane>(scene.objects[static_cast<std::size_t>(p.steps[0].hit->object)].shape));
    REQUIRE(p.steps[0].lights.size() == 2);
    CHECK(!p.steps[0].lights[0].blocked);
    CHECK(p.steps[0].lights[1].blocked);
    REQUIRE(p.steps[0].lights[1].blocker);
    CHECK(p.steps[0].lights[1].blocker->object == 2);
    REQUIRE(p.steps[1].hit);
    CHECK(p.steps[1].hit->object == 3);
    CHECK(p.steps[1].lights[0].behind);
    const std::vector<std::string> lines = trace_lines(scene, p);
    CHECK(lines.back().find("bytes (" + std::to_string(p.bytes[0]) + ", ") != std::string::npos);
    const std::string figure = trace_svg(scene, camera, p);
    CHECK(figure.find("<script") == std::string::npos);
    CHECK(figure.rfind("</svg>\n") == figure.size() - 7);
}
