// Chapter 07: recursive reflection, its two cut-offs, and the renderer doing no work a scene
// does not need (compared with the chapters before it, image for image).
#include <doctest/doctest.h>

#include <cmath>

#include "chapters/05_shading/shading.hpp"
#include "chapters/06_shadows/acne_lab.hpp"
#include "chapters/06_shadows/anyhit_lab.hpp"
#include "chapters/06_shadows/shadows.hpp"
#include "chapters/07_reflections/reflections.hpp"
#include "chapters/04_planes/ground_scene.hpp"
#include "chapters/07_reflections/scenes.hpp"

using namespace raystep;

namespace {

struct Frame {
    Image image{80, 60};
    Counters counters;
};

Camera small_camera()
{
    Camera camera;
    camera.width = 80;
    camera.height = 60;
    return camera;
}

Frame render07(const Scene& scene, const TraceSettings& settings = {})
{
    const Camera camera = small_camera();
    const DirectionTable table(camera);
    Frame f;
    render_frame(scene, camera, table, settings, f.image, f.counters);
    return f;
}

}  // namespace

TEST_CASE("two facing perfect mirrors: the depth limit ends the recursion, one ray per depth")
{
    const Scene scene = facing_mirrors_scene(1.0f);
    for (const int max_depth : {0, 1, 4, 16}) {
        CAPTURE(max_depth);
        TraceSettings settings;
        settings.max_depth = max_depth;
        Counters counters;
        trace(scene, {vec3(0), vec3(1, 0, 0)}, 0, 1.0f, settings, counters);
        CHECK(counters.reflection_rays == static_cast<std::uint64_t>(max_depth));
        for (int d = 0; d <= kMaxDepthLimit; ++d)
            CHECK(counters.per_depth[static_cast<std::size_t>(d)] == (d <= max_depth ? 1u : 0u));
    }
}

TEST_CASE("two facing half mirrors: the weight cut-off ends it first, after 12 bounces")
{
    // The brightest light here is the mirrors' own, 0.1 * 0.8 + 0.9 * 0.8 = 0.8. The path weight
    // after n bounces is 0.5^n; a bounce is traced while 0.5^n >= 0.5 / (255 * 12.92 * 0.8),
    // i.e. n <= log2(5271) = 12.4.
    const Scene scene = facing_mirrors_scene(0.5f);
    CHECK(brightest_light(scene) == doctest::Approx(0.8f));
    TraceSettings settings;
    settings.max_depth = kMaxDepthLimit;
    settings.min_weight = min_weight_for(scene);
    Counters counters;
    trace(scene, {vec3(0), vec3(1, 0, 0)}, 0, 1.0f, settings, counters);
    CHECK(counters.reflection_rays == 12);
    CHECK(counters.per_depth[12] == 1);
    CHECK(counters.per_depth[13] == 0);
}

TEST_CASE("brightest_light bounds every ray's colour, so the cut-off moves no pixel by a code")
{
    const Scene scene = gallery_scene();
    const float brightest = brightest_light(scene);
    TraceSettings cut, uncut;
    cut.min_weight = min_weight_for(scene);
    uncut.min_weight = 0.0f;
    const Camera camera = small_camera();
    const DirectionTable table(camera);
    Counters counters;
    for (std::size_t i = 0; i < table.size(); ++i) {
        const vec3 c = trace(scene, {camera.eye, table[i]}, 0, 1.0f, uncut, counters);
        REQUIRE(std::max({c.r, c.g, c.b}) <= brightest);
    }
    const Frame a = render07(scene, cut), b = render07(scene, uncut);
    for (std::size_t i = 0; i < a.image.bytes().size(); ++i)
        REQUIRE(std::abs(int(a.image.bytes()[i]) - int(b.image.bytes()[i])) <= 1);
}

TEST_CASE("the mirrors scene renders to the end: every pixel's path is bounded")
{
    TraceSettings settings;
    settings.max_depth = kMaxDepthLimit;
    const Frame f = render07(facing_mirrors_scene(0.9f), settings);
    CHECK(f.counters.per_depth[0] == 80 * 60);
    std::uint64_t reflected = 0;
    for (int d = 1; d <= kMaxDepthLimit; ++d) reflected += f.counters.per_depth[static_cast<std::size_t>(d)];
    CHECK(reflected == f.counters.reflection_rays);
    // 0.9^n >= 0.5/255 up to n = 59, so the depth limit of 16 is what stops these paths.
    CHECK(f.counters.per_depth[16] > 0);
    CHECK(f.counters.reflection_rays <= 16u * 80 * 60);
}

