// Chapter 12's BVH (chapters/12_triangles/bvh.hpp) and its box test (box.hpp). The promise
// under test: through the tree, a ray finds exactly what a loop over every triangle finds, the
// same t and the same triangle, and the same yes or no for "any hit below tmax"; only faster.
// Both sides use the watertight test (common/shapes/triangle.hpp) with one WatertightRay per
// ray, so a triangle's t is the same bits either way, and ties are resolved by one rule: of
// equal t, the lowest triangle index. Seeded (common/maths/random.hpp): the same rays every run.
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "chapters/12_triangles/bvh.hpp"
#include "common/maths/random.hpp"
#include "common/shapes/mesh_shapes.hpp"
#include "common/shapes/triangle.hpp"

using namespace raystep;
using namespace raystep::triangles;

namespace {

std::vector<BoundingBox> boxes_of(const std::vector<Triangle>& triangles)
{
    std::vector<BoundingBox> boxes;
    boxes.reserve(triangles.size());
    for (const Triangle& t : triangles) boxes.push_back(box_of(t));
    return boxes;
}

struct Scene {
    std::vector<Triangle> triangles;
    Bvh bvh;
    explicit Scene(std::vector<Triangle> tris, int max_depth = Bvh::kMaxDepth)
        : triangles(std::move(tris)), bvh(build_bvh(boxes_of(triangles), max_depth))
    {
    }
};

struct TestRay {
    vec3 origin, direction;
};

std::optional<float> watertight_t(const Triangle& triangle, const WatertightRay& ray)
{
    const std::optional<TriangleHit> h = intersect_watertight(triangle, ray);
    return h ? std::optional<float>(h->t) : std::nullopt;
}

// ---- Brute force: every triangle, in index order. A later triangle replaces the best only
// when strictly nearer, so of equal t the lowest index wins: the BVH's rule.

struct BruteHit {
    std::optional<BvhHit> hit;
    bool tie = false;  // another triangle has exactly the same t
};

BruteHit brute_closest(const std::vector<Triangle>& triangles, const TestRay& r, float tmax)
{
    const WatertightRay ray = make_watertight_ray(r.origin, r.direction);
    BruteHit out;
    for (int i = 0; i < static_cast<int>(triangles.size()); ++i) {
        const std::optional<float> t = watertight_t(triangles[static_cast<std::size_t>(i)], ray);
        if (!t || !(*t < tmax)) continue;
        if (out.hit && *t == out.hit->t) out.tie = true;
        if (!out.hit || *t < out.hit->t) out = {BvhHit{*t, i}, false};
    }
    return out;
}

bool brute_any(const std::vector<Triangle>& triangles, const TestRay& r, float tmax)
{
    const WatertightRay ray = make_watertight_ray(r.origin, r.direction);
    for (const Triangle& triangle : triangles) {
        const std::optional<float> t = watertight_t(triangle, ray);
        if (t && *t < tmax) return true;
    }
    return false;
}

// ---- The same questions through the tree.

std::optional<BvhHit> bvh_closest(const Scene& s, const TestRay& r, float tmax,
                                  TraversalCounters& c)
{
    const WatertightRay ray = make_watertight_ray(r.origin, r.direction);
    return closest(s.bvh, make_box_ray(r.origin, r.direction), tmax, c, [&](int p, float) {
        return watertight_t(s.triangles[static_cast<std::size_t>(p)], ray);
    });
}

bool bvh_any(const Scene& s, const TestRay& r, float tmax, TraversalCounters& c)
{
    const WatertightRay ray = make_watertight_ray(r.origin, r.direction);
    return any(s.bvh, make_box_ray(r.origin, r.direction), tmax, c, [&](int p, float) {
        return watertight_t(s.triangles[static_cast<std::size_t>(p)], ray);
    });
}

bool same(const std::optional<BvhHit>& a, const std::optional<BvhHit>& b)
{
    if (!a || !b) return a.has_value() == b.has_value();
    return a->t == b->t && a->primitive == b->primitive;
}

struct Agreement {
    int rays = 0, hits = 0, ties = 0, closest_wrong = 0, any_wrong = 0;
};

// One ray: the closest hit with no limit and with a random tmax; any hit below tmax for no
// limit, a random tmax, and tmax at the closest hit's t and one float either side of it (a
// hit exactly at tmax is not below it).
void compare(const Scene& s, const TestRay& r, Random& random, Agreement& a)
{
    TraversalCounters c;
    ++a.rays;
    const BruteHit brute = brute_closest(s.triangles, r, INFINITY);
    a.closest_wrong += !same(brute.hit, bvh_closest(s, r, INFINITY, c));
    a.hits += brute.hit.has_value();
    a.ties += brute.tie;
    const float scale = brute.hit ? 2.0f * brute.hit->t : 10.0f;
    const float limit = random.uniform_float(0.0f, scale);
    a.closest_wrong += !same(brute_closest(s.triangles, r, limit).hit, bvh_closest(s, r, limit, c));
    std::vector<float> limits = {INFINITY, limit};
    if (brute.hit) {
        const float t = brute.hit->t;
        limits.insert(limits.end(), {t, next_float_down(t), next_float_up(t)});
    }
    for (float tmax : limits)
        a.any_wrong += brute_any(s.triangles, r, tmax) != bvh_any(s, r, tmax, c);
}

void check(const Agreement& a, const std::string& what, int min_hits)
{
    MESSAGE(what, ": ", a.rays, " rays, ", a.hits, " hits, ", a.ties,
            " ties at the closest t; wrong: ", a.closest_wrong, " closest, ", a.any_wrong, " any");
    CAPTURE(what);
    CHECK(a.closest_wrong == 0);
    CHECK(a.any_wrong == 0);
    CHECK(a.hits >= min_hits);  // the rays do hit, so the comparison means something
}

// ---- Rays. Direction lengths from 1/16 to 16: neither test may assume a unit direction.

vec3 scaled_direction(Random& random, const dvec3& d)
{
    const double length = std::exp2(random.uniform(-4, 4));
    return vec3(length * glm::normalize(d));
}

// From 1.5 to 4 sizes from the centre, aimed within 1.2 sizes of it (some miss).
TestRay ray_from_outside(Random& random, const dvec3& centre, double size)
{
    const dvec3 from = random.unit_vector();
    const double distance = size * random.uniform(1.5, 4.0);
    const dvec3 origin = centre + distance * from;
    const dvec3 aim = centre + random.in_ball(1.2 * size);
    return {vec3(origin), scaled_direction(random, aim - origin)};
}

TestRay ray_from_inside(Random& random, const dvec3& centre, double radius)
{
    const dvec3 origin = centre + random.in_ball(radius);
    return {vec3(origin), scaled_direction(random, random.unit_vector())};
}

TestRay ray_from_far(Random& random, const dvec3& centre, double size, double distance)
{
    const dvec3 origin = centre + distance * random.unit_vector();
    const dvec3 aim = centre + random.in_ball(size);
    return {vec3(origin), scaled_direction(random, aim - origin)};
}

// Along +-x, +-y or +-z, through a random point of the ball: two components of the direction
// are zero (with either sign, as 1 / -0 = -inf), so two reciprocals are infinite.
TestRay axis_parallel_ray(Random& random, const dvec3& centre, double size)
{
    const int axis = random.below(3);
    const float sign = random.below(2) ? 1.0f : -1.0f;
    vec3 direction(random.below(2) ? 0.0f : -0.0f, random.below(2) ? 0.0f : -0.0f, 0.0f);
    direction[axis] = sign * std::exp2(static_cast<float>(random.below(9) - 4));
    const vec3 through = vec3(centre + random.in_ball(size));
    vec3 origin = through;
    origin[axis] -= sign * static_cast<float>(3.0 * size);
    return {origin, direction};
}

// Aimed at a target on the surface, from inside (near the centre) or from outside.
TestRay ray_at(Random& random, const vec3& target, const dvec3& centre, double size, bool inside)
{
    const dvec3 out = glm::normalize(dvec3(target) - centre) + 0.3 * random.in_ball(1.0);
    const dvec3 origin =
        inside ? centre + random.in_ball(0.3 * size)
               : dvec3(target) + size * random.uniform(0.5, 3.0) * glm::normalize(out);
    return {vec3(origin), scaled_direction(random, dvec3(target) - origin)};
}

// Grazing a triangle of the list: through a random point of it, at 1e-1 to 1e-5 radians to its
// plane, from its outer side (or its inner one, for a mesh seen from inside), so the ray meets
// it, and its neighbours on a curved mesh, nearly edge-on.
TestRay grazing_ray(Random& random, const std::vector<Triangle>& triangles)
{
    const Triangle& t =
        triangles[static_cast<std::size_t>(random.below(static_cast<int>(triangles.size())))];
    const double u = random.uniform();
    const double v = random.uniform() * (1.0 - u);
    const dvec3 through = dvec3(t.a) + u * dvec3(t.b - t.a) + v * dvec3(t.c - t.a);
    const dvec3 normal = dvec3(geometric_normal(t));
    const dvec3 tangent = glm::normalize(glm::cross(normal, random.unit_vector()));
    const double angle = random.log_uniform(1e-5, 1e-1);
    const double side = random.below(2) ? 1.0 : -1.0;
    const dvec3 direction = std::cos(angle) * tangent - side * std::sin(angle) * normal;
    const double size = glm::length(dvec3(t.b - t.a));
    const dvec3 origin = through - size * random.uniform(0.5, 20.0) * direction;
    return {vec3(origin), scaled_direction(random, direction)};
}

// Every corner, and every edge's midpoint and a random point on it: where the leaves' boxes
// have their faces, and where two or more triangles meet.
std::vector<vec3> corner_and_edge_targets(const Mesh& mesh, Random& random)
{
    std::vector<vec3> targets(mesh.vertices);
    for (const auto& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            if (t[k] > t[(k + 1) % 3]) continue;  // each edge once (closed meshes: once each way)
            const vec3 p = mesh.vertices[static_cast<std::size_t>(t[k])];
            const vec3 q = mesh.vertices[static_cast<std::size_t>(t[(k + 1) % 3])];
            const float s = random.uniform_float(0.0f, 1.0f);
            targets.push_back(p + 0.5f * (q - p));
            targets.push_back(p + s * (q - p));
        }
    return targets;
}

// Thin random triangles in a cube 2 across: each 0.1 to 0.6 long and 5 to 100 times thinner,
// at all orientations, so that their boxes overlap everywhere.
std::vector<Triangle> thin_soup(Random& random, int n)
{
    std::vector<Triangle> soup;
    while (static_cast<int>(soup.size()) < n) {
        const float x = random.uniform_float(-1, 1);
        const float y = random.uniform_float(-1, 1);
        const float z = random.uniform_float(-1, 1);
        const vec3 p(x, y, z);
        const double length = random.uniform(0.1, 0.6);
        const double width = length / random.uniform(5, 100);
        const dvec3 along = length * random.unit_vector();
        const dvec3 across = width * random.unit_vector();
        const Triangle t{p, vec3(dvec3(p) + along), vec3(dvec3(p) + 0.5 * along + across)};
        if (!has_zero_area(t)) soup.push_back(t);
    }
    return soup;
}

}  // namespace

