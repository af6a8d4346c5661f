// Introduced in chapter 12 (triangles).
// The build of bvh.hpp's tree (build_bvh), in a file of its own for its length: bvh.hpp
// includes it at its end, after the tree's types and the rules every split keeps (ceil_log2,
// sah_cost). Include bvh.hpp, not this file.
//
// The rules alone decide the tree, so this file could only make the build faster, never change
// the tree: its nodes and order are bit for bit those of the plain build it replaced (a pass per
// bound and per axis, reading the boxes through the order, then std::stable_partition), checked
// on icospheres, a terrain, a model and odd boxes. What made it faster is in the comments, each
// with what it measured: one thread, the level-8 icosphere (1,310,720 triangles), a program that
// times build_bvh alone (g++ -O3), on a shared machine, so within about 5%. The plain build took
// about 1400 ms there. The later ones (the small nodes' bins, the partition's locals, the two
// buffers, the two sets of bins) were timed on build_mesh_bvh, with the bench's flags (-O3
// -march=native -ffp-contract=off), their parts counted in cycles of the time-stamp counter
// around best_split and the partitions; the build then took 529 ms, a run to run spread of
// about 10%, so each also gives whole runs of the new build against the old, taken in turns.
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "chapters/12_triangles/bvh_lanes.hpp"
#include "chapters/12_triangles/bvh_split.hpp"

