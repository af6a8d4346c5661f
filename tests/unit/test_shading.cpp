// Chapter 05: normals, the Phong model (the cases of The Ray Tracer Challenge, J. Buck, 2019,
// ch. 6), sRGB, and a render that traces no shadow or reflection ray.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "chapters/05_shading/shading.hpp"
#include "common/scene/ground_scene.hpp"

using namespace raystep;

namespace {

// The book's set-up: a surface point at the origin facing -z, a white material with
// ambient 0.1, diffuse 0.9, specular 0.9, shininess 200 (our Material's defaults), a white
// light of intensity 1.
float rtc_case(vec3 to_eye, vec3 light_position)
{
    const Material m;
    const PointLight light{light_position, vec3(1.0f)};
    const vec3 c = phong(m, light, vec3(0), vec3(0, 0, -1), to_eye);
    CHECK(c.r == c.g);
    CHECK(c.g == c.b);
    return c.r;
}

const float kHalfRoot2 = std::sqrt(2.0f) / 2.0f;

}  // namespace

TEST_CASE("Phong: eye between light and surface gives 0.1 + 0.9 + 0.9 = 1.9")
{
    CHECK(rtc_case(vec3(0, 0, -1), vec3(0, 0, -10)) == doctest::Approx(1.9f).epsilon(1e-4));
}

TEST_CASE("Phong: eye offset 45 degrees, the highlight is gone: 1.0")
{
    CHECK(rtc_case(vec3(0, kHalfRoot2, -kHalfRoot2), vec3(0, 0, -10)) ==
          doctest::Approx(1.0f).epsilon(1e-4));
}

TEST_CASE("Phong: light offset 45 degrees, diffuse falls to 0.9 cos 45: 0.7364")
{
    CHECK(rtc_case(vec3(0, 0, -1), vec3(0, 10, -10)) == doctest::Approx(0.7364f).epsilon(1e-4));
}

TEST_CASE("Phong: eye in the path of the reflection: 1.6364")
{
    CHECK(rtc_case(vec3(0, -kHalfRoot2, -kHalfRoot2), vec3(0, 10, -10)) ==
          doctest::Approx(1.6364f).epsilon(1e-4));
}

TEST_CASE("Phong: light behind the surface leaves only the ambient 0.1")
{
    CHECK(rtc_case(vec3(0, 0, -1), vec3(0, 0, 10)) == doctest::Approx(0.1f).epsilon(1e-4));
    // and exactly nothing from the light itself
    const vec3 direct = diffuse_and_specular(Material{}, vec3(1), vec3(0, 0, 1), vec3(0, 0, -1),
                                             vec3(0, 0, -1));
    CHECK(direct == vec3(0));
}

TEST_CASE("the sphere's normal points outward, and turns toward a ray from inside")
{
    const Sphere s{{1, 2, 3}, 2};
    const vec3 n = sphere_normal(s, vec3(1, 2, 5));
    CHECK(n == vec3(0, 0, 1));
    CHECK(facing(n, vec3(0, 0, -1)) == vec3(0, 0, 1));  // from outside: unchanged
    CHECK(facing(n, vec3(0, 0, 1)) == vec3(0, 0, -1));  // from inside: flipped
    const vec3 m = sphere_normal(s, vec3(1 + std::sqrt(2.0f), 2 + std::sqrt(2.0f), 3));
    CHECK(glm::length(m) == doctest::Approx(1.0f));
    CHECK(m.x == doctest::Approx(kHalfRoot2));
}

TEST_CASE("a ray from inside a sphere is lit by a light inside it, not left black")
{
    Scene scene;
    Material m;
    m.colour = vec3(1);
    scene.add_sphere({{0, 0, 0}, 10}, m);
    scene.lights.push_back({{0, 0, 0}, vec3(1)});
    const Ray ray{{0, 0, 0}, {0, 0, 1}};
    Counters counters;
    const auto hit = closest_hit(ray, scene, counters);
    REQUIRE(hit);
    // Inside, the facing normal is (0,0,-1), toward the light at the centre: l.n = 1.
    const vec3 c = shade(scene, ray, *hit);
    CHECK(c.r == doctest::Approx(0.1f + 0.9f + 0.9f));
}