// ---- Brute force and the tree agree.

TEST_CASE("bvh: closest and any agree with brute force on the level-4 icosphere")
{
    const Scene s(triangles_of(icosphere(4)));
    Random random(1);
    Agreement outside, inside, far;
    for (int i = 0; i < 3000; ++i)
        compare(s, ray_from_outside(random, dvec3(0.0), 1.0), random, outside);
    for (int i = 0; i < 3000; ++i)
        compare(s, ray_from_inside(random, dvec3(0.0), 0.9), random, inside);
    for (int i = 0; i < 1000; ++i)
        compare(s, ray_from_far(random, dvec3(0.0), 1.0, 1e6), random, far);
    Agreement grazing;
    for (int i = 0; i < 3000; ++i) compare(s, grazing_ray(random, s.triangles), random, grazing);
    check(outside, "icosphere 4, from outside", 1500);
    check(grazing, "icosphere 4, grazing", 1500);
    check(inside, "icosphere 4, from inside", 3000);
    check(far, "icosphere 4, from 1e6 away", 500);
}

TEST_CASE("bvh: closest and any agree with brute force on the level-6 icosphere")
{
    const Scene s(triangles_of(icosphere(6, dvec3(3, -2, 5), 2.0)));
    Random random(2);
    Agreement outside, inside;
    for (int i = 0; i < 300; ++i)
        compare(s, ray_from_outside(random, dvec3(3, -2, 5), 2.0), random, outside);
    for (int i = 0; i < 300; ++i)
        compare(s, ray_from_inside(random, dvec3(3, -2, 5), 1.8), random, inside);
    check(outside, "icosphere 6, from outside", 150);
    check(inside, "icosphere 6, from inside", 300);
}

