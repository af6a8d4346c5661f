// Chapter 12's mesh tree (mesh_bvh.hpp) walked by a packet of rays at once, as chapter 10 walks
// its spheres: kLanes neighbouring rays (16 with AVX-512) go down the tree together, each box
// and each triangle is read once for all of them and tested against every lane in one SIMD
// operation, and a lane whose ray has left the box simply stops counting. Neighbouring camera
// rays (and the shadow rays from where they hit) visit nearly the same boxes, so the packet
// pays for few more boxes than one ray and shares every fetch among kLanes rays.
//
// The answers are the scalar walk's, bit for bit: the slab test and the watertight test below
// are mesh_bvh.hpp's, the same operations in the same order in every lane (chapter 10's
// wrapper, with -ffp-contract=off), and the closest hit keeps the same tie rule, which makes
// the answer independent of the order the boxes are visited in. A walk uses one shear
// permutation for all its lanes, so a packet whose rays differ there is walked once for each
// (packet_rays.hpp). Two cases go to the scalar test, lane by lane: an edge function that
// rounds to exactly 0 (decided again in double), and a ray with no valid shear.
#pragma once

#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "chapters/12_triangles/mesh_bvh.hpp"
#include "chapters/12_triangles/packet_rays.hpp"

namespace raystep::triangles {

namespace detail {

// slab_entry (box.hpp) in every lane: which lanes enter the box before their bound. Its two
// comparisons, "t_near > t_enter ? t_near : t_enter" and the like, are x86's max and min
// instructions exactly (NaN and equal zeros included): one operation each instead of a compare
// and a blend in a row. Where every lane travels the same way along an axis (all of a camera
// packet's, nearly always), the packet picks that axis's near and far face once for all lanes.
RAYSTEP_HOT maskv lanes_entering(const BoundingBox& box, const PacketRays& r, floatv bound)
{
    floatv t_enter = simd::splat(0.0f);
    floatv t_exit = bound * simd::splat(kTmaxScale);
    for (int axis = 0; axis < 3; ++axis) {
        floatv near_face, far_face;
        if (r.one_way[axis] != PacketRays::kBothWays) {
            const bool backwards = r.one_way[axis] == PacketRays::kBackwards;
            near_face = simd::splat(backwards ? box.hi[axis] : box.lo[axis]);
            far_face = simd::splat(backwards ? box.lo[axis] : box.hi[axis]);
        } else {
            const floatv lo = simd::splat(box.lo[axis]), hi = simd::splat(box.hi[axis]);
            near_face = simd::select(r.backwards[axis], hi, lo);
            far_face = simd::select(r.backwards[axis], lo, hi);
        }
        const floatv o = component(r.origin, axis), inv = component(r.reciprocal, axis);
        const floatv t_near = (near_face - o) * inv;
        const floatv t_far = (far_face - o) * inv * simd::splat(kFarScale);
        t_enter = simd::std_max(t_enter, t_near);
        t_exit = simd::std_min(t_exit, t_far);
    }
    return simd::le(t_enter, t_exit);
}

struct Sheared { floatv x, y, z; };

// shear (triangle.hpp) in every lane, with the packet's one permutation: the corner's
// components in that order, less the origin's, as the scalar shear subtracts them.
RAYSTEP_HOT Sheared sheared(const PacketRays& r, const vec3& corner)
{
    const floatv px = simd::splat(corner[r.kx]) - r.permuted_origin.x;
    const floatv py = simd::splat(corner[r.ky]) - r.permuted_origin.y;
    const floatv pz = simd::splat(corner[r.kz]) - r.permuted_origin.z;
    return {px - r.sx * pz, py - r.sy * pz, r.sz * pz};
}

RAYSTEP_HOT floatv edge_function(const Sheared& p, const Sheared& q) { return p.x * q.y - p.y * q.x; }

// intersect_watertight (triangle.hpp) in every lane of `lanes`: the lanes it hits, their t in
// `t`; `exact` gets the lanes the scalar test must decide (an edge function of exactly 0).
RAYSTEP_HOT maskv watertight_lanes(const Triangle& tri, const PacketRays& r, maskv lanes, floatv& t, maskv& exact)
{
    const Sheared A = sheared(r, tri.a), B = sheared(r, tri.b), C = sheared(r, tri.c);
    const floatv U = edge_function(C, B), V = edge_function(A, C), W = edge_function(B, A);
    const floatv zero = simd::splat(0.0f);
    exact = lanes & (simd::eq(U, zero) | simd::eq(V, zero) | simd::eq(W, zero));
    const maskv negative = simd::lt(U, zero) | simd::lt(V, zero) | simd::lt(W, zero);
    const maskv positive = simd::gt(U, zero) | simd::gt(V, zero) | simd::gt(W, zero);
    const maskv inside = lanes & ~exact & ~(negative & positive);  // on no edge's outer side
    t = zero;
    if (!simd::any(inside)) return inside;  // most of a leaf's triangles, for most packets
    const floatv det = U + V + W;
    const floatv T = U * A.z + V * B.z + W * C.z;
    const floatv inv_det = simd::splat(1.0f) / det;
    t = T * inv_det;
    const maskv finite = simd::is_finite(t) & simd::is_finite(U * inv_det) & simd::is_finite(V * inv_det) &
                         simd::is_finite(W * inv_det);
    return inside & simd::ne(det, zero) & simd::gt(t, zero) & finite;
}

// Depth first, as the scalar walk: each box is tested when it is taken, against every lane
// still searching, with each lane's bound as it is then, so a lane's nearest hit so far prunes
// the boxes behind it. The children's order is the first live lane's direction, as the scalar
// walk orders by its one ray's (any order gives the same answers). `leaf(node, lanes)` tests a
// leaf's triangles for the lanes that reach it; `going` are the lanes still searching and
// `bound` their limits, both read at every box. (Testing both children when their parent is
// taken, and pushing only those entered, was slower on Wuson's camera rays, not faster.)
template <typename Leaf>
RAYSTEP_HOT void walk_packet(const Bvh& bvh, const PacketRays& r, const vec3& first_direction, const maskv& going,
                 const floatv& bound, TraversalCounters& counters, Leaf&& leaf)
{
    std::int32_t stack[Bvh::kStackSize] = {0};  // the root first
    int top = 1;
    while (top > 0 && simd::any(going)) {
        const BvhNode& node = bvh.nodes[static_cast<std::size_t>(stack[--top])];
        ++counters.nodes_visited;
        const maskv lanes = going & lanes_entering(node.box, r, bound);
        if (!simd::any(lanes)) continue;
        if (node.count > 0) {
            leaf(node, lanes);
            continue;
        }
        assert(top + 2 <= Bvh::kStackSize);  // depth <= kMaxDepth, by build_node
        const bool backwards = std::signbit(first_direction[node.axis]);
        stack[top++] = node.index + (backwards ? 0 : 1);  // the farther child, for later
        stack[top++] = node.index + (backwards ? 1 : 0);
    }
}

// The lanes of `hit` (the triangle's lanes hit in float) and of `exact` (to be decided in
// double, by the scalar test), with each one's t.
RAYSTEP_HOT maskv with_exact_lanes(const Triangle& tri, const RayPacket& p, maskv hit, maskv exact, floatv& t)
{
    for (std::uint32_t e = simd::movemask(exact); e != 0; e &= e - 1) {  // rare
        const int l = std::countr_zero(e);
        const auto h = intersect_watertight(tri, p.origin[l], p.direction[l]);
        if (!h) continue;
        alignas(64) float lanes_t[kLanes];
        std::memcpy(lanes_t, &t, sizeof t);
        lanes_t[l] = h->t;
        t = packet_lanes(lanes_t);
        hit |= simd::from_bitmask(1u << l);
    }
    return hit;
}

// closest_hits for the lanes of `lanes`, which share r's shear.
inline void closest_in_lanes(const MeshBvh& m, const RayPacket& packet, const PacketRays& r, std::uint32_t lanes,
                             PacketHits& out, TraversalCounters& counters)
{
    floatv best = packet_lanes(packet.tmax);
    intv best_index = simd::splat_int(std::numeric_limits<std::int32_t>::max());
    maskv found = simd::no_lanes();
    const vec3& first = packet.direction[std::countr_zero(lanes)];
    walk_packet(m.bvh, r, first, simd::from_bitmask(lanes), best, counters, [&](const BvhNode& node, maskv going) {
        for (int i = node.index; i < node.index + node.count; ++i) {
            ++counters.primitives_tested;
            const Triangle& tri = m.triangles[static_cast<std::size_t>(i)];
            floatv t;
            maskv exact;
            maskv hit = watertight_lanes(tri, r, going, t, exact);
            hit = with_exact_lanes(tri, packet, hit, exact, t);
            if (!simd::any(hit) || has_zero_area(tri)) continue;
            // The scalar walk's rule: nearer, or as near and earlier in the tree's order.
            const intv index = simd::splat_int(i);
            const maskv nearer = hit & (simd::lt(t, best) | (found & simd::eq(t, best) & simd::lt(index, best_index)));
            if (!simd::any(nearer)) continue;
            best = simd::select(nearer, t, best);
            best_index = simd::select(nearer, index, best_index);
            found |= nearer;
        }
    });
    alignas(64) float t_out[kLanes];
    alignas(64) std::int32_t index_out[kLanes];
    std::memcpy(t_out, &best, sizeof best);
    std::memcpy(index_out, &best_index, sizeof best_index);
    for (std::uint32_t f = simd::movemask(found); f != 0; f &= f - 1) {
        const int l = std::countr_zero(f);
        out.t[l] = t_out[l];
        out.triangle[l] = m.mesh_index[static_cast<std::size_t>(index_out[l])];
    }
}

// occluded_lanes for the lanes of `lanes`, which share r's shear: the lanes blocked.
inline std::uint32_t occluded_in_lanes(const MeshBvh& m, const RayPacket& packet, const PacketRays& r,
                                       std::uint32_t lanes, TraversalCounters& counters)
{
    const floatv bound = packet_lanes(packet.tmax);
    maskv going = simd::from_bitmask(lanes);
    std::uint32_t blocked = 0;
    const vec3& first = packet.direction[std::countr_zero(lanes)];
    walk_packet(m.bvh, r, first, going, bound, counters, [&](const BvhNode& node, maskv entering) {
        for (int i = node.index; i < node.index + node.count && simd::any(entering); ++i) {
            ++counters.primitives_tested;
            const Triangle& tri = m.triangles[static_cast<std::size_t>(i)];
            floatv t;
            maskv exact;
            maskv hit = watertight_lanes(tri, r, entering, t, exact);
            hit = with_exact_lanes(tri, packet, hit, exact, t);  // t too: then compare it
            hit = hit & simd::lt(t, bound);
            if (!simd::any(hit) || has_zero_area(tri)) continue;
            blocked |= simd::movemask(hit);
            going = going & ~hit;
            entering = entering & ~hit;
        }
    });
    return blocked;
}

}  // namespace detail

// The closest hit of every live lane below its tmax: closest_hit (mesh_bvh.hpp) for each ray.
inline PacketHits closest_hits(const MeshBvh& m, const RayPacket& packet, TraversalCounters& counters)
{
    PacketHits out;
    for (int l = 0; l < kLanes; ++l) out.t[l] = INFINITY, out.triangle[l] = -1;
    if (packet.live == 0 || m.bvh.nodes.empty()) return out;
    detail::PacketRays r = detail::packet_rays(packet);
    detail::for_each_shear(
        packet, r, [&](std::uint32_t lanes) { detail::closest_in_lanes(m, packet, r, lanes, out, counters); },
        [&](int l) {
            if (const auto h = closest_hit(m, packet.origin[l], packet.direction[l], packet.tmax[l], counters))
                out.t[l] = h->t, out.triangle[l] = h->triangle;
        });
    return out;
}

// Which live lanes have anything below their tmax: occluded (mesh_bvh.hpp) for each ray. A lane
// stops at its first hit; the packet, when every lane has stopped.
inline std::uint32_t occluded_lanes(const MeshBvh& m, const RayPacket& packet, TraversalCounters& counters)
{
    std::uint32_t blocked = 0;
    if (packet.live == 0 || m.bvh.nodes.empty()) return blocked;
    detail::PacketRays r = detail::packet_rays(packet);
    detail::for_each_shear(
        packet, r, [&](std::uint32_t lanes) { blocked |= detail::occluded_in_lanes(m, packet, r, lanes, counters); },
        [&](int l) {
            if (occluded(m, packet.origin[l], packet.direction[l], packet.tmax[l], counters)) blocked |= 1u << l;
        });
    return blocked;
}

}  // namespace raystep::triangles