namespace raystep::triangles {
namespace detail {

// The build writes some 150 MB for a mesh of a million triangles, and the first write to each
// 4 KB page of it stops for the kernel to find the page: here, a fresh 200 MB took 480 ms to
// write in 4 KB pages and 20 ms in 2 MB ones. So the build asks Linux for 2 MB pages where its
// arrays hold whole ones (885 -> 560 ms; the first build of a process, while the kernel gathers
// free 2 MB pages, took 830). Elsewhere, or where the kernel says no, nothing changes.
inline void prefer_huge_pages(const void* data, std::size_t bytes)
{
#if defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
    const auto at = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t begin = (at + kHuge - 1) & ~(kHuge - 1), end = (at + bytes) & ~(kHuge - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

// Builds one node over the primitives [first, first + count) of buffer `in`, whose bounds are
// given, then its children, depth first.
struct Builder {
    Bvh& bvh;
    int max_depth;
    // The primitives in the tree's order so far, in one of two buffers: a node's partition reads
    // its range of one and writes its children's into the same range of the other, where they
    // are read next. Each primitive is moved once a level; copying the right side back, as
    // std::stable_partition does, moved half of them twice (the partitions' cycles on the
    // icosphere 195 -> 168 million, the build 405 -> 395 ms, one run).
    std::vector<Primitive> buffer[2];

    // In the primitives' order, as the plain build merged them: of two equal corners (0 and -0)
    // the first is kept, so the order decides the bits of a zero. (A child's box merged from
    // its slices' boxes would have the same values, but not always the same zeros.)
    static Bounds bounds(const Primitive* p, int count)
    {
        Bounds b;
        for (int i = 0; i < count; ++i) b = merged(b, p[i]);
        return b;
    }

    // A leaf's primitives are where they end: their indices go straight into the order.
    void make_leaf(const Primitive* p, int first, int count)
    {
        for (int i = 0; i < count; ++i) bvh.order[first + i] = p[i].index;
    }

    void build_node(int node, int first, int count, int depth, const Bounds& bounds, int in)
    {
        const BoundingBox box = bounds.box.bounding_box(), spread = bounds.spread.bounding_box();
        Primitive* const here = buffer[in].data() + first;
        bvh.nodes[node] = {box, first, static_cast<std::uint16_t>(count), 0};
        if (count == 1) return make_leaf(here, first, count);
        const float area = half_area(box);
        const Split split = best_split(here, count, spread, area);
        const bool pays = split.axis >= 0 && split.cost < static_cast<double>(area) * count;
        if (count <= Bvh::kMaxLeafSize && !pays) return make_leaf(here, first, count);  // a leaf
        // The depth bound: a node at `depth` with n primitives can always be finished within
        // depth + ceil_log2(n) levels by median splits. Take the SAH split only if its larger
        // side keeps that promise; the root starts within it (build_bvh checks). The partition
        // is stable, each side keeps its order, so its result is unique: the same tree with any
        // library.
        int axis = split.axis, left_count = split.left;
        Bounds left, right;
        const int larger = std::max(left_count, count - left_count);
        int children_in = in;  // the buffer that holds the children's primitives
        if (axis >= 0 && depth + 1 + ceil_log2(larger) <= max_depth) {
            children_in = 1 - in;
            Primitive* const there = buffer[children_in].data() + first;
            partition_by_bin(here, there, count, split, spread, left, right);
        } else {  // no SAH split (the centres coincide), or it would go too deep
            axis = longest_axis(spread);
            left_count = partition_at_median(here, count, axis);
            left = this->bounds(here, left_count);
            right = this->bounds(here + left_count, count - left_count);
        }
        const int children = static_cast<int>(bvh.nodes.size());
        bvh.nodes.resize(bvh.nodes.size() + 2);
        bvh.nodes[node] = {box, children, 0, static_cast<std::uint16_t>(axis)};
        build_node(children, first, left_count, depth + 1, left, children_in);
        build_node(children + 1, first + left_count, count - left_count, depth + 1, right,
                   children_in);
    }

    // The SAH split, from one buffer into the other: the primitives left of the plane first,
    // then the others, each side in its order (stable), as std::stable_partition would leave
    // them. The same pass gathers both children's bounds, in the children's order.
    //
    // The bounds are gathered in locals, not in the caller's, which the compiler must assume the
    // primitives' stores may change, so it kept them in memory, each merge waiting on the last
    // one's store; and each primitive is copied from where it is, not from a copy of it on the
    // stack, which g++ read back in pieces straddling its stores (the partition's cycles on the
    // icosphere 333 -> 195 million, the build 468 -> 405 ms).
    static void partition_by_bin(const Primitive* from, Primitive* to, int count,
                                 const Split& split, const BoundingBox& spread,
                                 Bounds& left_bounds, Bounds& right_bounds)
    {
        const int axis = split.axis;
        const Lanes lo = lanes_of(spread.lo), scale = lanes_of(vec3(bin_scale(spread, axis)));
        Primitive* const to_right = to + split.left;
        Bounds left, right;
        int l = 0, r = 0;
        for (int i = 0; i < count; ++i) {
            const Primitive& p = from[i];
            if (slices_of(centre_of(p), lo, scale)[axis] < split.bin) {  // as best_split binned it
                left = merged(left, p);
                to[l++] = p;
            } else {
                right = merged(right, p);
                to_right[r++] = p;
            }
        }
        assert(l == split.left);
        left_bounds = left;
        right_bounds = right;
    }

    // The fallback, an object split: the lower half by centre along `axis`, ties by index (all
    // centres the same: by index). A strict order, so the sort's result is unique everywhere.
    static int partition_at_median(Primitive* begin, int count, int axis)
    {
        std::sort(begin, begin + count, [&](const Primitive& a, const Primitive& b) {
            return std::pair(a.centre[axis], a.index) < std::pair(b.centre[axis], b.index);
        });
        return count / 2;
    }
};

}  // namespace detail

// Boxes must be finite, with lo <= hi on every axis (a zero thickness is fine). A max_depth
// below kMaxDepth is for the tests, to make the depth fallback happen on ordinary input.
inline Bvh build_bvh(const std::vector<BoundingBox>& boxes, int max_depth = Bvh::kMaxDepth)
{
    const int n = static_cast<int>(std::min<std::size_t>(boxes.size(), Bvh::kMaxPrimitives + 1u));
    if (n > Bvh::kMaxPrimitives || max_depth > Bvh::kMaxDepth ||
        (n > 0 && max_depth < detail::ceil_log2(n)))
        throw std::invalid_argument("build_bvh: over 2^29 boxes, or max_depth out of range");
    Bvh bvh;
    detail::Builder builder{bvh, max_depth, {}};
    std::vector<detail::Primitive>& primitives = builder.buffer[0];
    primitives.reserve(boxes.size());
    detail::prefer_huge_pages(primitives.data(), boxes.size() * sizeof(detail::Primitive));
    for (const BoundingBox& b : boxes) {
        if (is_empty(b) || !is_finite(b)) throw std::invalid_argument("build_bvh: a bad box");
        primitives.push_back({centroid(b), b, static_cast<int>(primitives.size())});
    }
    if (n == 0) return bvh;
    builder.buffer[1].reserve(boxes.size());
    detail::prefer_huge_pages(builder.buffer[1].data(), boxes.size() * sizeof(detail::Primitive));
    builder.buffer[1].resize(boxes.size());
    bvh.order.reserve(boxes.size());
    detail::prefer_huge_pages(bvh.order.data(), boxes.size() * sizeof(int));
    bvh.order.resize(boxes.size());
    // A binary tree of n leaves or fewer has < 2n nodes. The room left over is not given back
    // (shrink_to_fit): that copied the nodes into new memory, 50 MB of first writes for the
    // icosphere (1016 -> 885 ms), where the part never written costs address space, not memory.
    bvh.nodes.reserve(2 * boxes.size());
    detail::prefer_huge_pages(bvh.nodes.data(), 2 * boxes.size() * sizeof(BvhNode));
    bvh.nodes.resize(1);
    builder.build_node(0, 0, n, 0, builder.bounds(primitives.data(), n), 0);
    return bvh;
}

}  // namespace raystep::triangles
