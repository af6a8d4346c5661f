// Chapter 04: the ray-plane intersection, the plane in the scene, and the huge-sphere ground.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "chapters/04_planes/ground_lab.hpp"
#include "chapters/04_planes/planes.hpp"
#include "chapters/04_planes/ground_scene.hpp"

using namespace raystep;

TEST_CASE("a ray straight down onto the plane y = 200 hits at t = 200, exactly")
{
    const auto t = intersect_plane(vec3(0), vec3(0, 1, 0), vec3(0, 200, 0), vec3(0, -1, 0));
    REQUIRE(t);
    CHECK(*t == 200.0f);
}

TEST_CASE("a plane is hit from either side, and the normal's sign does not matter")
{
    const vec3 point(0, 0, 5), normal(0, 0, 1);
    const auto front = intersect_plane(vec3(0, 0, 0), vec3(0, 0, 1), point, normal);
    const auto back = intersect_plane(vec3(0, 0, 10), vec3(0, 0, -1), point, normal);
    const auto flipped = intersect_plane(vec3(0, 0, 0), vec3(0, 0, 1), point, -normal);
    REQUIRE(front);
    REQUIRE(back);
    REQUIRE(flipped);
    CHECK(*front == 5.0f);
    CHECK(*back == 5.0f);
    CHECK(*flipped == 5.0f);
}

TEST_CASE("a ray parallel to the plane misses it, also when it lies in the plane")
{
    CHECK_FALSE(intersect_plane(vec3(0, 1, 0), vec3(1, 0, 0), vec3(0), vec3(0, 1, 0)));
    CHECK_FALSE(intersect_plane(vec3(0, 0, 0), vec3(1, 0, 0), vec3(0), vec3(0, 1, 0)));
}

TEST_CASE("a plane behind the origin, or at tmin, is a miss")
{
    CHECK_FALSE(intersect_plane(vec3(0, 0, 0), vec3(0, 0, 1), vec3(0, 0, -3), vec3(0, 0, 1)));
    CHECK_FALSE(intersect_plane(vec3(0, 0, 0), vec3(0, 0, 1), vec3(0, 0, 3), vec3(0, 0, 1), 3.0f));
    CHECK(intersect_plane(vec3(0, 0, 0), vec3(0, 0, 1), vec3(0, 0, 3), vec3(0, 0, 1), 2.5f));
}

TEST_CASE("an oblique plane: the hit point lies on the plane to a few ulp")
{
    const Plane plane = make_plane(vec3(3, -2, 7), vec3(1, 2, -0.5f));
    const vec3 o(-40, 25, -90), d = glm::normalize(vec3(0.3f, -0.2f, 1.0f));
    const auto t = intersect_plane(o, d, plane.point, plane.normal);
    REQUIRE(t);
    const dvec3 p = dvec3(o) + double(*t) * dvec3(d);
    const double distance = glm::dot(p - dvec3(plane.point), dvec3(plane.normal));
    CHECK(std::abs(distance) < 4 * std::numeric_limits<float>::epsilon() * double(*t));
}

TEST_CASE("validate(Plane) rejects a zero, NaN or infinite normal and a NaN point")
{
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    CHECK_THROWS_AS(validate(Plane{vec3(0), vec3(0)}, "p"), SceneError);
    CHECK_THROWS_AS(validate(Plane{vec3(0), vec3(0, nan, 0)}, "p"), SceneError);
    CHECK_THROWS_AS(validate(Plane{vec3(0), vec3(inf, 0, 0)}, "p"), SceneError);
    CHECK_THROWS_AS(validate(Plane{vec3(nan, 0, 0), vec3(0, 1, 0)}, "p"), SceneError);
    CHECK_THROWS_WITH_AS(make_plane(vec3(0), vec3(0), "ground"),
                         doctest::Contains("ground: normal"), SceneError);
    CHECK_NOTHROW(validate(Plane{vec3(0), vec3(0, 1e-20f, 0)}, "p"));  // tiny but a direction
    const Plane p = make_plane(vec3(0), vec3(0, 3, 4));
    CHECK(p.normal.y == doctest::Approx(0.6f));
    CHECK(p.normal.z == doctest::Approx(0.8f));
}

TEST_CASE("validate(Scene) names the bad object")
{
    Scene scene = ground_scene();
    CHECK_NOTHROW(validate(scene));
    std::get<Sphere>(scene.objects[2].shape).radius = -1.0f;
    CHECK_THROWS_WITH_AS(validate(scene), doctest::Contains("sphere 2: radius"), SceneError);
    scene = ground_scene();
    std::get<Plane>(scene.objects.back().shape).normal = vec3(0);
    CHECK_THROWS_WITH_AS(validate(scene), doctest::Contains("plane 0: normal"), SceneError);
    scene = ground_scene();
    scene.lights[1].position.x = std::numeric_limits<float>::quiet_NaN();
    CHECK_THROWS_WITH_AS(validate(scene), doctest::Contains("light 1: position"), SceneError);
    scene = ground_scene();
    scene.objects.back().checker.size = -1.0f;
    CHECK_THROWS_WITH_AS(validate(scene), doctest::Contains("plane 0: checker size"), SceneError);
    // Objects are named by kind: a plane first does not renumber the spheres after it.
    Scene mixed;
    mixed.add(make_plane(vec3(0, 200, 0), vec3(0, -1, 0)), flat_colour(vec3(1)));
    mixed.add(Sphere{vec3(0), 1.0f}, flat_colour(vec3(1)));
    mixed.add(Sphere{vec3(0), 0.0f}, flat_colour(vec3(1)));
    CHECK_THROWS_WITH_AS(validate(mixed), doctest::Contains("sphere 1: radius"), SceneError);
}

