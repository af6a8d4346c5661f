// Chapter 09's renderer: transmitted rays that never find their own surface, chapter 07's
// bytes where there is no glass, and every colour of the glass gallery bounded.
#include <doctest/doctest.h>

#include <cmath>

#include "chapters/07_reflections/reflections.hpp"
#include "chapters/07_reflections/scenes.hpp"
#include "chapters/09_refraction/render.hpp"
#include "chapters/09_refraction/scenes.hpp"
#include "chapters/09_refraction/spawn_lab.hpp"

using namespace raystep;

TEST_CASE("no transmitted ray finds its own surface: radius 1e-4 to 1e6, centres up to 1e6 away")
{
    for (std::uint32_t seed = 1; seed <= 3; ++seed) {
        const RefractSpawnStats s = refract_spawn_trials(seed, 200, 1e-4, 1e6, 1.0, 1e6, 20, 1.5f);
        CHECK(s.rays > 5000);
        CHECK(s.offset_failures == 0);
        CHECK(s.naive_failures > s.rays / 4);  // the raw point fails about half the time
    }
    // A fixed epsilon fails both ends: it skips a tiny sphere's far side, and is lost in a huge
    // sphere's rounding.
    CHECK(refract_spawn_trials(4, 20, 1e-4, 1e-4, 1e-2, 1e-2, 50, 1.5f).epsilon_failures > 100);
    CHECK(refract_spawn_trials(5, 20, 1e4, 1e4, 1e6, 1e6, 50, 1.5f).epsilon_failures > 100);
    CHECK(refract_spawn_trials(6, 20, 1.0, 1.0, 100.0, 100.0, 50, 1.5f).epsilon_failures == 0);
}

TEST_CASE("on chapter 07's gallery chapter 09 draws chapter 07's bytes, with no refraction work")
{
    const Scene scene = gallery_scene();
    Camera camera;
    camera.width = 96;
    camera.height = 72;
    const DirectionTable table(camera);
    Image ours(camera.width, camera.height), theirs(camera.width, camera.height);
    const GlassSettings settings = glass_settings_for(scene, 4);
    CHECK_FALSE(settings.glass_shadows);
    const Counters tally = render_glass(scene, camera, table, settings, 2, ours, [] {});
    Counters counters;
    render_frame(scene, camera, table, settings.trace, theirs, counters);
    CHECK(ours.bytes() == theirs.bytes());
    CHECK(tally.shadow_rays == counters.shadow_rays);
    CHECK(tally.reflection_rays == counters.reflection_rays);
    CHECK(tally.intersection_tests == counters.intersection_tests);
    CHECK(tally.per_depth == counters.per_depth);
    CHECK(tally.fresnel_terms == 0);
    CHECK(tally.total_internal_reflections == 0);
    for (const std::uint64_t n : tally.refraction_rays) CHECK(n == 0);
}

TEST_CASE("the glass gallery: every ray's colour within brightest_light, the cut-off moves no pixel by a code")
{
    const Scene scene = glass_gallery_scene();
    validate(scene);
    const float brightest = brightest_light(scene);
    Camera camera;
    camera.width = 80;
    camera.height = 60;
    const DirectionTable table(camera);
    GlassSettings cut = glass_settings_for(scene, 8), all = cut;
    all.trace.min_weight = 0.0f;
    Counters tally;
    for (std::size_t i = 0; i < table.size(); ++i) {
        const vec3 c = trace_glass(scene, {camera.eye, table[i]}, Media{}, 0, 1.0f, all, tally);
        REQUIRE(std::max({c.r, c.g, c.b}) <= brightest * (1.0f + 1e-6f));  // up to rounding
    }
    Image a(80, 60), b(80, 60);
    const Counters ta = render_glass(scene, camera, table, cut, 1, a, [] {});
    const Counters tb = render_glass(scene, camera, table, all, 2, b, [] {});
    for (std::size_t i = 0; i < a.bytes().size(); ++i)
        REQUIRE(std::abs(int(a.bytes()[i]) - int(b.bytes()[i])) <= 1);
    CHECK(ta.total_internal_reflections > 0);
    std::uint64_t cut_rays = 0, all_rays = 0;
    for (std::size_t d = 0; d < ta.per_depth.size(); ++d) {
        cut_rays += ta.per_depth[d];
        all_rays += tb.per_depth[d];
    }
    CHECK(cut_rays < all_rays);  // the cut-off prunes glass branches too
}