TEST_CASE("bvh: closest and any agree with brute force on 5000 thin random triangles")
{
    Random random(3);
    const Scene s(thin_soup(random, 5000));
    Agreement outside, inside;
    for (int i = 0; i < 3000; ++i)
        compare(s, ray_from_outside(random, dvec3(0.0), 1.8), random, outside);
    for (int i = 0; i < 3000; ++i)
        compare(s, ray_from_inside(random, dvec3(0.0), 1.0), random, inside);
    check(outside, "thin soup, from outside", 500);
    check(inside, "thin soup, from inside", 500);
}

TEST_CASE("bvh: closest and any agree with brute force on a cube (boxes of zero thickness)")
{
    // Each face's two triangles lie in one plane x, y or z = +-1: their boxes are flat.
    const Scene s(triangles_of(cube(dvec3(0.5, 0.25, -0.125), 1.0)));
    Random random(4);
    Agreement outside, inside, axis;
    for (int i = 0; i < 3000; ++i)
        compare(s, ray_from_outside(random, dvec3(0.5, 0.25, -0.125), 1.0), random, outside);
    for (int i = 0; i < 3000; ++i)
        compare(s, ray_from_inside(random, dvec3(0.5, 0.25, -0.125), 0.9), random, inside);
    for (int i = 0; i < 3000; ++i)
        compare(s, axis_parallel_ray(random, dvec3(0.5, 0.25, -0.125), 1.2), random, axis);
    check(outside, "cube, from outside", 1000);
    check(inside, "cube, from inside", 3000);
    check(axis, "cube, axis-parallel", 1000);
}

// The mesh twice over, the second copy wound the other way: each triangle and its copy give
// the same t for every ray (the weights and det change sign together), a tie on every hit.
std::vector<Triangle> twice_over(const Mesh& mesh)
{
    std::vector<Triangle> tris = triangles_of(mesh);
    const std::size_t n = tris.size();
    for (std::size_t i = 0; i < n; ++i) tris.push_back({tris[i].a, tris[i].c, tris[i].b});
    return tris;
}

TEST_CASE("bvh: rays at corners and edges, where boxes have their faces, and on coincident triangles, which tie")
{
    int ties = 0;
    const std::vector<Mesh> meshes = {icosphere(3), cube(dvec3(0.0), 1.0), icosphere(2, dvec3(1e3), 10.0)};
    for (std::size_t k = 0; k < 2 * meshes.size(); ++k) {
        const Mesh& mesh = meshes[k % meshes.size()];
        const bool doubled = k >= meshes.size();
        const Scene s(doubled ? twice_over(mesh) : triangles_of(mesh));
        const BoundingBox& root = s.bvh.nodes[0].box;
        const dvec3 centre(centroid(root));
        const double size = 0.5 * static_cast<double>(root.hi.x - root.lo.x);
        Random random(5);
        Agreement inside, outside;
        for (const vec3& target : corner_and_edge_targets(mesh, random)) {
            compare(s, ray_at(random, target, centre, size, true), random, inside);
            compare(s, ray_at(random, target, centre, size, false), random, outside);
        }
        const std::string name = std::to_string(mesh.triangles.size()) + " triangles" +
                                 (doubled ? " twice over" : "") + ", at corners and edges";
        check(inside, name + ", from inside", inside.rays / 2);
        check(outside, name + ", from outside", outside.rays / 2);
        ties += inside.ties + outside.ties;
    }
    CHECK(ties > 1000);  // the tree's rule for equal t is exercised
}

TEST_CASE("bvh: axis-parallel rays on the icosphere and the soup")
{
    Random random(6);
    const Scene sphere(triangles_of(icosphere(4)));
    const Scene soup(thin_soup(random, 2000));
    Agreement a, b;
    for (int i = 0; i < 3000; ++i)
        compare(sphere, axis_parallel_ray(random, dvec3(0.0), 1.0), random, a);
    for (int i = 0; i < 3000; ++i)
        compare(soup, axis_parallel_ray(random, dvec3(0.0), 1.0), random, b);
    check(a, "icosphere 4, axis-parallel", 1500);
    check(b, "thin soup, axis-parallel", 500);
}

// ---- The box test on its own: rays that lie in a face's plane, or along an edge's line, have
// a zero direction component and an origin exactly on a face: (face - origin) * inf is NaN.

TEST_CASE("box: rays in a face's plane or along an edge's line get in, and one float outside them do not")
{
    const BoundingBox box{vec3(0.0f), vec3(1.0f)};
    int cases = 0, let_in = 0, kept_out = 0;
    for (int a = 0; a < 3; ++a)  // the face's normal axis
        for (float face : {0.0f, 1.0f})
            for (int b = 0; b < 3; ++b)  // the direction of travel
                for (float sign : {1.0f, -1.0f})
                    for (float zero : {0.0f, -0.0f})
                        for (int along_edge = 0; along_edge < 2; ++along_edge) {
                            if (b == a) continue;
                            const int c =
                                3 - a - b;  // the third axis: in the middle, or on a face too
                            vec3 origin(0.5f), direction(zero);
                            origin[a] = face;
                            origin[b] = sign > 0 ? -1.0f : 2.0f;
                            if (along_edge) origin[c] = face;
                            direction[b] = sign;
                            ++cases;
                            const std::optional<float> t =
                                slab_entry(box, make_box_ray(origin, direction), INFINITY);
                            let_in += t.has_value() && *t == 1.0f;  // it enters at 1, exactly
                            vec3 outside = origin;
                            outside[a] = face == 0.0f ? next_float_down(0.0f) : next_float_up(1.0f);
                            kept_out +=
                                !slab_entry(box, make_box_ray(outside, direction), INFINITY);
                        }
    CHECK(cases == 96);
    CHECK(let_in == cases);
    CHECK(kept_out == cases);
}

