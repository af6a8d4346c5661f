// A mesh searched without its tree: every triangle for every ray, one ray at a time or a packet
// at a time, in the tree's order and with the tree's rule for equal t (the nearest, and of equal
// t the earlier), so the answers are the walks' (mesh_bvh.hpp, mesh_packets.hpp) exactly. For a
// mesh of a handful of triangles the loop is cheaper than the walk; the mesh bench's crossover
// table measures where the tree starts to pay.
#pragma once

#include <bit>
#include <cstring>
#include <optional>

#include "chapters/12_triangles/mesh_packets.hpp"

namespace raystep::triangles {

inline std::optional<MeshHit> closest_hit_by_loop(const MeshBvh& m, const vec3& origin, const vec3& direction,
                                                  float tmax, TraversalCounters& counters)
{
    const WatertightRay ray = make_watertight_ray(origin, direction);
    std::optional<MeshHit> best;
    float bound = tmax;
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
        ++counters.primitives_tested;
        const std::optional<TriangleHit> h = intersect_watertight(m.triangles[i], ray);
        if (h && h->t < bound) {  // strictly nearer: of equal t the earlier stays
            bound = h->t;
            best = MeshHit{h->t, m.mesh_index[i]};
        }
    }
    return best;
}

// closest_hits_by_loop for the lanes of `lanes`, which share r's shear.
inline void closest_in_lanes_by_loop(const MeshBvh& m, const RayPacket& packet, const detail::PacketRays& r,
                                     std::uint32_t lanes, PacketHits& out, TraversalCounters& counters)
{
    floatv best = detail::packet_lanes(packet.tmax);
    intv best_index = simd::splat_int(-1);
    const maskv live = simd::from_bitmask(lanes);
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
        ++counters.primitives_tested;
        const Triangle& tri = m.triangles[i];
        floatv t;
        maskv exact;
        maskv hit = detail::watertight_lanes(tri, r, live, t, exact);
        hit = detail::with_exact_lanes(tri, packet, hit, exact, t);  // t too: then compare it
        if (!simd::any(hit) || has_zero_area(tri)) continue;
        const maskv nearer = hit & simd::lt(t, best);
        best = simd::select(nearer, t, best);
        best_index = simd::select(nearer, simd::splat_int(static_cast<std::int32_t>(i)), best_index);
    }
    alignas(64) float t_out[kLanes];
    alignas(64) std::int32_t index_out[kLanes];
    std::memcpy(t_out, &best, sizeof best);
    std::memcpy(index_out, &best_index, sizeof best_index);
    for (int l = 0; l < kLanes; ++l)
        if (index_out[l] >= 0) out.t[l] = t_out[l], out.triangle[l] = m.mesh_index[static_cast<std::size_t>(index_out[l])];
}

inline PacketHits closest_hits_by_loop(const MeshBvh& m, const RayPacket& packet, TraversalCounters& counters)
{
    PacketHits out;
    for (int l = 0; l < kLanes; ++l) out.t[l] = INFINITY, out.triangle[l] = -1;
    detail::PacketRays r = detail::packet_rays(packet);
    detail::for_each_shear(
        packet, r, [&](std::uint32_t lanes) { closest_in_lanes_by_loop(m, packet, r, lanes, out, counters); },
        [&](int l) {  // one ray at a time, as closest_hits does
            if (const auto h = closest_hit_by_loop(m, packet.origin[l], packet.direction[l], packet.tmax[l], counters))
                out.t[l] = h->t, out.triangle[l] = h->triangle;
        });
    return out;
}

}  // namespace raystep::triangles