TEST_CASE("a half mirror mixes its own light and what it reflects, half and half")
{
    Scene scene;
    scene.background = vec3(0.2f, 0.4f, 0.6f);
    Material m;
    m.colour = vec3(1);
    m.reflectivity = 0.5f;
    scene.add(make_plane(vec3(0, 0, 10), vec3(0, 0, -1)), m);
    const Ray ray{vec3(0), vec3(0, 0, 1)};
    Counters c;
    const vec3 colour = trace(scene, ray, 0, 1.0f, TraceSettings{}, c);
    // No light: local = ambient 0.1; the reflected ray goes back out to the background.
    const vec3 expected = 0.5f * vec3(0.1f) + 0.5f * scene.background;
    CHECK(colour.r == doctest::Approx(expected.r));
    CHECK(colour.g == doctest::Approx(expected.g));
    CHECK(colour.b == doctest::Approx(expected.b));
    CHECK(c.reflection_rays == 1);
    CHECK(c.shadow_rays == 0);
}

TEST_CASE("no reflective material: chapter 07 draws chapter 06's image with no reflection ray")
{
    const Scene scene = ground_scene();
    const Camera camera = small_camera();
    const DirectionTable table(camera);
    Image six(80, 60);
    Counters c6;
    render_shadowed(scene, camera, table, six, c6);
    const Frame f = render07(scene);
    CHECK(f.counters.reflection_rays == 0);
    CHECK(f.counters.shadow_rays == c6.shadow_rays);
    CHECK(f.counters.intersection_tests == c6.intersection_tests);
    CHECK(f.counters.per_depth[1] == 0);
    CHECK(f.image.bytes() == six.bytes());
}

TEST_CASE("no lights and no mirrors: chapters 07 and 06 draw chapter 05's image, no extra ray")
{
    // Chapter 05's scene with its lights taken out: then 05 (which has no shadows) and the
    // later chapters must agree, and trace nothing but primary rays.
    Scene scene = ground_scene();
    scene.lights.clear();
    const Camera camera = small_camera();
    const DirectionTable table(camera);
    Image five(80, 60), six(80, 60);
    Counters c5, c6;
    render_shaded(scene, camera, table, five, c5);
    render_shadowed(scene, camera, table, six, c6);
    const Frame f = render07(scene);
    CHECK(c6.shadow_rays == 0);
    CHECK(f.counters.shadow_rays == 0);
    CHECK(f.counters.reflection_rays == 0);
    CHECK(f.counters.intersection_tests == c5.intersection_tests);
    CHECK(six.bytes() == five.bytes());
    CHECK(f.image.bytes() == five.bytes());
}

TEST_CASE("on chapter 05's scene as it is, 07 traces no reflection ray and only 06's shadow rays")
{
    const Scene scene = ground_scene();  // 05 draws this scene; its lights need shadow rays
    const Camera camera = small_camera();
    const DirectionTable table(camera);
    const std::vector<ShadowRay> needed = frame_shadow_rays(scene, camera, table);
    const Frame f = render07(scene);
    CHECK(f.counters.reflection_rays == 0);
    CHECK(f.counters.shadow_rays == needed.size());
}

TEST_CASE("max depth 0 turns reflections off; the gallery then traces only primary and shadow rays")
{
    TraceSettings settings;
    settings.max_depth = 0;
    const Frame f = render07(gallery_scene(), settings);
    CHECK(f.counters.reflection_rays == 0);
    CHECK(f.counters.per_depth[1] == 0);
    const Frame g = render07(gallery_scene());
    CHECK(g.counters.reflection_rays > 0);
    CHECK(g.counters.per_depth[0] == 80 * 60);
    CHECK(g.counters.per_depth[1] + g.counters.per_depth[2] + g.counters.per_depth[3] + g.counters.per_depth[4] ==
          g.counters.reflection_rays);
    CHECK(g.counters.per_depth[5] == 0);
    // Each depth traces no more rays than the one before: a ray spawns at most one reflection.
    for (int d = 1; d <= 4; ++d) CHECK(g.counters.per_depth[static_cast<std::size_t>(d)] <= g.counters.per_depth[static_cast<std::size_t>(d - 1)]);
}

TEST_CASE("render_frame refuses a depth its per-depth counts have no room for")
{
    TraceSettings settings;
    settings.max_depth = kMaxDepthLimit + 1;
    CHECK_THROWS_AS(render07(gallery_scene(), settings), SettingError);
    settings.max_depth = -1;
    CHECK_THROWS_AS(render07(gallery_scene(), settings), SettingError);
}

TEST_CASE("the same frame twice gives the same bytes, with or without the per-depth counts")
{
    const Frame a = render07(gallery_scene());
    const Frame b = render07(gallery_scene());
    CHECK(a.image.bytes() == b.image.bytes());
    CHECK(a.counters.intersection_tests == b.counters.intersection_tests);
    const Camera camera = small_camera();
    const DirectionTable table(camera);
    Image image(80, 60);
    Counters counters;
    render_frame(gallery_scene(), camera, table, TraceSettings{}, image, counters);
    CHECK(image.bytes() == a.image.bytes());
    CHECK(counters.reflection_rays == a.counters.reflection_rays);
}
