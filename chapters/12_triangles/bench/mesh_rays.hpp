// The mesh bench's rays and the four ways it traces them: chapter 12's tree over the mesh
// (mesh_bvh.hpp) and Embree's (embree_mesh.hpp), each for closest hits (camera rays) and for
// "is anything in the way" (shadow rays), Embree a ray at a time and 16 at a time. Every way
// traces the same rays: the shadow rays start where our camera rays hit, toward one light.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "chapters/10_fast/bench/embree_scene.hpp"
#include "chapters/12_triangles/bench/embree_mesh.hpp"
#include "chapters/12_triangles/mesh_bvh.hpp"
#include "chapters/12_triangles/mesh_packets.hpp"
#include "common/camera/camera.hpp"
#include "common/shading/surface.hpp"

namespace raystep::bench {

// One ray per pixel, row by row. tmax 0: no ray at that pixel (a shadow ray where the camera
// ray missed).
struct RaySet {
    int width = 0, height = 0;
    std::vector<Ray> rays;
    std::vector<float> tmax;

    std::size_t at(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
    std::int64_t live() const
    {
        std::int64_t n = 0;
        for (const float t : tmax) n += t > 0.0f;
        return n;
    }
};

struct ClosestHits {
    std::vector<float> t;
    std::vector<int> triangle;  // the mesh's index; -1 for a miss
};

inline RaySet camera_rays(const Camera& camera)
{
    const DirectionTable table(camera);
    RaySet s{camera.width, camera.height, {}, {}};
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            s.rays.push_back({camera.eye, table.at(x, y)});
            s.tmax.push_back(INFINITY);
        }
    return s;
}

// From each hit toward the light, from chapter 06's offset origin (the hit point's error box
// pushed behind it along the normal), as far as the light.
inline RaySet shadow_rays(const RaySet& camera, const ClosestHits& hits, const Mesh& mesh, const vec3& light)
{
    RaySet s{camera.width, camera.height, camera.rays, std::vector<float>(camera.rays.size(), 0.0f)};
    for (std::size_t i = 0; i < camera.rays.size(); ++i) {
        if (hits.triangle[i] < 0) continue;
        const Triangle tri = triangle_of(mesh, static_cast<std::size_t>(hits.triangle[i]));
        const SurfacePoint p = surface_point(tri, camera.rays[i].at(hits.t[i]));
        const vec3 to_light = light - p.point;
        const float distance = glm::length(to_light);
        const vec3 w = to_light / distance;
        const vec3 n = facing(geometric_normal(tri), camera.rays[i].direction);
        s.rays[i] = {offset_ray_origin(p.point, p.error, n, w), w};
        s.tmax[i] = distance;
    }
    return s;
}

// Rows shared among `threads` pinned threads (chapter 10's bench's parallel_rows), each row in
// blocks of `size` neighbours: block(x0, y, lanes), lanes = the block's rays (fewer at a row's end).
template <typename Block>
void in_blocks(const RaySet& s, int size, int threads, Block&& block)
{
    Counters unused;
    parallel_rows(s.height, threads, true, unused, [&](int y, Counters&) {
        for (int x0 = 0; x0 < s.width; x0 += size) block(x0, y, std::min(size, s.width - x0));
    });
}

// ---- Ours: one ray at a time through the tree, rows shared among `threads` pinned threads.
inline void ours_closest(const triangles::MeshBvh& m, const RaySet& s, ClosestHits& out, int threads,
                         triangles::TraversalCounters* work = nullptr)
{
    Counters unused;
    std::vector<triangles::TraversalCounters> per(static_cast<std::size_t>(s.height));
    parallel_rows(s.height, threads, true, unused, [&](int y, Counters&) {
        for (int x = 0; x < s.width; ++x) {
            const std::size_t i = s.at(x, y);
            const auto hit = triangles::closest_hit(m, s.rays[i].origin, s.rays[i].direction, s.tmax[i],
                                                    per[static_cast<std::size_t>(y)]);
            out.t[i] = hit ? hit->t : INFINITY;
            out.triangle[i] = hit ? hit->triangle : -1;
        }
    });
    if (work)
        for (const auto& c : per) work->nodes_visited += c.nodes_visited, work->primitives_tested += c.primitives_tested;
}

inline void ours_occluded(const triangles::MeshBvh& m, const RaySet& s, std::vector<char>& blocked, int threads)
{
    Counters unused;
    parallel_rows(s.height, threads, true, unused, [&](int y, Counters&) {
        triangles::TraversalCounters c;
        for (int x = 0; x < s.width; ++x) {
            const std::size_t i = s.at(x, y);
            blocked[i] = s.tmax[i] > 0.0f &&
                         triangles::occluded(m, s.rays[i].origin, s.rays[i].direction, s.tmax[i], c);
        }
    });
}

// ---- Ours in packets (mesh_packets.hpp): kLanes neighbours of a row at a time.
inline triangles::RayPacket packet_at(const RaySet& s, int x0, int y)
{
    triangles::RayPacket p;
    for (int l = 0; l < simd::kLanes; ++l) {
        const int x = std::min(x0 + l, s.width - 1);
        const std::size_t i = s.at(x, y);
        p.origin[l] = s.rays[i].origin, p.direction[l] = s.rays[i].direction, p.tmax[l] = s.tmax[i];
        if (x0 + l < s.width && s.tmax[i] > 0.0f) p.live |= 1u << l;
    }
    return p;
}

inline void ours_closest_packets(const triangles::MeshBvh& m, const RaySet& s, ClosestHits& out, int threads)
{
    in_blocks(s, simd::kLanes, threads, [&](int x0, int y, int lanes) {
        triangles::TraversalCounters c;
        const triangles::PacketHits h = triangles::closest_hits(m, packet_at(s, x0, y), c);
        for (int l = 0; l < lanes; ++l) {
            out.t[s.at(x0 + l, y)] = h.t[l];
            out.triangle[s.at(x0 + l, y)] = h.triangle[l];
        }
    });
}

inline void ours_occluded_packets(const triangles::MeshBvh& m, const RaySet& s, std::vector<char>& blocked, int threads)
{
    in_blocks(s, simd::kLanes, threads, [&](int x0, int y, int lanes) {
        triangles::TraversalCounters c;
        const std::uint32_t b = triangles::occluded_lanes(m, packet_at(s, x0, y), c);
        for (int l = 0; l < lanes; ++l) blocked[s.at(x0 + l, y)] = (b >> l) & 1u;
    });
}

// ---- Embree: rtcIntersect1 / rtcOccluded1 a ray at a time, or 16 neighbours of a row at a
// time (rtcIntersect16 / rtcOccluded16, marked coherent), the lanes without a ray left out.
inline void embree_closest(const EmbreeMesh& e, const RaySet& s, ClosestHits& out, int threads, bool packets)
{
    in_blocks(s, 16, threads, [&](int x0, int y, int lanes) {
        RTCIntersectContext context;
        if (!packets) {
            for (int l = 0; l < lanes; ++l) {
                const std::size_t i = s.at(x0 + l, y);
                rtcInitIntersectContext(&context);
                RTCRayHit rh{};
                set_ray(rh.ray, s.rays[i], s.tmax[i]);
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(e.get(), &context, &rh);
                const bool hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
                out.t[i] = hit ? rh.ray.tfar : INFINITY;
                out.triangle[i] = hit ? static_cast<int>(rh.hit.primID) : -1;
            }
            return;
        }
        alignas(64) RTCRayHit16 rh;
        alignas(64) int valid[16];
        for (int l = 0; l < 16; ++l) {
            valid[l] = l < lanes ? -1 : 0;
            if (l < lanes) set_lane(rh.ray, l, s.rays[s.at(x0 + l, y)], s.tmax[s.at(x0 + l, y)]);
            else set_idle_lane(rh.ray, l);
            rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        rtcIntersect16(valid, e.get(), &context, &rh);
        for (int l = 0; l < lanes; ++l) {
            const std::size_t i = s.at(x0 + l, y);
            const bool hit = rh.hit.geomID[l] != RTC_INVALID_GEOMETRY_ID;
            out.t[i] = hit ? rh.ray.tfar[l] : INFINITY;
            out.triangle[i] = hit ? static_cast<int>(rh.hit.primID[l]) : -1;
        }
    });
}

// A blocked ray comes back with tfar = -inf (Embree's convention for rtcOccluded).
inline void embree_occluded(const EmbreeMesh& e, const RaySet& s, std::vector<char>& blocked, int threads,
                            bool packets)
{
    in_blocks(s, 16, threads, [&](int x0, int y, int lanes) {
        RTCIntersectContext context;
        if (!packets) {
            for (int l = 0; l < lanes; ++l) {
                const std::size_t i = s.at(x0 + l, y);
                blocked[i] = false;
                if (!(s.tmax[i] > 0.0f)) continue;
                rtcInitIntersectContext(&context);
                RTCRay r{};
                set_ray(r, s.rays[i], s.tmax[i]);
                rtcOccluded1(e.get(), &context, &r);
                blocked[i] = r.tfar < 0.0f;
            }
            return;
        }
        alignas(64) RTCRay16 r;
        alignas(64) int valid[16];
        for (int l = 0; l < 16; ++l) {
            const bool live = l < lanes && s.tmax[s.at(x0 + l, y)] > 0.0f;
            valid[l] = live ? -1 : 0;
            if (live) set_lane(r, l, s.rays[s.at(x0 + l, y)], s.tmax[s.at(x0 + l, y)]);
            else set_idle_lane(r, l);
        }
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        rtcOccluded16(valid, e.get(), &context, &r);
        for (int l = 0; l < lanes; ++l) blocked[s.at(x0 + l, y)] = valid[l] != 0 && r.tfar[l] < 0.0f;
    });
}

// How two answers for the same rays differ: hit against miss, or another triangle (at a shared
// edge either neighbour is right), and the largest difference in t over the rays that hit the
// same triangle, relative to t.
struct Agreement {
    std::int64_t hit_or_miss = 0, other_triangle = 0, blocked_differently = 0;
    double largest_t_difference = 0.0;
};

inline Agreement compare(const ClosestHits& a, const ClosestHits& b)
{
    Agreement g;
    for (std::size_t i = 0; i < a.t.size(); ++i) {
        if ((a.triangle[i] < 0) != (b.triangle[i] < 0)) ++g.hit_or_miss;
        else if (a.triangle[i] != b.triangle[i]) ++g.other_triangle;
        else if (a.triangle[i] >= 0)
            g.largest_t_difference = std::max(g.largest_t_difference, std::abs(double(a.t[i]) - b.t[i]) / a.t[i]);
    }
    return g;
}

inline Agreement compare(const std::vector<char>& a, const std::vector<char>& b)
{
    Agreement g;
    for (std::size_t i = 0; i < a.size(); ++i) g.blocked_differently += (a[i] != 0) != (b[i] != 0);
    return g;
}

}  // namespace raystep::bench
