// Chapter 09's media (chapters/09_refraction/media.hpp): the indices either side of each
// surface, absorption inside, the glass values a material may hold, and where total internal
// reflection can happen.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include "chapters/09_refraction/render.hpp"
#include "chapters/09_refraction/scenes.hpp"
#include "tests/unit/chapters/09_refraction/glass_setup.hpp"

using namespace raystep;
using namespace raystep::glass_setup;

TEST_CASE("Beer-Lambert: through a clear-index absorbing sphere the light falls as exp(-sigma 2r)")
{
    // Index 1 and full transparency: no bending and no reflection, only absorption on the way.
    Material m = glass_of(1.0f);
    m.absorption = vec3(0.01f, 0.002f, 0.0f);
    for (const float r : {1e-3f, 1.0f, 50.0f, 1e6f}) {
        Scene scene = one_sphere({{0, 0, 3.0f * r}, r}, m);
        scene.background = vec3(1.0f);
        Counters tally;
        const vec3 c = trace_glass(scene, {{0, 0, 0}, {0, 0, 1}}, Media{}, 0, 1.0f, uncut(4), tally);
        for (int i = 0; i < 3; ++i) {
            CAPTURE(r);
            CHECK(c[i] == doctest::Approx(std::exp(-2.0 * double(m.absorption[i]) * double(r))).epsilon(1e-4));
        }
        CHECK(tally.refraction_rays[1] == 1);
        CHECK(tally.refraction_rays[2] == 1);
    }
}

TEST_CASE("a hollow sphere: four surfaces crossed straight through the centre, n1/n2 right at each")
{
    Scene scene;
    scene.add(Sphere{{0, 0, 0}, 10.0f}, glass_of(1.5f));
    scene.add(Sphere{{0, 0, 0}, 9.0f}, air_inside());
    const float pairs[4][2] = {{1.0f, 1.5f}, {1.5f, 1.0f}, {1.0f, 1.5f}, {1.5f, 1.0f}};
    Ray ray{{0, 0, -50}, {0, 0, 1}};
    Media media;
    Counters counters;
    for (int i = 0; i < 4; ++i) {
        const std::optional<Hit> hit = closest_hit(ray, scene, counters);
        REQUIRE(hit);
        const Surface s = surface_at(scene, ray, *hit);
        const Material& m = scene.objects[std::size_t(hit->object)].material;
        const bool enters = s.entering;
        const Split split = split_at(media, hit->object, m, enters, ray.direction, s.normal, FresnelModel::exact);
        CHECK(split.indices.n1 == pairs[i][0]);
        CHECK(split.indices.n2 == pairs[i][1]);
        REQUIRE(split.transmitted);
        CHECK(std::abs(split.transmitted->x) < 1e-6f);
        media = media.crossed(hit->object, m.refractive_index, enters);
        ray = {offset_ray_origin(s.point, s.error, s.normal, *split.transmitted), *split.transmitted};
    }
    CHECK(media.count == 0);
}

TEST_CASE("a material's glass values are checked: transparency in [0, 1], index at least 1, absorption >= 0")
{
    auto message = [](const Material& m) {
        try {
            validate(m, "sphere 2");
        } catch (const SceneError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    Material m = glass_of(1.5f);
    CHECK(message(m) == "");
    m.transparency = std::numeric_limits<float>::quiet_NaN();
    CHECK(message(m) == "sphere 2: transparency must be in [0, 1], got nan");
    m = glass_of(0.9f);
    CHECK(message(m) == "sphere 2: refractive index must be in [1, 100], got 0.9");
    m = glass_of(1.5f);
    m.absorption = vec3(0.1f, -0.1f, 0.0f);
    CHECK(message(m) == "sphere 2: absorption must not be negative, got (0.1, -0.1, 0)");
    m.absorption = vec3(std::numeric_limits<float>::infinity());
    CHECK(message(m) == "sphere 2: absorption must be finite, got (inf, inf, inf)");
}

// Every chord of a sphere meets its surface at the same angle at both ends: light that entered
// a solid sphere from outside meets its inside at theta_t, below critical, however often it is
// reflected there. Total internal reflection needs a second surface, as in the hollow sphere.
TEST_CASE("a solid glass sphere never reflects totally what came in from outside; a shell does")
{
    auto total_reflections = [](bool hollow) {
        Scene scene;
        scene.background = vec3(0.5f);
        scene.add(Sphere{{0, 0, 0}, 100.0f}, glass(1.5f));
        if (hollow) scene.add(Sphere{{0, 0, 0}, 85.0f}, air_inside());
        scene.lights.push_back({{-300, -300, -300}, vec3(1)});
        Camera camera;
        camera.width = 120;
        camera.height = 90;
        camera.eye = vec3(0, 0, -400);
        const DirectionTable table(camera);
        Image image(camera.width, camera.height);
        const Counters tally = render_glass(scene, camera, table, uncut(12), 1, image, [] {});
        REQUIRE(tally.fresnel_terms > 2000);
        return tally.total_internal_reflections;
    };
    CHECK(total_reflections(false) == 0);
    CHECK(total_reflections(true) > 100);
}
