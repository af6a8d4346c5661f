// Chapter 05: normals, the Phong model (the cases of The Ray Tracer Challenge, J. Buck, 2019,
// ch. 6), sRGB, and a render that traces no shadow or reflection ray.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "chapters/05_shading/shading.hpp"
#include "chapters/04_planes/ground_scene.hpp"

using namespace raystep;

namespace {

// The book's set-up: a surface point at the origin facing -z, a white material with
// ambient 0.1, diffuse 0.9, specular 0.9, shininess 200 (our Material's defaults), a white
// light of intensity 1.
float rtc_case(vec3 to_eye, vec3 light_position)
{
    const Material m;
    const PointLight light{light_position, vec3(1.0f)};
    const vec3 c = phong(m, {light}, vec3(0), vec3(0, 0, -1), to_eye);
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
    const vec3 n = outward_normal(s, vec3(1, 2, 5));
    CHECK(n == vec3(0, 0, 1));
    CHECK(facing(n, vec3(0, 0, -1)) == vec3(0, 0, 1));  // from outside: unchanged
    CHECK(facing(n, vec3(0, 0, 1)) == vec3(0, 0, -1));  // from inside: flipped
    const vec3 m = outward_normal(s, vec3(1 + std::sqrt(2.0f), 2 + std::sqrt(2.0f), 3));
    CHECK(glm::length(m) == doctest::Approx(1.0f));
    CHECK(m.x == doctest::Approx(kHalfRoot2));
}

TEST_CASE("a ray from inside a sphere is lit by a light inside it, not left black")
{
    Scene scene;
    Material m;
    m.colour = vec3(1);
    scene.add(Sphere{{0, 0, 0}, 10}, m);
    scene.lights.push_back({{0, 0, 0}, vec3(1)});
    const Ray ray{{0, 0, 0}, {0, 0, 1}};
    Counters counters;
    const auto hit = closest_hit(ray, scene, counters);
    REQUIRE(hit);
    // Inside, the facing normal is (0,0,-1), toward the light at the centre: l.n = 1.
    const vec3 c = shade(scene, ray, *hit);
    CHECK(c.r == doctest::Approx(0.1f + 0.9f + 0.9f));
}

TEST_CASE("power: a whole exponent by squaring, within a few roundings of std::pow; others are std::pow")
{
    for (const float n : {0.0f, 1.0f, 2.0f, 3.0f, 10.0f, 32.0f, 60.0f, 200.0f, 255.0f}) {
        for (const float x : {0.0f, 0.1f, 0.5f, 0.9f, 0.999f, 1.0f}) {
            CAPTURE(n);
            CAPTURE(x);
            const float want = std::pow(x, n);
            CHECK(std::abs(power(x, n) - want) <= 1e-5f * want + 1e-30f);
        }
    }
    CHECK(power(0.7f, 0.0f) == 1.0f);
    CHECK(power(0.7f, 1.0f) == 0.7f);
    CHECK(power(0.5f, 32.0f) == std::ldexp(1.0f, -32));  // exact: powers of two
    for (const float n : {0.5f, 31.9f, 256.0f, 1000.0f})
        CHECK(power(0.8f, n) == std::pow(0.8f, n));  // not a whole number below 256: std::pow
}

TEST_CASE("a plane's normal faces the ray from either side")
{
    Scene scene;
    scene.add(make_plane(vec3(0, 200, 0), vec3(0, -1, 0)), Material{});
    Counters counters;
    const Ray from_above{{0, 0, 0}, {0, 1, 0}}, from_below{{0, 400, 0}, {0, -1, 0}};
    const auto above = closest_hit(from_above, scene, counters);
    const auto below = closest_hit(from_below, scene, counters);
    REQUIRE(above);
    REQUIRE(below);
    CHECK(surface_at(scene, from_above, *above).normal == vec3(0, -1, 0));
    CHECK(surface_at(scene, from_below, *below).normal == vec3(0, 1, 0));
}

TEST_CASE("surface_at: the point on the surface, the facing normal, the eye and the colour there")
{
    Scene scene;
    Material red;
    red.colour = {0.8f, 0.1f, 0.1f};
    red.reflectivity = 0.25f;
    scene.add(Sphere{{0, 0, 100}, 10}, red);
    Material pale;
    pale.colour = vec3(0.9f);
    scene.add(make_plane(vec3(0, 50, 0), vec3(0, -1, 0)), pale, Checker{vec3(0.1f), 20.0f});
    Counters counters;

    const Ray at_sphere{{0, 0, 0}, {0, 0, 1}};
    const auto sphere_hit = closest_hit(at_sphere, scene, counters);
    REQUIRE(sphere_hit);
    const Surface s = surface_at(scene, at_sphere, *sphere_hit);
    CHECK(s.point.z == doctest::Approx(90.0f));
    CHECK(s.normal == vec3(0, 0, -1));
    CHECK(s.to_eye == vec3(0, 0, -1));
    CHECK(s.material.colour == red.colour);
    CHECK(s.material.reflectivity == 0.25f);
    CHECK(s.error.z > 0.0f);  // a bound, however small

    // Two points of the ground in neighbouring checker squares: the two colours.
    const Ray near{{5, 0, 0}, glm::normalize(vec3(0, 50, 5))};   // lands at (5, 50, 5)
    const Ray next{{25, 0, 0}, glm::normalize(vec3(0, 50, 5))};  // lands at (25, 50, 5)
    const auto near_hit = closest_hit(near, scene, counters);
    const auto next_hit = closest_hit(next, scene, counters);
    REQUIRE(near_hit);
    REQUIRE(next_hit);
    const Surface a = surface_at(scene, near, *near_hit), b = surface_at(scene, next, *next_hit);
    CHECK(a.point.y == 50.0f);
    CHECK(a.normal == vec3(0, -1, 0));
    CHECK(a.material.colour != b.material.colour);
    CHECK((a.material.colour == pale.colour || b.material.colour == pale.colour));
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
    CHECK(c == scene.objects[0].material.colour * scene.objects[0].material.ambient);
}
