// Chapter 06: shadow rays, the any-hit query, and where a spawned ray starts (pbrt-v4 6.8).
#include <doctest/doctest.h>

#include <cmath>

#include "chapters/06_shadows/acne_lab.hpp"
#include "chapters/06_shadows/anyhit_lab.hpp"
#include "chapters/06_shadows/shadows.hpp"
#include "chapters/04_planes/ground_scene.hpp"

using namespace raystep;

TEST_CASE("no spawned ray finds its own sphere again: radius 1e-4 to 1e4, centres up to 1e6 away")
{
    // The test of pbrt-v4's shapes_test.cpp, in our words: random spheres, random hit points,
    // many rays into the outer hemisphere of each.
    // Spheres smaller than a few float spacings at their centre cannot be drawn in float at
    // all (shadows.hpp, resolvable()) and are skipped: about one in six of these.
    for (const std::uint32_t seed : {2024u, 1u, 4u}) {
        CAPTURE(seed);
        const SpawnStats s = spawn_trials(seed, 400, 1e-4, 1e4, 1.0, 1e6, 25, 40);
        CHECK(s.unresolvable > 0);
        CHECK(s.unresolvable < 100);
        CHECK(s.points > 8000);
        CHECK(s.rays > 300000);
        CHECK(s.offset_self_hits == 0);
        // Without the offset, about half of them do (this is the acne).
        CHECK(s.naive_self_hits > s.rays / 4);
    }
}

TEST_CASE("a sphere below the float spacing at its centre counts as unresolvable")
{
    CHECK_FALSE(resolvable(Sphere{vec3(1e6f, 0, 0), 1e-4f}));  // floats there are 0.0625 apart
    CHECK_FALSE(resolvable(Sphere{vec3(0, -3e4f, 0), 0.01f}));  // 0.002 apart
    CHECK(resolvable(Sphere{vec3(1e6f, 0, 0), 10.0f}));
    CHECK(resolvable(Sphere{vec3(0), 1e-30f}));  // at the origin floats are dense
}

TEST_CASE("a fixed epsilon fails a big sphere far out, and a small scene; the offset fails neither")
{
    // A planet: radius 1e4, 1e6 from the origin. The rough point is off by far more than 1e-3.
    const SpawnStats big = spawn_trials(11, 20, 1e4, 1e4, 1e6, 1e6, 20, 20);
    CHECK(big.rays > 5000);
    CHECK(big.epsilon_self_hits > big.rays / 10);
    CHECK(big.offset_self_hits == 0);
    CHECK(big.offset_missed == 0);
    // A marble scene: radius 1e-4, 1e-2 from the origin. A blocker 1e-4 away is inside 1e-3.
    const SpawnStats small = spawn_trials(12, 20, 1e-4, 1e-4, 1e-2, 1e-2, 20, 20);
    CHECK(small.blockers > 300);
    CHECK(small.epsilon_missed == small.blockers);
    CHECK(small.offset_missed == 0);
    CHECK(small.offset_self_hits == 0);
}

TEST_CASE("no spawned ray finds its own plane again, for random planes and points")
{
    Random rng(77);
    std::uint64_t rays = 0, self_hits = 0, naive_self_hits = 0;
    for (int i = 0; i < 300; ++i) {
        const double distance = rng.log_uniform(1.0, 1e6);  // one draw per statement
        const vec3 q(distance * rng.unit_vector());
        const Plane plane = make_plane(q, vec3(rng.unit_vector()));
        for (int j = 0; j < 20; ++j) {
            const double away = rng.log_uniform(1e-2, 1e5);
            const vec3 o = q + vec3(away * rng.unit_vector());
            const vec3 d = vec3(rng.unit_vector());
            const auto t = intersect_plane(o, d, plane.point, plane.normal);
            if (!t) continue;
            const vec3 rough = o + *t * d;
            const SurfacePoint at = surface_point(plane, rough);
            const vec3 n = facing(plane.normal, d);
            for (int k = 0; k < 20; ++k) {
                vec3 w(rng.unit_vector());
                if (glm::dot(w, n) < 0.0f) w = -w;
                if (!(glm::dot(w, n) > 0.0f)) continue;
                ++rays;
                if (intersect_plane(offset_ray_origin(at.point, at.error, n, w), w, plane.point,
                                    plane.normal))
                    ++self_hits;
                if (intersect_plane(rough, w, plane.point, plane.normal)) ++naive_self_hits;
            }
        }
    }
    CHECK(rays > 50000);
    CHECK(self_hits == 0);
    CHECK(naive_self_hits > 0);
}

TEST_CASE("the offset: none without error, and to the side the ray leaves by")
{
    const vec3 p(1, 2, 3), n(0, 1, 0);
    CHECK(offset_ray_origin(p, vec3(0), n, vec3(0, 1, 0)) == p);
    const vec3 up = offset_ray_origin(p, vec3(1e-3f), n, vec3(0.3f, 0.5f, 0));
    const vec3 down = offset_ray_origin(p, vec3(1e-3f), n, vec3(0.3f, -0.5f, 0));
    CHECK(up.x == p.x);
    CHECK(up.y > p.y + 1e-3f);
    CHECK(down.y < p.y - 1e-3f);
    CHECK(up.y < p.y + 1.01e-3f);
    CHECK(gamma(1) > 0x1p-24f);
    CHECK(gamma(5) == doctest::Approx(5 * 0x1p-24).epsilon(1e-6));
}