TEST_CASE("box: a box of zero thickness is entered where the ray crosses its plane")
{
    const BoundingBox flat{vec3(0.0f, 0.0f, 0.5f), vec3(1.0f, 1.0f, 0.5f)};
    const std::optional<float> down =
        slab_entry(flat, make_box_ray(vec3(0.25f, 0.25f, 1.5f), vec3(0, 0, -1)), INFINITY);
    REQUIRE(down);
    CHECK(*down == 1.0f);
    CHECK(slab_entry(flat, make_box_ray(vec3(0.25f, 0.25f, 1.5f), vec3(0, 0, -1)),
                     1.0f));  // at tmax: in
    CHECK_FALSE(slab_entry(flat, make_box_ray(vec3(0.25f, 0.25f, 1.5f), vec3(0, 0, -1)), 0.5f));
    CHECK_FALSE(slab_entry(flat, make_box_ray(vec3(0.25f, 0.25f, 1.5f), vec3(0, 0, 1)),
                           INFINITY));  // behind
    CHECK(slab_entry(flat, make_box_ray(vec3(-1.0f, 0.5f, 0.5f), vec3(1, 0, 0)),
                     INFINITY));  // in its plane
    CHECK(slab_entry(flat, make_box_ray(vec3(-1.0f, 0.5f, 0.5f), vec3(1, 0, -0.0f)), INFINITY));
    CHECK_FALSE(slab_entry(
        flat, make_box_ray(vec3(-1.0f, 0.5f, next_float_up(0.5f)), vec3(1, 0, 0)), INFINITY));
    // Inside the box (on its plane), whatever the direction: entered at 0.
    const std::optional<float> inside =
        slab_entry(flat, make_box_ray(vec3(0.5f), vec3(0.3f, -0.2f, 0.9f)), INFINITY);
    REQUIRE(inside);
    CHECK(*inside == 0.0f);
}

// ---- Inputs at the edges of what the build and the traversal must handle.

TEST_CASE("bvh: rays in the plane of the boxes' faces find the triangles whose edges lie there")
{
    // Triangle k has its edge ab on the lines y = 0, z = 0 and its corner c at y = z = 1: every
    // box, leaf or inner, has faces in the planes y = 0, z = 0 and z = 1.
    std::vector<Triangle> triangles;
    for (int k = 0; k < 64; ++k) {
        const float x = 2.0f * static_cast<float>(k);
        triangles.push_back({vec3(x, 0, 0), vec3(x + 1, 0, 0), vec3(x, 1, 1)});
    }
    const Scene s(triangles);
    REQUIRE(s.bvh.nodes.size() > 1);
    // Across each edge ab, in the plane z = 0: the watertight test counts the edge as inside.
    TraversalCounters c;
    for (int k = 0; k < 64; ++k) {
        const TestRay r{vec3(2.0f * static_cast<float>(k) + 0.25f, -1, 0), vec3(0, 1, 0)};
        const BruteHit brute = brute_closest(s.triangles, r, INFINITY);
        REQUIRE(brute.hit);
        CHECK(brute.hit->primitive == k);
        CHECK(same(brute.hit, bvh_closest(s, r, INFINITY, c)));
        CHECK(bvh_any(s, r, INFINITY, c));
    }
    // Random rays in those planes (and through the corners' line), all directions within them.
    Random random(7);
    Agreement a;
    for (int i = 0; i < 4000; ++i) {
        const int plane = random.below(3);  // y = 0, z = 0, or z = 1
        const float x = random.uniform_float(-4, 132);
        const float u = random.uniform_float(-1, 2);
        const double angle = random.uniform(0, 2 * std::numbers::pi);
        const float cx = static_cast<float>(std::cos(angle)),
                    cu = static_cast<float>(std::sin(angle));
        const float zero = random.below(2) ? 0.0f : -0.0f;
        TestRay r;
        if (plane == 0)
            r = {vec3(x, 0, u), vec3(cx, zero, cu)};
        else
            r = {vec3(x, u, plane == 1 ? 0.0f : 1.0f), vec3(cx, cu, zero)};
        compare(s, r, random, a);
    }
    check(a, "in the planes of the boxes' faces", 500);
}

TEST_CASE("bvh: a flat scene, every box of zero thickness")
{
    Random random(8);
    std::vector<Triangle> triangles;
    while (triangles.size() < 2000) {
        const float x = random.uniform_float(-1, 1);
        const float y = random.uniform_float(-1, 1);
        const float dx = random.uniform_float(-0.1f, 0.1f), dy = random.uniform_float(-0.1f, 0.1f);
        const float ex = random.uniform_float(-0.1f, 0.1f), ey = random.uniform_float(-0.1f, 0.1f);
        const Triangle t{vec3(x, y, 0.25f), vec3(x + dx, y + dy, 0.25f),
                         vec3(x + ex, y + ey, 0.25f)};
        if (!has_zero_area(t)) triangles.push_back(t);
    }
    const Scene s(triangles);
    CHECK(s.bvh.nodes[0].box.lo.z == s.bvh.nodes[0].box.hi.z);
    Agreement across, in_plane;
    for (int i = 0; i < 3000; ++i)
        compare(s, ray_from_outside(random, dvec3(0, 0, 0.25), 1.2), random, across);
    for (int i = 0; i < 1000; ++i) {
        const dvec3 d = random.unit_vector();
        const float x = random.uniform_float(-2, 2), y = random.uniform_float(-2, 2);
        compare(s,
                {vec3(x, y, 0.25f), vec3(static_cast<float>(d.x), static_cast<float>(d.y), 0.0f)},
                random, in_plane);
    }
    check(across, "flat scene, from outside", 500);
    check(in_plane, "flat scene, in its plane (edge-on: no hits)", 0);
}

