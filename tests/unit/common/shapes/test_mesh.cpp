// The mesh's own functions (common/shapes/mesh.hpp): its box, mesh_bounds, which only the
// corners of triangles make; and placed_in_box, which scales and moves a model (an OBJ file's,
// chapter 12) so that its box has a given centre and largest side.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "common/shapes/mesh.hpp"
#include "common/shapes/triangle.hpp"

using namespace raystep;

namespace {

// Two triangles in the box (0..2, 0..1, 0..4), and a vertex far away that no triangle uses.
Mesh two_triangles()
{
    Mesh m;
    m.vertices = {{0, 0, 0}, {2, 0, 0}, {2, 1, 4}, {0, 1, 4}, {1000, -1000, 1000}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    m.normals = {{0, 0.6f, 0.8f}};
    m.normal_indices = {{0, 0, 0}, {0, 0, 0}};
    return m;
}

}  // namespace

TEST_CASE("mesh: mesh_bounds is the box of the triangles' corners, not of every vertex")
{
    const BoundingBox box = mesh_bounds(two_triangles());
    CHECK(box.lo == vec3(0, 0, 0));
    CHECK(box.hi == vec3(2, 1, 4));
    CHECK(is_empty(mesh_bounds(Mesh{})));
    CHECK_FALSE(is_empty(box));
}

TEST_CASE("mesh: placed_in_box gives the box its centre and largest side, the same scale each way")
{
    const Mesh placed = placed_in_box(two_triangles(), vec3(10, 0, -3), 2.0f);
    const BoundingBox box = mesh_bounds(placed);
    // Scale 2 / 4 = 0.5 about the centre (1, 0.5, 2): every number here is exact in float.
    CHECK(box.lo == vec3(9.5f, -0.25f, -4.0f));
    CHECK(box.hi == vec3(10.5f, 0.25f, -2.0f));
    CHECK(placed.vertices[4] == vec3(10.0f + 499.5f, -500.25f, -3.0f + 499.0f));  // moved along
    CHECK(placed.triangles == two_triangles().triangles);
    CHECK(placed.normals == two_triangles().normals);
    for (std::size_t i = 0; i < placed.triangles.size(); ++i)
        CHECK(geometric_normal(triangle_of(placed, i)) ==
              geometric_normal(triangle_of(two_triangles(), i)));
}

TEST_CASE("mesh: placed_in_box rounds each corner once, from double")
{
    // The scale is 1/3: each corner is centre + (corner - 1/2 of the box) / 3, in double, then
    // rounded to float.
    Mesh m;
    m.vertices = {{0, 0, 0}, {3, 0, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}};
    const Mesh placed = placed_in_box(m, vec3(0.1f, 0, 0), 1.0f);
    CHECK(placed.vertices[0].x == float(double(0.1f) - 0.5));
    CHECK(placed.vertices[1].x == float(double(0.1f) + 0.5));
    CHECK(placed.vertices[2].y == float((1.0 - 0.5) / 3.0));
}

TEST_CASE("mesh: placed_in_box refuses what it cannot place")
{
    CHECK_THROWS_WITH_AS(placed_in_box(Mesh{}, vec3(0), 1.0f),
                         "placed_in_box: the mesh has no triangles to place", SceneError);
    Mesh point;
    point.vertices = {{1, 2, 3}};
    point.triangles = {{0, 0, 0}};
    CHECK_THROWS_WITH_AS(placed_in_box(point, vec3(0), 1.0f),
                         "placed_in_box: the mesh's corners are all one point (1, 2, 3), which no "
                         "scale makes 1 across",
                         SceneError);
    CHECK_THROWS_AS(placed_in_box(two_triangles(), vec3(0), 0.0f), SceneError);
    CHECK_THROWS_AS(placed_in_box(two_triangles(), vec3(std::nanf("")), 1.0f), SceneError);
    // The far vertex, 1000 away, lands past float's range when the box is made 3e38 across.
    CHECK_THROWS_WITH_AS(placed_in_box(two_triangles(), vec3(0), 3e38f),
                         "placed_in_box: vertex 5 must be finite, got (inf, -inf, inf)",
                         SceneError);
}
