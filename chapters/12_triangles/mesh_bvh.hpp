// A tree over one mesh's triangles alone, for meshes of millions of triangles, where an object
// of the scene per triangle (about 110 bytes: its shape, material and name) would be most of
// the memory. The triangles are copied into the tree's order, so the triangles of a leaf sit
// side by side in memory (36 bytes each) and a leaf is read in one or two cache lines, instead
// of one line per triangle looked up by index. The bench (bench/mesh_bench.cpp) traces it
// beside Embree's triangles.
#pragma once

#include <cstddef>
#include <numeric>
#include <optional>
#include <vector>

#include "chapters/12_triangles/bvh.hpp"
#include "common/shapes/mesh.hpp"
#include "common/shapes/triangle.hpp"

namespace raystep::triangles {

struct MeshBvh {
    Bvh bvh;                          // its order is 0, 1, 2, ...: triangles[] is in the tree's order
    std::vector<Triangle> triangles;  // in the tree's order: a leaf's are contiguous
    std::vector<int> mesh_index;      // triangles[i] is the mesh's triangle mesh_index[i]
};

struct MeshHit {
    float t;
    int triangle;  // the mesh's index
};

// The tree over every triangle of the mesh, zero-area ones too (their test never hits).
inline MeshBvh build_mesh_bvh(const Mesh& mesh)
{
    // In 2 MB pages where Linux gives them, as the build's own arrays (bvh_build.hpp): the boxes
    // and the copy of the triangles are 78 MB of first writes for the level-8 icosphere's 1.3
    // million triangles, which cost about 2.4 ms a MB in 4 KB pages on the machine of
    // docs/performance.md.
    std::vector<BoundingBox> boxes;
    boxes.reserve(mesh.triangles.size());
    detail::prefer_huge_pages(boxes.data(), mesh.triangles.size() * sizeof(BoundingBox));
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) boxes.push_back(box_of(triangle_of(mesh, i)));
    MeshBvh m;
    m.bvh = build_bvh(boxes);
    m.mesh_index = m.bvh.order;
    m.triangles.reserve(m.mesh_index.size());
    detail::prefer_huge_pages(m.triangles.data(), m.mesh_index.size() * sizeof(Triangle));
    for (const int i : m.mesh_index) m.triangles.push_back(triangle_of(mesh, static_cast<std::size_t>(i)));
    std::iota(m.bvh.order.begin(), m.bvh.order.end(), 0);
    return m;
}

inline std::size_t bytes_of(const MeshBvh& m)
{
    return m.bvh.nodes.size() * sizeof(BvhNode) + m.bvh.order.size() * sizeof(int) +
           m.triangles.size() * sizeof(Triangle) + m.mesh_index.size() * sizeof(int);
}

// The nearest hit below tmax, by the watertight test. Of two hits at the same t (triangles that
// overlap: a ray over a shared edge hits only one of its two) the one earlier in the tree's
// order wins, which is the same answer on every machine for the same tree.
inline std::optional<MeshHit> closest_hit(const MeshBvh& m, const vec3& origin, const vec3& direction,
                                          float tmax, TraversalCounters& counters)
{
    const WatertightRay ray = make_watertight_ray(origin, direction);
    const std::optional<BvhHit> hit =
        closest(m.bvh, make_box_ray(origin, direction), tmax, counters, [&](int i, float) -> std::optional<float> {
            const std::optional<TriangleHit> h = intersect_watertight(m.triangles[static_cast<std::size_t>(i)], ray);
            if (!h) return std::nullopt;
            return h->t;
        });
    if (!hit) return std::nullopt;
    return MeshHit{hit->t, m.mesh_index[static_cast<std::size_t>(hit->primitive)]};
}

// Is any triangle hit below tmax (a shadow ray's question)?
inline bool occluded(const MeshBvh& m, const vec3& origin, const vec3& direction, float tmax,
                     TraversalCounters& counters)
{
    const WatertightRay ray = make_watertight_ray(origin, direction);
    return any(m.bvh, make_box_ray(origin, direction), tmax, counters, [&](int i, float) -> std::optional<float> {
        const std::optional<TriangleHit> h = intersect_watertight(m.triangles[static_cast<std::size_t>(i)], ray);
        if (!h) return std::nullopt;
        return h->t;
    });
}

}  // namespace raystep::triangles