TEST_CASE("bvh: a single triangle, and no triangles at all")
{
    const Scene one({Triangle{vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0)}});
    REQUIRE(one.bvh.nodes.size() == 1);
    CHECK(one.bvh.nodes[0].count == 1);
    TraversalCounters c;
    const std::optional<BvhHit> hit =
        bvh_closest(one, {vec3(0.25f, 0.25f, 1), vec3(0, 0, -1)}, INFINITY, c);
    REQUIRE(hit);
    CHECK(hit->t == 1.0f);
    CHECK(hit->primitive == 0);
    CHECK(c.nodes_visited == 1);
    CHECK(c.primitives_tested == 1);
    CHECK_FALSE(bvh_closest(one, {vec3(0.75f, 0.75f, 1), vec3(0, 0, -1)}, INFINITY, c));
    CHECK_FALSE(
        bvh_any(one, {vec3(0.25f, 0.25f, 1), vec3(0, 0, -1)}, 1.0f, c));  // at tmax: not below
    CHECK(bvh_any(one, {vec3(0.25f, 0.25f, 1), vec3(0, 0, -1)}, next_float_up(1.0f), c));

    const Scene none({});
    CHECK(none.bvh.nodes.empty());
    CHECK(none.bvh.order.empty());
    TraversalCounters d;
    CHECK_FALSE(bvh_closest(none, {vec3(0), vec3(0, 0, 1)}, INFINITY, d));
    CHECK_FALSE(bvh_any(none, {vec3(0), vec3(0, 0, 1)}, INFINITY, d));
    CHECK(d.nodes_visited == 0);
    const BvhStats stats = statistics(none.bvh);
    CHECK(stats.nodes == 0);
    CHECK(stats.leaves == 0);
    CHECK(stats.bytes == 0);
}

TEST_CASE("bvh: the build refuses boxes it cannot order, and a depth it cannot keep")
{
    const BoundingBox good{vec3(0), vec3(1)};
    CHECK_THROWS_AS(build_bvh({good, BoundingBox{}}), std::invalid_argument);  // empty
    CHECK_THROWS_AS(build_bvh({BoundingBox{vec3(0), vec3(NAN, 1, 1)}}), std::invalid_argument);
    CHECK_THROWS_AS(build_bvh({BoundingBox{vec3(-INFINITY), vec3(1)}}), std::invalid_argument);
    CHECK_THROWS_AS(build_bvh({good, good}, Bvh::kMaxDepth + 1), std::invalid_argument);
    CHECK_THROWS_AS(build_bvh(std::vector<BoundingBox>(9, good), 3), std::invalid_argument);  // 9 needs 4
    CHECK_NOTHROW(build_bvh(std::vector<BoundingBox>(8, good), 3));
    CHECK_NOTHROW(build_bvh({BoundingBox{vec3(2), vec3(2)}}));  // a point is a box
}

// ---- The tree's shape.

namespace {

// Triangles (-p, p, q) with |q| <= |p| in each coordinate: every box is [-|p|, |p|], so every
// centre is exactly 0 and binning cannot separate any two. The median fallback must.
std::vector<Triangle> same_centre(Random& random, int n)
{
    std::vector<Triangle> out;
    while (static_cast<int>(out.size()) < n) {
        const vec3 p(random.uniform_float(-1, 1), random.uniform_float(-1, 1),
                     random.uniform_float(-1, 1));
        const vec3 q(0.5f * random.uniform_float(-1, 1) * p.x,
                     0.5f * random.uniform_float(-1, 1) * p.y,
                     0.5f * random.uniform_float(-1, 1) * p.z);
        const Triangle t{-p, p, q};
        if (!has_zero_area(t)) out.push_back(t);
    }
    return out;
}

struct Shape {
    int bad_boxes = 0;  // a node's box is not exactly the bounds of what is below it
    int outside_parent = 0;
    int bad_leaves = 0;  // count out of 1..kMaxLeafSize, or a range outside order
    int bad_links = 0;   // a child index out of range, or a node reached twice or never
    int max_depth = 0;
    std::vector<int> seen;  // per primitive, how many leaves hold it
};

void inspect(const Bvh& bvh, const std::vector<BoundingBox>& boxes, int index, int depth, Shape& s,
             std::vector<int>& reached)
{
    const BvhNode& node = bvh.nodes[static_cast<std::size_t>(index)];
    ++reached[static_cast<std::size_t>(index)];
    s.max_depth = std::max(s.max_depth, depth);
    BoundingBox below;
    if (node.count > 0) {
        const bool in_range = node.count <= Bvh::kMaxLeafSize && node.index >= 0 &&
                              node.index + node.count <= static_cast<int>(bvh.order.size());
        if (!in_range) return void(++s.bad_leaves);
        for (int i = node.index; i < node.index + node.count; ++i) {
            const int p = bvh.order[static_cast<std::size_t>(i)];
            ++s.seen[static_cast<std::size_t>(p)];
            below = merged(below, boxes[static_cast<std::size_t>(p)]);
        }
    } else {
        const int first = node.index;
        if (first < 1 || first + 1 >= static_cast<int>(bvh.nodes.size()) || node.axis > 2)
            return void(++s.bad_links);
        for (int child = first; child <= first + 1; ++child) {
            const BoundingBox& b = bvh.nodes[static_cast<std::size_t>(child)].box;
            s.outside_parent += !contains(node.box, b);
            below = merged(below, b);
            inspect(bvh, boxes, child, depth + 1, s, reached);
        }
    }
    s.bad_boxes += !(below.lo == node.box.lo && below.hi == node.box.hi);
}

Shape shape_of(const Bvh& bvh, const std::vector<BoundingBox>& boxes)
{
    Shape s;
    s.seen.assign(boxes.size(), 0);
    std::vector<int> reached(bvh.nodes.size(), 0);
    if (!bvh.nodes.empty()) inspect(bvh, boxes, 0, 0, s, reached);
    for (int r : reached) s.bad_links += r != 1;
    return s;
}

void check_shape(const Bvh& bvh, const std::vector<BoundingBox>& boxes, const std::string& what,
                 int max_depth = Bvh::kMaxDepth)
{
    CAPTURE(what);
    const Shape s = shape_of(bvh, boxes);
    CHECK(bvh.order.size() == boxes.size());
    CHECK(std::count(s.seen.begin(), s.seen.end(), 1) ==
          static_cast<long>(boxes.size()));  // each once
    CHECK(s.bad_boxes == 0);
    CHECK(s.outside_parent == 0);
    CHECK(s.bad_leaves == 0);
    CHECK(s.bad_links == 0);
    CHECK(s.max_depth <= max_depth);
    CHECK(statistics(bvh).max_depth == s.max_depth);
}

// FNV-1a over every field of every node and the order, bit patterns as integers (so the same
// on machines of either byte order).
std::uint64_t fingerprint(const Bvh& bvh)
{
    std::uint64_t h = 14695981039346656037ull;
    const auto mix = [&](std::uint32_t v) { h = (h ^ v) * 1099511628211ull; };
    for (const BvhNode& n : bvh.nodes) {
        for (int k = 0; k < 3; ++k) mix(std::bit_cast<std::uint32_t>(n.box.lo[k]));
        for (int k = 0; k < 3; ++k) mix(std::bit_cast<std::uint32_t>(n.box.hi[k]));
        mix(static_cast<std::uint32_t>(n.index));
        mix(n.count);
        mix(n.axis);
    }
    for (int p : bvh.order) mix(static_cast<std::uint32_t>(p));
    return h;
}

// Boxes whose every coordinate is a multiple of 1/1024 below 8, from integer draws: exact in
// float on every machine, so the tree built from them must be too.
std::vector<BoundingBox> dyadic_boxes(std::uint64_t seed, int n)
{
    Random random(seed);
    std::vector<BoundingBox> boxes;
    for (int i = 0; i < n; ++i) {
        BoundingBox b;
        for (int k = 0; k < 3; ++k) {
            b.lo[k] = static_cast<float>(random.below(6144)) / 1024.0f;
            b.hi[k] = b.lo[k] + static_cast<float>(random.below(2048)) / 1024.0f;
        }
        boxes.push_back(b);
    }
    return boxes;
}

}  // namespace

