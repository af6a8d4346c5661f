// A bounding volume hierarchy over spheres: a binary tree of axis-aligned boxes, built by
// splitting the spheres at the median of their centres along the box's longest axis, with at
// most kLeafSize spheres per leaf. Chapter 10 uses it above a measured crossover (renderer.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

#include "common/maths/vec.hpp"
#include "common/shapes/sphere.hpp"

namespace raystep {

struct BvhNode {
    vec3 lo, hi;      // the box, padded (see build_bvh)
    int first;        // leaf: first entry in Bvh::order; inner: index of the right child
    int count;        // leaf: how many spheres (> 0); inner: 0 (the left child is next)
    int axis;         // inner: the axis it was split on, for front-to-back order
};

struct Bvh {
    static constexpr int kLeafSize = 4;
    std::vector<BvhNode> nodes;  // nodes[0] is the root
    std::vector<int> order;      // sphere indices, each leaf's a contiguous range
};

namespace detail {

inline int build_node(Bvh& bvh, const std::vector<Sphere>& spheres, int first, int count)
{
    const int index = static_cast<int>(bvh.nodes.size());
    bvh.nodes.push_back({});
    vec3 lo(INFINITY), hi(-INFINITY), clo(INFINITY), chi(-INFINITY);
    for (int i = first; i < first + count; ++i) {
        const Sphere& s = spheres[static_cast<std::size_t>(bvh.order[static_cast<std::size_t>(i)])];
        lo = glm::min(lo, s.centre - vec3(s.radius));
        hi = glm::max(hi, s.centre + vec3(s.radius));
        clo = glm::min(clo, s.centre);
        chi = glm::max(chi, s.centre);
    }
    // The box test must never reject a ray that hits a sphere inside (the BVH image must be the
    // brute-force image), so each box grows by a margin well above the slab test's rounding.
    const vec3 margin = 1e-4f * (glm::abs(lo) + glm::abs(hi)) + vec3(1e-2f);
    BvhNode node{lo - margin, hi + margin, first, count, 0};
    if (count > Bvh::kLeafSize) {
        const vec3 extent = chi - clo;
        const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
        const auto begin = bvh.order.begin() + first;
        const auto middle = begin + count / 2;
        // Ties broken by index, so the tree (and the tests it makes) is the same everywhere.
        std::nth_element(begin, middle, begin + count, [&](int a, int b) {
            const float ka = spheres[static_cast<std::size_t>(a)].centre[axis];
            const float kb = spheres[static_cast<std::size_t>(b)].centre[axis];
            return ka < kb || (ka == kb && a < b);
        });
        node.axis = axis;
        node.count = 0;
        build_node(bvh, spheres, first, count / 2);  // lands at index + 1
        node.first = build_node(bvh, spheres, first + count / 2, count - count / 2);
    }
    bvh.nodes[static_cast<std::size_t>(index)] = node;
    return index;
}

}  // namespace detail

inline Bvh build_bvh(const std::vector<Sphere>& spheres)
{
    Bvh bvh;
    bvh.order.resize(spheres.size());
    std::iota(bvh.order.begin(), bvh.order.end(), 0);
    bvh.nodes.reserve(2 * spheres.size() / Bvh::kLeafSize + 2);
    if (!spheres.empty()) detail::build_node(bvh, spheres, 0, static_cast<int>(spheres.size()));
    return bvh;
}

}  // namespace raystep