TEST_CASE("reprojection puts the point on the sphere, with an error bound that covers it")
{
    const Sphere s{{1e5f, -3e4f, 2e5f}, 500.0f};
    Random rng(3);
    for (int i = 0; i < 1000; ++i) {
        const double radius = 500.0 + rng.uniform(-1.0, 1.0);
        const vec3 rough = s.centre + vec3(radius * rng.unit_vector());
        const SurfacePoint at = surface_point(s, rough);
        const double distance = glm::length(dvec3(at.point) - dvec3(s.centre)) - 500.0;
        // |distance| is at most the error box's reach along the (radial) normal.
        const vec3 n = outward_normal(s, at.point);
        REQUIRE(std::abs(distance) <= double(glm::dot(glm::abs(n), at.error)));
    }
}

TEST_CASE("occluded: a blocker between point and light, but not beyond the light or behind")
{
    Scene scene;
    scene.add(Sphere{{0, 0, 10}, 1}, Material{});
    scene.add(Sphere{{0, 0, 50}, 1}, Material{});
    const Ray ray{{0, 0, 0}, {0, 0, 1}};
    Counters c;
    CHECK(occluded(ray, 20.0f, scene, c));
    CHECK(c.intersection_tests == 1);  // stopped at the first blocker
    CHECK(c.hits == 1);
    Counters c2;
    CHECK_FALSE(occluded(ray, 5.0f, scene, c2));  // the light is before both spheres
    CHECK(c2.intersection_tests == 2);
    CHECK_FALSE(occluded({{0, 0, 60}, {0, 0, 1}}, 100.0f, scene, c2));  // both behind
    scene.add(make_plane(vec3(0, 0, 5), vec3(0, 0, 1)), Material{});
    CHECK(occluded({{5, 0, 0}, {0, 0, 1}}, 20.0f, scene, c2));  // the plane blocks
}

TEST_CASE("a light behind the surface costs no shadow ray, and no lights cost none at all")
{
    Scene scene;
    scene.add(make_plane(vec3(0, 200, 0), vec3(0, -1, 0)), Material{});
    scene.lights.push_back({{0, 500, 0}, vec3(1)});  // under the ground: behind it
    const Ray ray{{0, 0, -600}, glm::normalize(vec3(0, 1, 1))};
    Counters c;
    const auto hit = closest_hit(ray, scene, c);
    REQUIRE(hit);
    const vec3 colour = shade(scene, ray, *hit, c);
    CHECK(c.shadow_rays == 0);
    CHECK(colour == vec3(0.1f));  // the default material: ambient 0.1 of colour 1 only
    scene.lights.push_back({{0, -500, 0}, vec3(1)});  // above: one shadow ray
    shade(scene, ray, *hit, c);
    CHECK(c.shadow_rays == 1);
}

TEST_CASE("the render traces one shadow ray per hit and light in front, and any-hit agrees")
{
    Scene scene = ground_scene();
    Camera camera;
    camera.width = 80;
    camera.height = 60;
    const DirectionTable table(camera);
    Image image(80, 60);
    Counters c;
    render_shadowed(scene, camera, table, image, c);
    const std::vector<ShadowRay> queries = frame_shadow_rays(scene, camera, table);
    CHECK(c.shadow_rays == queries.size());
    CHECK(c.reflection_rays == 0);
    CHECK(c.primary_rays == 80 * 60);
    // Far fewer than lights x pixels: misses and lights behind surfaces spawn nothing.
    CHECK(c.shadow_rays < 2 * 80 * 60);
    Counters a, b;
    std::uint64_t blocked = 0;
    for (const ShadowRay& q : queries) {
        const bool any = occluded(q.ray, q.distance, scene, a);
        REQUIRE(any == blocked_by_closest_hit(q, scene, b));
        blocked += any;
    }
    CHECK(blocked > 0);
    CHECK(a.intersection_tests < b.intersection_tests);
    // Without lights: no shadow ray at all.
    scene.lights.clear();
    Counters dark;
    render_shadowed(scene, camera, table, image, dark);
    CHECK(dark.shadow_rays == 0);
}

TEST_CASE("the naive origin shows acne: many lit points find their own surface")
{
    const Scene scene = ground_scene();
    Camera camera;
    camera.width = 80;
    camera.height = 60;
    const DirectionTable table(camera);
    Image good(80, 60), bad(80, 60);
    Counters cg, cb;
    render_shadowed(scene, camera, table, good, cg);
    render_shadowed(scene, camera, table, bad, cb, ShadowOrigin::naive);
    CHECK(cg.shadow_rays == cb.shadow_rays);
    std::size_t darker = 0;
    for (std::size_t i = 0; i < good.bytes().size(); ++i) darker += bad.bytes()[i] < good.bytes()[i];
    CHECK(darker > good.bytes().size() / 20);
}