TEST_CASE("bvh: structure: each primitive once, children inside parents, depth within the stack")
{
    Random random(9);
    const std::vector<BoundingBox> sphere = boxes_of(triangles_of(icosphere(4)));
    const std::vector<BoundingBox> soup = boxes_of(thin_soup(random, 5000));
    const std::vector<BoundingBox> cube_boxes = boxes_of(triangles_of(cube()));
    const std::vector<BoundingBox> centred = boxes_of(same_centre(random, 200));
    // Centres at 2^i: the SAH peels a few off the top at every level, the deepest input we know.
    std::vector<BoundingBox> geometric;
    for (int i = 0; i < 250; ++i) {
        const float x = std::ldexp(1.0f, i - 125);
        geometric.push_back({vec3(x, 0, 0), vec3(x, 1, 1)});
    }
    const std::vector<BoundingBox> dyadic = dyadic_boxes(10, 3000);
    const std::pair<const std::vector<BoundingBox>*, const char*> inputs[] = {
        {&sphere, "icosphere 4"}, {&soup, "thin soup"},           {&cube_boxes, "cube"},
        {&centred, "one centre"}, {&geometric, "centres at 2^i"}, {&dyadic, "dyadic boxes"}};
    for (const auto& [boxes, name] : inputs) {
        const Bvh bvh = build_bvh(*boxes);
        check_shape(bvh, *boxes, name);
        MESSAGE(std::string(name), ": ", boxes->size(), " boxes, ", bvh.nodes.size(),
                " nodes, depth ", statistics(bvh).max_depth);
        // Built again: the very same bytes (no padding in a node: 24 + 4 + 2 + 2).
        const Bvh again = build_bvh(*boxes);
        CHECK(again.nodes.size() == bvh.nodes.size());
        CHECK(std::memcmp(again.nodes.data(), bvh.nodes.data(),
                          bvh.nodes.size() * sizeof(BvhNode)) == 0);
        CHECK(again.order == bvh.order);
    }
}

TEST_CASE("bvh: the same tree on every machine: a fingerprint of the dyadic boxes' tree")
{
    // Every coordinate, centre and area of these boxes is exact, and every SAH cost is computed
    // so that fused multiply-adds cannot change it (bvh.hpp, sah_cost): a compiler, a standard
    // library or a processor that built another tree would change this number. When the build
    // is changed on purpose, the new value goes in with the change.
    const Bvh bvh = build_bvh(dyadic_boxes(10, 3000));
    const std::uint64_t f = fingerprint(bvh);
    MESSAGE("fingerprint of the dyadic boxes' tree: ", f);
    CHECK(f == 11219526241559474008ull);
}

TEST_CASE("bvh: all centres the same: the median fallback splits by index")
{
    Random random(11);
    const Scene s(same_centre(random, 200));
    // 200 -> 100 -> 50 -> 25 -> 12 or 13 -> 6 or 7: depth 5, every leaf of 6 or 7.
    const BvhStats stats = statistics(s.bvh);
    CHECK(stats.max_depth == 5);
    CHECK(stats.leaves == 32);
    for (const BvhNode& n : s.bvh.nodes) {
        if (n.count == 0) continue;
        CHECK(n.count >= 6);
        CHECK(n.count <= 7);
    }
    for (int i = 0; i < 200; ++i)
        CHECK(s.bvh.order[static_cast<std::size_t>(i)] == i);  // halves by index
    check_shape(s.bvh, boxes_of(s.triangles), "one centre");
    Agreement a;
    for (int i = 0; i < 2000; ++i) compare(s, ray_from_outside(random, dvec3(0.0), 1.0), random, a);
    check(a, "one centre", 500);
}