TEST_CASE("the checker alternates between neighbouring squares, on both sides of zero")
{
    const Plane ground = make_plane(vec3(0, 200, 0), vec3(0, -1, 0));
    const Checker checker{vec3(0, 0, 1), 100.0f};
    const vec3 a(1, 0, 0);
    vec3 u, v;
    plane_axes(ground.normal, u, v);
    CHECK(std::abs(glm::dot(u, ground.normal)) < 1e-6f);
    CHECK(std::abs(glm::dot(v, ground.normal)) < 1e-6f);
    CHECK(std::abs(glm::dot(u, v)) < 1e-6f);
    const vec3 p = ground.point + 50.0f * u + 50.0f * v;
    const vec3 c00 = checker_colour(checker, a, surface_coordinates(ground, p));
    CHECK(checker_colour(checker, a, surface_coordinates(ground, p + 100.0f * u)) != c00);
    CHECK(checker_colour(checker, a, surface_coordinates(ground, p + 100.0f * v)) != c00);
    CHECK(checker_colour(checker, a, surface_coordinates(ground, p + 100.0f * u + 100.0f * v)) == c00);
    CHECK(checker_colour(checker, a, surface_coordinates(ground, p - 100.0f * u)) != c00);
    CHECK(checker_colour(checker, a, surface_coordinates(ground, p - 200.0f * u)) == c00);
    CHECK(checker_colour(Checker{vec3(0), 0.0f}, a, surface_coordinates(ground, p)) == a);  // no pattern
}

TEST_CASE("closest hit over spheres and planes: a sphere in front of the plane wins")
{
    Scene scene;
    scene.add(Sphere{{0, 0, 100}, 10}, Material{});
    scene.add(make_plane(vec3(0, 0, 200), vec3(0, 0, 1)), Material{});
    Counters counters;
    const auto hit = closest_hit({vec3(0), vec3(0, 0, 1)}, scene, counters);
    REQUIRE(hit);
    CHECK(hit->object == 0);
    CHECK(hit->t == doctest::Approx(90.0f));
    const auto beside = closest_hit({vec3(50, 0, 0), vec3(0, 0, 1)}, scene, counters);
    REQUIRE(beside);
    CHECK(beside->object == 1);
    CHECK(beside->t == 200.0f);
    CHECK(counters.intersection_tests == 4);
    CHECK(counters.hits == 2);
}

TEST_CASE("the flat render tests every object once per pixel, and the ground fills the bottom row")
{
    const Scene scene = ground_scene();
    Camera camera;
    camera.width = 64;
    camera.height = 48;
    const DirectionTable table(camera);
    Image image(64, 48);
    Counters counters;
    render_flat(scene, camera, table, image, counters);
    CHECK(counters.primary_rays == 64 * 48);
    CHECK(counters.intersection_tests == 64 * 48 * 6);
    CHECK(counters.shadow_rays == 0);
    CHECK(counters.reflection_rays == 0);
    // The top row sees only sky.
    for (int x = 0; x < 64; ++x) CHECK(image.pixel(x, 0)[2] == to_byte(scene.background.b));
}

TEST_CASE("near the horizon the ray passes over the huge sphere: no reference, no error figure")
{
    const GroundError e = ground_error(Camera{}, 242, kGroundY);
    CHECK(e.plane_hit);
    CHECK_FALSE(e.sphere_hit);
    CHECK_FALSE(ground_error(Camera{}, 240, kGroundY).plane_hit);  // the horizon row: parallel
    CHECK_FALSE(ground_error(Camera{}, 100, kGroundY).plane_hit);  // the sky
    CHECK(e.t == doctest::Approx(25500.8).epsilon(1e-5));  // the plane is still hit
}

TEST_CASE("the ground as a plane is exact to an ulp; as a float sphere of radius 1e6 it is not")
{
    const Camera camera;
    for (const int row : {479, 400, 300, 260, 245}) {
        CAPTURE(row);
        const GroundError e = ground_error(camera, row, kGroundY);
        REQUIRE(e.sphere_hit);
        CHECK(e.plane_ulps <= 1.0);
        CHECK(e.robust_ulps > 100.0);
        CHECK(e.algebraic_ulps > 100.0);
        CHECK(e.robust_units > 0.01);
        // The sphere curves away from the plane: its true hit is a little farther.
        CHECK(e.sphere_t >= e.t);
    }
}
