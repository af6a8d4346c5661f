// The meshes a program makes (common/shapes/mesh_shapes.hpp): here the terrain, the open one.
// The icosphere and the cube are tested where their closedness matters, with the triangle
// tests (test_triangle.cpp).
#include <doctest/doctest.h>

#include <cstring>
#include <stdexcept>

#include "common/shapes/mesh_shapes.hpp"
#include "common/shapes/triangle.hpp"

using namespace raystep;

TEST_CASE("terrain: 2 n^2 triangles over (n + 1)^2 corners, every one facing up (-y)")
{
    for (const int n : {1, 2, 7, 64}) {
        const Mesh m = terrain(n, dvec3(10.0, 400.0, -20.0), 3000.0, 250.0);
        CHECK(m.triangles.size() == 2u * n * n);
        CHECK(m.vertices.size() == static_cast<std::size_t>(n + 1) * (n + 1));
        int facing_down = 0, zero_area = 0;
        for (std::size_t i = 0; i < m.triangles.size(); ++i) {
            const Triangle t = triangle_of(m, i);
            zero_area += has_zero_area(t);
            facing_down += !(geometric_normal(t).y < 0.0f);
        }
        CHECK(facing_down == 0);
        CHECK(zero_area == 0);
    }
}

TEST_CASE("terrain: spans the square it is given, heights from its plane up to `height` above")
{
    const Mesh m = terrain(100, dvec3(10.0, 400.0, -20.0), 3000.0, 250.0);
    const BoundingBox b = mesh_bounds(m);
    CHECK(b.lo.x == doctest::Approx(10.0 - 1500.0));
    CHECK(b.hi.x == doctest::Approx(10.0 + 1500.0));
    CHECK(b.lo.z == doctest::Approx(-20.0 - 1500.0));
    CHECK(b.hi.z == doctest::Approx(-20.0 + 1500.0));
    CHECK(b.hi.y <= 400.0f);          // no corner below the plane (y points down)
    CHECK(b.lo.y >= 400.0f - 250.0f);  // nor above the height
    // Hills, not a plane: the heights use most of their range.
    CHECK(b.hi.y - b.lo.y > 0.5f * 250.0f);
}

TEST_CASE("terrain: the same corners, bit for bit, every time")
{
    const Mesh a = terrain(33, dvec3(0.0), 1.0, 0.25), b = terrain(33, dvec3(0.0), 1.0, 0.25);
    REQUIRE(a.vertices.size() == b.vertices.size());
    CHECK(std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(vec3)) == 0);
    CHECK(a.triangles == b.triangles);
}

TEST_CASE("terrain: refuses fewer than 1 or more than 4096 squares a side")
{
    CHECK_THROWS_AS(terrain(0), std::invalid_argument);
    CHECK_THROWS_AS(terrain(4097), std::invalid_argument);
}
