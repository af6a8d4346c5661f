// Chapter 12's smooth shading (smooth.hpp): the blended normal is each corner's own at that
// corner, the lifted point is the point itself where the normals are the flat one, and on the
// terminator picture Hanika's lifted point leaves no shadow ray stopped by its own sphere, where
// the flat start leaves some.
#include <doctest/doctest.h>

#include <array>

#include "chapters/12_triangles/smooth.hpp"
#include "chapters/12_triangles/terminator_lab.hpp"

using namespace raystep;

TEST_CASE("smooth: barycentric weights at the corners, and the corner normals there")
{
    const Triangle t{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
    CHECK(barycentric_at(t, t.a) == dvec3(1, 0, 0));
    CHECK(barycentric_at(t, t.b) == dvec3(0, 1, 0));
    CHECK(barycentric_at(t, t.c) == dvec3(0, 0, 1));
    const dvec3 middle = barycentric_at(t, vec3(0.5f, 0.5f, 0.0f));
    CHECK(middle.x == doctest::Approx(0.5));
    CHECK(middle.y == doctest::Approx(0.25));
    const std::array<vec3, 3> n{glm::normalize(vec3(-1, 0, 1)), glm::normalize(vec3(1, 0, 1)),
                                glm::normalize(vec3(0, 1, 1))};
    for (int i = 0; i < 3; ++i) {
        const vec3 corner = i == 0 ? t.a : (i == 1 ? t.b : t.c);
        const vec3 got = smooth_normal(t, n, corner);
        CHECK(glm::length(got - n[static_cast<std::size_t>(i)]) < 1e-6f);
    }
    CHECK(std::abs(glm::length(smooth_normal(t, n, vec3(0.3f, 0.4f, 0.0f))) - 1.0f) < 1e-6f);
}

TEST_CASE("smooth: the lifted point is the point on a flat patch, and above it on a curved one")
{
    const Triangle t{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
    const vec3 up(0, 0, 1);
    const vec3 p(0.5f, 0.5f, 0.0f);
    CHECK(lifted_point(t, {up, up, up}, p) == p);
    // Normals leaning outward, as on a sphere seen from outside: the point rises along +z.
    const std::array<vec3, 3> n{glm::normalize(vec3(-1, -1, 2)), glm::normalize(vec3(1, 0, 2)),
                                glm::normalize(vec3(0, 1, 2))};
    const vec3 lifted = lifted_point(t, n, p);
    CHECK(lifted.z > 0.0f);
    CHECK(std::abs(lifted.x - p.x) < 0.2f);
    // At a corner nothing moves: the point is on that corner's tangent plane.
    CHECK(glm::length(lifted_point(t, n, t.a) - t.a) < 1e-6f);
}

TEST_CASE("smooth: on the terminator picture the lifted point stops the self-shadowing")
{
    Camera camera;
    camera.width = 160;
    camera.height = 120;
    Image image(camera.width, camera.height);
    const TerminatorCounts counts = draw_terminator_picture(camera, image);
    MESSAGE("terminator: flat start ", counts.self_shadowed[0], " of ", counts.lit_by_blended[0],
            " stopped; lifted ", counts.self_shadowed[1], " of ", counts.lit_by_blended[1]);
    CHECK(counts.lit_by_blended[0] == counts.lit_by_blended[1]);  // mirror images of each other
    CHECK(counts.lit_by_blended[0] > 300);
    CHECK(counts.self_shadowed[0] > 10);
    CHECK(counts.self_shadowed[1] == 0);
}
