// Introduced in chapter 12 (triangles).
// A bounding volume hierarchy (BVH) over anything the caller can put in boxes: one box per
// primitive goes in; a tree of boxes and a permutation of the primitives' indices comes out.
//
// Chapter 10 split every node at the median of its spheres' centres. This tree asks which split
// makes an average ray cheapest, by the surface area heuristic (SAH; Goldsmith and Salmon, IEEE
// CG&A 7(5), 1987; MacDonald and Booth, The Visual Computer 6(3), 1990): a ray through a box
// goes through a smaller box inside it with a probability of about the ratio of their areas, so
// a node of area A split into (area A_L, N_L primitives) and (A_R, N_R) costs kTraversalCost +
// (A_L / A) N_L + (A_R / A) N_R primitive tests per ray that reaches it, a leaf N. Binning
// finds a good split fast (Wald, "On fast Construction of SAH-based Bounding Volume
// Hierarchies", IEEE Symposium on Interactive Ray Tracing 2007): drop the centres into kBins
// equal slices along each axis, and try only the planes between slices.
#pragma once

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "chapters/12_triangles/box.hpp"

namespace raystep::triangles {

// 32 bytes. Two siblings are stored side by side, so a node's children are 64 contiguous bytes
// (one or two cache lines), where chapter 10's right child could be anywhere.
struct BvhNode {
    BoundingBox box;              // exactly the bounds of the primitives below: no padding (box.hpp)
    std::int32_t index;   // leaf: first entry in Bvh::order; inner: the first of its two children
    std::uint16_t count;  // leaf: how many primitives, 1 to kMaxLeafSize; inner: 0
    std::uint16_t axis;   // inner: the split's axis; the first child holds the lower centres
};
static_assert(sizeof(BvhNode) == 32, "two nodes per 64 bytes");

struct Bvh {
    static constexpr int kBins = 16;        // per axis and node (12: SAH cost within 0.1%)
    static constexpr int kMaxLeafSize = 8;  // a larger node is always split
    static constexpr int kStackSize = 64;   // traversal holds at most depth + 1 nodes pending
    static constexpr int kMaxDepth = kStackSize - 1;  // which the build guarantees (build_node)
    static constexpr int kMaxPrimitives = 1 << 29;    // keeps the SAH's products exact (sah_cost)
    std::vector<BvhNode> nodes;  // nodes[0] is the root; none for no primitives
    std::vector<int> order;      // the primitives' indices, each leaf's a contiguous range
};

// The cost of a box test in units of one primitive test: a power of two, so that multiplying an
// area by it is exact (sah_cost). With the report's rays on the level-6 icosphere (test_bvh.cpp),
// 1 and 2 were as fast as each other, 0.5 and 4 about 5% slower.
inline constexpr double kTraversalCost = 1.0;

struct BvhStats {  // what the build produced (the caller times it)
    int nodes = 0, leaves = 0, max_depth = 0;
    double mean_leaf_size = 0;  // primitives per leaf
    std::size_t bytes = 0;      // nodes and order
    double sah_cost = 0;        // expected tests per ray that enters the root box, by the SAH
};

struct BvhHit { float t; int primitive; };

struct TraversalCounters {  // one traversal's work; the caller adds them up over its rays
    std::int64_t nodes_visited = 0;      // boxes tested
    std::int64_t primitives_tested = 0;  // calls of the caller's test
};

namespace detail {

// ceil(log2(n)) for n >= 1: the levels median splits need to bring n primitives down to one.
inline int ceil_log2(int n) { return static_cast<int>(std::bit_width(unsigned(n) - 1u)); }

// The SAH cost of a split times the parent's area (which every candidate shares). Areas are
// floats and counts below 2^29, so each product is exact in double and a fused multiply-add
// could not round differently: the same split wins on every machine.
//! region sah_cost
inline double sah_cost(float area, float left_area, int left, float right_area, int right)
{
    return kTraversalCost * area + static_cast<double>(left_area) * left +
           static_cast<double>(right_area) * right;
}
//! endregion

// Depth first, nearer child first: the first child holds the lower centres on the node's axis,
// so a ray going toward +axis tends to meet it first. `bound` is read at every node, so the
// closest-hit search prunes with its nearest hit so far. `leaf` returns true to stop.
template <typename Leaf>
void walk(const Bvh& bvh, const BoxRay& ray, const float& bound, TraversalCounters& c, Leaf&& leaf)
{
    if (bvh.nodes.empty()) return;
    std::int32_t stack[Bvh::kStackSize] = {0};  // the root first
    int top = 1;
    while (top > 0) {
        const BvhNode& node = bvh.nodes[stack[--top]];
        ++c.nodes_visited;
        if (!slab_entry(node.box, ray, bound)) continue;
        if (node.count > 0) {
            for (int i = node.index; i < node.index + node.count; ++i) {
                ++c.primitives_tested;
                if (leaf(bvh.order[i])) return;
            }
            continue;
        }
        assert(top + 2 <= Bvh::kStackSize);  // depth <= kMaxDepth, by build_node
        const bool backwards = std::signbit(ray.reciprocal[node.axis]);
        stack[top++] = node.index + (backwards ? 0 : 1);  // the farther child, for later
        stack[top++] = node.index + (backwards ? 1 : 0);
    }
}

}  // namespace detail

// ---- Traversal. The caller owns the ray and its primitives: test(primitive, tmax) returns the
// primitive's hit t, or nothing; it may leave out a hit beyond tmax, never one at or below it.
// closest: the nearest hit below tmax. Of equal t the lowest primitive index wins, so the
// answer does not depend on the tree: it is a loop's over all primitives in index order that
// keeps only strictly nearer hits.
template <typename Test>
std::optional<BvhHit> closest(const Bvh& bvh, const BoxRay& ray, float tmax,
                              TraversalCounters& counters, Test&& test)
{
    std::optional<BvhHit> best;
    float bound = tmax;
    detail::walk(bvh, ray, bound, counters, [&](int primitive) {
        const std::optional<float> t = test(primitive, bound);
        if (!t) return false;
        if (best ? *t < best->t || (*t == best->t && primitive < best->primitive) : *t < tmax) {
            best = BvhHit{*t, primitive};
            bound = *t;
        }
        return false;  // a nearer hit may still come
    });
    return best;
}

// Is there any hit below tmax (for a shadow ray: anything between the point and the light)?
// Stops at the first one found.
template <typename Test>
bool any(const Bvh& bvh, const BoxRay& ray, float tmax, TraversalCounters& counters, Test&& test)
{
    bool found = false;
    detail::walk(bvh, ray, tmax, counters, [&](int primitive) {
        const std::optional<float> t = test(primitive, tmax);
        found = t && *t < tmax;
        return found;
    });
    return found;
}

// In one pass over the nodes: a child always comes after its parent, so its depth is known. p is
// the SAH's probability that a ray through the root box goes through the node's.
inline BvhStats statistics(const Bvh& bvh)
{
    BvhStats s{static_cast<int>(bvh.nodes.size()), 0, 0, 0.0,
               bvh.nodes.size() * sizeof(BvhNode) + bvh.order.size() * sizeof(int), 0.0};
    if (bvh.nodes.empty()) return s;
    const double root_area = half_area(bvh.nodes[0].box);
    std::vector<int> depth(bvh.nodes.size(), 0);
    for (std::size_t i = 0; i < bvh.nodes.size(); ++i) {
        const BvhNode& node = bvh.nodes[i];
        const double p = root_area > 0 ? half_area(node.box) / root_area : 1.0;
        s.sah_cost += p * (node.count > 0 ? node.count : kTraversalCost);
        s.leaves += node.count > 0;
        s.max_depth = std::max(s.max_depth, depth[i]);
        if (node.count == 0) depth[node.index] = depth[node.index + 1] = depth[i] + 1;
    }
    s.mean_leaf_size = static_cast<double>(bvh.order.size()) / s.leaves;
    return s;
}

}  // namespace raystep::triangles

// The build, build_bvh(boxes, max_depth): in its own file for its length. It needs everything
// above, and every caller of the tree needs it, so it is included here, at the end.
#include "chapters/12_triangles/bvh_build.hpp"
