// Chapter 02: the closest hit, and the seed's geometric intersection.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "chapters/02_closest_hit/closest_hit.hpp"

using namespace raystep;

namespace {

const Ray kForward{{0.0f, 0.0f, -600.0f}, {0.0f, 0.0f, 1.0f}};

}  // namespace

TEST_CASE("the geometric intersection: unit sphere, ray from (0,0,-5) along +z hits at t = 4")
{
    const auto t = intersect_geometric(vec3(0, 0, -5), vec3(0, 0, 1), vec3(0), 1.0f);
    REQUIRE(t);
    CHECK(*t == 4.0f);
}

TEST_CASE("the geometric intersection from inside returns the far root, not a rejection")
{
    // tca = -1 < 0 here, which the seed's early rejection would discard.
    const auto t = intersect_geometric(vec3(0, 0, 0.5f), vec3(0, 0, 1), vec3(0), 1.0f);
    REQUIRE(t);
    CHECK(*t == doctest::Approx(0.5f));
}

TEST_CASE("closest hit picks the nearer of two spheres, whichever order they are listed in")
{
    Scene near_first, far_first;
    near_first.add(Sphere{{0, 0, 0}, 100}, flat_colour(vec3(1)));
    near_first.add(Sphere{{0, 0, 500}, 100}, flat_colour(vec3(1)));
    far_first.add(Sphere{{0, 0, 500}, 100}, flat_colour(vec3(1)));
    far_first.add(Sphere{{0, 0, 0}, 100}, flat_colour(vec3(1)));
    Counters counters;
    const auto a = closest_sphere_hit(kForward, near_first, counters);
    const auto b = closest_sphere_hit(kForward, far_first, counters);
    REQUIRE(a);
    REQUIRE(b);
    CHECK(a->object == 0);
    CHECK(b->object == 1);
    CHECK(a->t == doctest::Approx(500.0f));
    CHECK(b->t == doctest::Approx(500.0f));
    CHECK(counters.intersection_tests == 4);
}

TEST_CASE("a ray that misses every sphere gives the background")
{
    Scene scene;
    scene.background = vec3(0.2f, 0.4f, 0.6f);
    scene.add(Sphere{{1000, 1000, 0}, 10}, flat_colour(vec3(1, 0, 0)));
    Camera camera;
    camera.width = 8;
    camera.height = 8;
    const DirectionTable table(camera);
    Image image(8, 8);
    Counters counters;
    render(scene, camera, table, image, counters);
    CHECK(counters.hits == 0);
    CHECK(counters.primary_rays == 64);
    const std::uint8_t* p = image.pixel(4, 4);
    CHECK(p[0] == to_byte(0.2f));
    CHECK(p[1] == to_byte(0.4f));
    CHECK(p[2] == to_byte(0.6f));
}

TEST_CASE("a sphere behind the eye is not drawn")
{
    Scene scene;
    scene.background = vec3(0);
    scene.add(Sphere{{0, 0, -900}, 150}, flat_colour(vec3(1)));  // on the view axis, 300 behind the eye
    Camera camera;
    const DirectionTable table(camera);
    Image image(camera.width, camera.height);
    Counters counters;
    render(scene, camera, table, image, counters);
    CHECK(counters.hits == 0);
}

TEST_CASE("the chapter 02 scene's sphere behind the eye never shows")
{
    const Scene scene = chapter02_scene();
    const Camera camera;
    const DirectionTable table(camera);
    Counters counters;
    for (std::size_t i = 0; i < table.size(); ++i) {
        const auto hit = closest_sphere_hit({camera.eye, table[i]}, scene, counters);
        if (hit) REQUIRE(hit->object != static_cast<int>(scene.objects.size()) - 1);
    }
}

TEST_CASE("chapter 02 refuses a scene with anything but spheres, in one line")
{
    Scene scene = chapter02_scene();
    CHECK_NOTHROW(validate_spheres_only(scene));
    scene.add(make_plane(vec3(0, 200, 0), vec3(0, -1, 0)), flat_colour(vec3(1)));
    CHECK_THROWS_WITH_AS(validate_spheres_only(scene), "chapter 02 draws spheres only", SceneError);
}

TEST_CASE("a sphere's disc covers the pixels its analytic projection predicts, within 2%")
{
    // A sphere of radius r whose centre is at distance D straight ahead is seen inside a
    // cone of half-angle asin(r / D). On the screen plane at distance `focal` the cone cuts
    // a disc of radius focal * tan(asin(r / D)) = focal * r / sqrt(D^2 - r^2); pixels sit
    // on the integer lattice, so the hit count is about the disc's area.
    const Camera camera;
    for (const float radius : {60.0f, 150.0f, 300.0f}) {
        CAPTURE(radius);
        const float distance = 900.0f;
        Scene scene;
        scene.background = vec3(0);
        scene.add(Sphere{camera.eye + vec3(0, 0, distance), radius}, flat_colour(vec3(1)));
        const DirectionTable table(camera);
        Image image(camera.width, camera.height);
        Counters counters;
        render(scene, camera, table, image, counters);
        const double rho = double(camera.focal()) * radius /
                           std::sqrt(double(distance) * distance - double(radius) * radius);
        const double expected = std::numbers::pi * rho * rho;
        CHECK(double(counters.hits) == doctest::Approx(expected).epsilon(0.02));
    }
}