TEST_CASE("bvh: a depth limit the SAH would break is kept by median splits")
{
    Random random(12);
    const std::vector<Triangle> triangles = thin_soup(random, 5000);
    const int free_depth = statistics(build_bvh(boxes_of(triangles))).max_depth;
    const int limit = 13;         // ceil(log2(5000)): the least the build accepts (leaves of one)
    REQUIRE(free_depth > limit);  // so the limit binds
    const Scene s(triangles, limit);
    check_shape(s.bvh, boxes_of(triangles), "thin soup, depth limited", limit);
    CHECK(statistics(s.bvh).max_depth <= limit);
    Agreement a;
    for (int i = 0; i < 2000; ++i) compare(s, ray_from_inside(random, dvec3(0.0), 1.0), random, a);
    check(a, "thin soup, depth limited", 500);
    MESSAGE("depth ", free_depth, " free, ", statistics(s.bvh).max_depth, " limited to ", limit,
            "; SAH cost ", statistics(build_bvh(boxes_of(triangles))).sah_cost, " free, ",
            statistics(s.bvh).sah_cost, " limited");
}

// ---- The work per ray.

namespace {

// Means per ray, or per hitting ray (0 when none hit).
struct Work {
    int rays = 0, hits = 0;
    TraversalCounters all, hitting;  // summed over all rays, and over those that hit
    static double mean(std::int64_t sum, int n)
    {
        return n > 0 ? static_cast<double>(sum) / n : 0.0;
    }
    double mean_nodes(bool of_hits) const
    {
        return of_hits ? mean(hitting.nodes_visited, hits) : mean(all.nodes_visited, rays);
    }
    double mean_primitives(bool of_hits) const
    {
        return of_hits ? mean(hitting.primitives_tested, hits) : mean(all.primitives_tested, rays);
    }
};

template <typename Closest>
Work work_of(const std::vector<TestRay>& rays, Closest closest_hit)
{
    Work w;
    for (const TestRay& r : rays) {
        TraversalCounters c;
        const bool hit = closest_hit(r, c).has_value();
        ++w.rays;
        w.hits += hit;
        w.all.nodes_visited += c.nodes_visited;
        w.all.primitives_tested += c.primitives_tested;
        if (hit) {
            w.hitting.nodes_visited += c.nodes_visited;
            w.hitting.primitives_tested += c.primitives_tested;
        }
    }
    return w;
}

}  // namespace

TEST_CASE("bvh counters: a ray that misses the root box visits one node and tests nothing")
{
    const Scene s(triangles_of(icosphere(4)));
    for (const TestRay& r :
         {TestRay{vec3(3, 0, 0), vec3(1, 0, 0)}, TestRay{vec3(3, 3, 3), vec3(0, 0, -1)},
          TestRay{vec3(0, 0, 5), vec3(0.1f, 0.2f, 1)}}) {
        TraversalCounters c;
        CHECK_FALSE(bvh_closest(s, r, INFINITY, c));
        CHECK(c.nodes_visited == 1);
        CHECK(c.primitives_tested == 0);
        TraversalCounters d;
        CHECK_FALSE(bvh_any(s, r, INFINITY, d));
        CHECK(d.nodes_visited == 1);
        CHECK(d.primitives_tested == 0);
    }
    // And one that hits the box but stops before it (tmax) does the same.
    TraversalCounters e;
    CHECK_FALSE(bvh_closest(s, {vec3(0, 0, 5), vec3(0, 0, -1)}, 3.9f, e));
    CHECK(e.nodes_visited == 1);
    CHECK(e.primitives_tested == 0);
}

TEST_CASE("bvh counters: few triangles tested per ray on the level-6 icosphere (81,920 triangles)")
{
    const Scene s(triangles_of(icosphere(6)));
    Random random(13);
    std::vector<TestRay> rays;
    rays.reserve(4000);
    for (int i = 0; i < 4000; ++i)
        rays.push_back(i % 2 ? ray_from_outside(random, dvec3(0.0), 1.0)
                             : ray_from_inside(random, dvec3(0.0), 0.9));
    const Work w = work_of(rays, [&](const TestRay& r, TraversalCounters& c) {
        return bvh_closest(s, r, INFINITY, c);
    });
    MESSAGE("level-6 icosphere, closest hit: per hitting ray ", w.mean_nodes(true), " nodes, ",
            w.mean_primitives(true), " triangles; per ray ", w.mean_nodes(false), " nodes, ",
            w.mean_primitives(false), " triangles (", w.hits, " of ", w.rays, " rays hit)");
    CHECK(w.hits > 3000);
    // Counts, not times: the same on every machine. Measured 3.6 triangles and 48 nodes per
    // hitting ray; brute force tests 81,920. Visiting the farther child first gives 6.3 and 81.
    CHECK(w.mean_primitives(true) < 8);
    CHECK(w.mean_nodes(true) < 64);
}

// ---- The report: what the tree costs and saves on the level-6 icosphere. Timings depend on
// the machine and what else it runs: printed, never asserted.

namespace {

// The other way to choose the nearer child, for comparison: test both children's boxes at the
// parent and go first into the one the ray enters first (pushing the entry distance with it,
// so a box entered beyond a hit found meanwhile is dropped unopened). Costs a box test per
// child instead of per visit, and a compare; saves visiting a far child the ray misses.
template <typename Test>
std::optional<BvhHit> closest_by_entry(const Bvh& bvh, const BoxRay& ray,
                                       TraversalCounters& counters, Test&& test)
{
    std::optional<BvhHit> best;
    float bound = INFINITY;
    if (bvh.nodes.empty()) return best;
    ++counters.nodes_visited;
    const std::optional<float> root = slab_entry(bvh.nodes[0].box, ray, bound);
    if (!root) return best;
    struct Pending {
        int node;
        float entry;
    };
    Pending stack[Bvh::kStackSize];
    int top = 0;
    stack[top++] = {0, *root};
    while (top > 0) {
        const Pending p = stack[--top];
        if (p.entry > bound * kTmaxScale) continue;
        const BvhNode& node = bvh.nodes[static_cast<std::size_t>(p.node)];
        if (node.count > 0) {
            for (int i = node.index; i < node.index + node.count; ++i) {
                ++counters.primitives_tested;
                const int primitive = bvh.order[static_cast<std::size_t>(i)];
                const std::optional<float> t = test(primitive);
                if (t &&
                    (!best || *t < best->t || (*t == best->t && primitive < best->primitive))) {
                    best = BvhHit{*t, primitive};
                    bound = *t;
                }
            }
            continue;
        }
        counters.nodes_visited += 2;
        Pending first{node.index, 0}, second{node.index + 1, 0};
        const std::optional<float> a =
            slab_entry(bvh.nodes[static_cast<std::size_t>(first.node)].box, ray, bound);
        const std::optional<float> b =
            slab_entry(bvh.nodes[static_cast<std::size_t>(second.node)].box, ray, bound);
        if (a) first.entry = *a;
        if (b) second.entry = *b;
        if (a && b && *b < *a) std::swap(first, second);
        if (a && b) stack[top++] = second;
        if (a || b) stack[top++] = a ? first : second;
    }
    return best;
}

template <typename F>
double best_ms(int trials, F f)
{
    double best = 1e300;
    for (int i = 0; i < trials; ++i) {
        const auto start = std::chrono::steady_clock::now();
        f();
        const auto stop = std::chrono::steady_clock::now();
        best = std::min(best, std::chrono::duration<double, std::milli>(stop - start).count());
    }
    return best;
}

}  // namespace