TEST_CASE("a plane's normal faces the ray from either side")
{
    Scene scene;
    scene.add_plane(make_plane(vec3(0, 200, 0), vec3(0, -1, 0)), Material{});
    CHECK(facing(outward_normal(scene, 0, vec3(0, 200, 0)), vec3(0, 1, 0)) == vec3(0, -1, 0));
    CHECK(facing(outward_normal(scene, 0, vec3(0, 200, 0)), vec3(0, -1, 0)) == vec3(0, 1, 0));
}

TEST_CASE("sRGB: the curve of IEC 61966-2-1 at its ends, its joint and mid-grey")
{
    CHECK(encode_srgb(0.0f) == 0.0f);
    CHECK(encode_srgb(1.0f) == doctest::Approx(1.0f).epsilon(1e-6));
    CHECK(encode_srgb(-3.0f) == 0.0f);  // clamped
    CHECK(encode_srgb(7.0f) == doctest::Approx(1.0f).epsilon(1e-6));
    CHECK(encode_srgb(0.5f) == doctest::Approx(0.735357f).epsilon(1e-5));
    // The two pieces meet at 0.0031308 (both give 0.04045 there).
    CHECK(encode_srgb(0.0031308f) == doctest::Approx(0.04045f).epsilon(1e-3));
    CHECK(encode_srgb(0.0031309f) == doctest::Approx(0.04045f).epsilon(1e-3));
    CHECK(to_byte(encode_srgb(0.5f)) == 188);
    CHECK(to_byte(encode_srgb(0.2f)) == 124);
}

TEST_CASE("shading is finite and never negative, over random rays into the chapter's scene")
{
    const Scene scene = ground_scene();
    std::mt19937 rng(5);
    auto uniform = [&] { return static_cast<float>(rng() >> 8) * 0x1p-24f * 2.0f - 1.0f; };
    Counters counters;
    int shaded = 0;
    for (int i = 0; i < 20000; ++i) {
        // One draw per statement: argument order is unspecified.
        const float ox = uniform() * 800, oy = uniform() * 150, oz = uniform() * 800 - 400;
        const float dx = uniform(), dy = uniform(), dz = uniform();
        const Ray ray{vec3(ox, oy, oz), glm::normalize(vec3(dx, dy, dz) + vec3(0, 0, 1e-3f))};
        const auto hit = closest_hit(ray, scene, counters);
        if (!hit) continue;
        ++shaded;
        const vec3 c = shade(scene, ray, *hit);
        REQUIRE(std::isfinite(c.r));
        REQUIRE(std::isfinite(c.g));
        REQUIRE(std::isfinite(c.b));
        REQUIRE(c.r >= 0.0f);
        REQUIRE(c.g >= 0.0f);
        REQUIRE(c.b >= 0.0f);
    }
    CHECK(shaded > 5000);
}

TEST_CASE("the shaded render traces primary rays only, and encodes sRGB")
{
    const Scene scene = ground_scene();
    Camera camera;
    camera.width = 64;
    camera.height = 48;
    const DirectionTable table(camera);
    Image image(64, 48), linear(64, 48);
    Counters counters, linear_counters;
    render_shaded(scene, camera, table, image, counters);
    render_shaded(scene, camera, table, linear, linear_counters, Encoding::linear);
    CHECK(counters.primary_rays == 64 * 48);
    CHECK(counters.shadow_rays == 0);
    CHECK(counters.reflection_rays == 0);
    // The sky pixel: the background, through the curve or not.
    CHECK(image.pixel(0, 0)[2] == to_byte(encode_srgb(scene.background.b)));
    CHECK(linear.pixel(0, 0)[2] == to_byte(scene.background.b));
    // sRGB never darkens: every encoded byte is at least the linear one.
    for (std::size_t i = 0; i < image.bytes().size(); ++i)
        REQUIRE(image.bytes()[i] >= linear.bytes()[i]);
}

TEST_CASE("no lights: only the ambient term, colour times ambient")
{
    Scene scene = ground_scene();
    scene.lights.clear();
    const Ray ray{vec3(-210, 0, -600), vec3(0, 0, 1)};  // straight at the red sphere
    Counters counters;
    const auto hit = closest_hit(ray, scene, counters);
    REQUIRE(hit);
    REQUIRE(hit->object == 0);
    const vec3 c = shade(scene, ray, *hit);
    CHECK(c == scene.sphere_materials[0].colour * scene.sphere_materials[0].ambient);
}
