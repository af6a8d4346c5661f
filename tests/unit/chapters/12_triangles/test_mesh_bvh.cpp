// Chapter 12's tree over one mesh (chapters/12_triangles/mesh_bvh.hpp), the one the mesh bench
// traces beside Embree's: its triangles copied into the tree's order, it must find what a loop
// over the mesh's triangles finds, the same t and a triangle hit at that t, and the same yes or
// no for "anything below tmax". Seeded rays (common/maths/random.hpp), the same every run.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <vector>

#include "chapters/12_triangles/mesh_bvh.hpp"
#include "common/maths/random.hpp"
#include "common/shapes/mesh_shapes.hpp"

using namespace raystep;
using namespace raystep::triangles;

namespace {

std::optional<float> t_of(const Mesh& m, int i, const vec3& o, const vec3& d)
{
    const std::optional<TriangleHit> h = intersect_watertight(triangle_of(m, static_cast<std::size_t>(i)), o, d);
    return h ? std::optional<float>(h->t) : std::nullopt;
}

// The nearest t over every triangle of the mesh below tmax, if any.
std::optional<float> brute_nearest(const Mesh& m, const vec3& o, const vec3& d, float tmax)
{
    std::optional<float> best;
    for (int i = 0; i < static_cast<int>(m.triangles.size()); ++i) {
        const std::optional<float> t = t_of(m, i, o, d);
        if (t && *t < tmax && (!best || *t < *best)) best = t;
    }
    return best;
}

struct Counts {
    int rays = 0, hits = 0, closest_wrong = 0, occluded_wrong = 0;
};

// Rays from a shell around the mesh's box toward random points in it, and shadow-like rays
// with a tmax short of, at, and beyond the nearest hit.
Counts check_mesh(const Mesh& m, int rays)
{
    const MeshBvh tree = build_mesh_bvh(m);
    const BoundingBox box = mesh_bounds(m);
    const vec3 middle = 0.5f * (box.lo + box.hi);
    const float reach = glm::length(box.hi - box.lo);
    Random random(12);
    Counts c;
    for (int r = 0; r < rays; ++r) {
        const vec3 from = middle + reach * glm::normalize(vec3(random.uniform_float(-1, 1), random.uniform_float(-1, 1),
                                                              random.uniform_float(-1, 1)));
        const vec3 to(random.uniform_float(box.lo.x, box.hi.x), random.uniform_float(box.lo.y, box.hi.y),
                      random.uniform_float(box.lo.z, box.hi.z));
        const vec3 d = glm::normalize(to - from);
        TraversalCounters work;
        const std::optional<float> brute = brute_nearest(m, from, d, INFINITY);
        const std::optional<MeshHit> hit = closest_hit(tree, from, d, INFINITY, work);
        ++c.rays;
        c.hits += brute.has_value();
        const bool right = brute ? hit && hit->t == *brute && t_of(m, hit->triangle, from, d) == *brute : !hit;
        c.closest_wrong += !right;
        const float t = brute ? *brute : reach;
        for (const float tmax : {0.5f * t, t, next_float_up(t), 2.0f * t})
            c.occluded_wrong += occluded(tree, from, d, tmax, work) != brute_nearest(m, from, d, tmax).has_value();
    }
    return c;
}

}  // namespace

TEST_CASE("mesh tree: the triangles are the mesh's, each once, in the tree's order")
{
    const Mesh m = icosphere(3);
    const MeshBvh tree = build_mesh_bvh(m);
    std::vector<int> seen = tree.mesh_index;
    std::sort(seen.begin(), seen.end());
    std::vector<int> all(m.triangles.size());
    std::iota(all.begin(), all.end(), 0);
    CHECK(seen == all);
    for (std::size_t i = 0; i < tree.triangles.size(); ++i) {
        const Triangle expected = triangle_of(m, static_cast<std::size_t>(tree.mesh_index[i]));
        CHECK((tree.triangles[i].a == expected.a && tree.triangles[i].b == expected.b && tree.triangles[i].c == expected.c));
    }
    CHECK(bytes_of(tree) > m.triangles.size() * sizeof(Triangle));
}

TEST_CASE("mesh tree: closest hits and shadow answers are a loop's, on a closed and an open mesh")
{
    for (const Mesh& m : {icosphere(3, dvec3(1.0, 2.0, 3.0), 5.0), terrain(12, dvec3(0.0, 10.0, 0.0), 40.0, 8.0)}) {
        const Counts c = check_mesh(m, 400);
        CAPTURE(m.triangles.size());
        CHECK(c.hits > 100);  // the rays do meet the mesh
        CHECK(c.closest_wrong == 0);
        CHECK(c.occluded_wrong == 0);
    }
}