TEST_CASE(
    "bvh report: the level-6 icosphere's tree, its build time and its work per ray (printed, not "
    "asserted)")
{
    const std::vector<Triangle> triangles = triangles_of(icosphere(6));
    const std::vector<BoundingBox> boxes = boxes_of(triangles);
    Bvh bvh;
    const double build = best_ms(3, [&] { bvh = build_bvh(boxes); });
    const BvhStats st = statistics(bvh);
    char line[512];
    std::snprintf(line, sizeof line,
                  "level-6 icosphere, %zu triangles: build %.1f ms (best of 3); %d nodes, %d "
                  "leaves, depth %d, "
                  "%.2f triangles per leaf, %zu bytes (%.1f per triangle), SAH cost %.2f",
                  triangles.size(), build, st.nodes, st.leaves, st.max_depth, st.mean_leaf_size,
                  st.bytes, static_cast<double>(st.bytes) / static_cast<double>(triangles.size()),
                  st.sah_cost);
    MESSAGE(line);

    // Camera-like rays from outside (most hit), rays from inside (all hit), and shadow rays
    // from points just off the surface outward (any hit: none, the sphere is convex) and
    // inward (any hit: the far side).
    Random random(14);
    std::vector<TestRay> outside, far, inside, shadow_out, shadow_in;
    for (int i = 0; i < 10000; ++i) outside.push_back(ray_from_outside(random, dvec3(0.0), 1.0));
    for (int i = 0; i < 10000; ++i) far.push_back(ray_from_far(random, dvec3(0.0), 1.0, 1e6));
    for (int i = 0; i < 10000; ++i) inside.push_back(ray_from_inside(random, dvec3(0.0), 0.9));
    for (int i = 0; i < 10000; ++i) {
        const dvec3 n = random.unit_vector();
        shadow_out.push_back({vec3(1.001 * n), vec3(n + 0.5 * random.in_ball(1.0))});
        shadow_in.push_back({vec3(0.99 * n), vec3(-n + 0.5 * random.in_ball(1.0))});
    }
    const Scene s(triangles);
    const auto by_sign = [&](const TestRay& r, TraversalCounters& c) {
        return bvh_closest(s, r, INFINITY, c);
    };
    const auto by_entry = [&](const TestRay& r, TraversalCounters& c) {
        const WatertightRay w = make_watertight_ray(r.origin, r.direction);
        return closest_by_entry(s.bvh, make_box_ray(r.origin, r.direction), c, [&](int p) {
            return watertight_t(s.triangles[static_cast<std::size_t>(p)], w);
        });
    };
    const auto shadow = [&](const TestRay& r, TraversalCounters& c) {
        return bvh_any(s, r, INFINITY, c) ? std::optional<int>(1) : std::nullopt;
    };
    struct Row {
        const char* name;
        const std::vector<TestRay>* rays;
        Work work;
        double ns;
    };
    std::vector<Row> rows;
    const auto run = [&](const char* name, const std::vector<TestRay>& rays, auto query) {
        const Work w = work_of(rays, query);
        volatile int sink = 0;
        const double ms = best_ms(3, [&] {
            int hits = 0;
            for (const TestRay& r : rays) {
                TraversalCounters c;
                hits += query(r, c).has_value();
            }
            sink = sink + hits;
        });
        rows.push_back({name, &rays, w, 1e6 * ms / static_cast<double>(rays.size())});
    };
    run("closest, outside, nearer child by sign", outside, by_sign);
    run("closest, outside, nearer child by entry", outside, by_entry);
    run("closest, from 1e6 away, by sign", far, by_sign);
    run("closest, inside, nearer child by sign", inside, by_sign);
    run("closest, inside, nearer child by entry", inside, by_entry);
    run("any, shadow rays outward (no hits)", shadow_out, shadow);
    run("any, shadow rays inward (all hit)", shadow_in, shadow);
    std::string table = "per ray on the level-6 icosphere (nodes = boxes tested):";
    for (const Row& r : rows) {
        std::snprintf(line, sizeof line,
                      "\n  %-42s %6.1f nodes %6.2f triangles per ray (%5.1f, %5.2f per hitting "
                      "ray, %d of %d hit) %7.0f ns",
                      r.name, r.work.mean_nodes(false), r.work.mean_primitives(false),
                      r.work.mean_nodes(true), r.work.mean_primitives(true), r.work.hits,
                      r.work.rays, r.ns);
        table += line;
    }
    // Brute force, on a few rays: every triangle for every ray.
    const std::vector<TestRay> few(outside.begin(), outside.begin() + 100);
    volatile int sink = 0;
    const double brute = best_ms(1, [&] {
        for (const TestRay& r : few)
            sink = sink + brute_closest(triangles, r, INFINITY).hit.has_value();
    });
    std::snprintf(line, sizeof line, "\n  %-42s %6d nodes %6zu triangles per ray %55.0f ns",
                  "brute force, outside", 0, triangles.size(),
                  1e6 * brute / static_cast<double>(few.size()));
    table += line;
    MESSAGE(table);
    CHECK(st.leaves > 0);  // the report ran
}
