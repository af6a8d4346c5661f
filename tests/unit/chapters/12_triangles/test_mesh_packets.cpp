// Chapter 12's mesh tree walked in packets (chapters/12_triangles/mesh_packets.hpp) must answer
// exactly as the scalar walk (mesh_bvh.hpp) does, ray by ray: the same t bit for bit and the
// same triangle for closest hits, the same yes or no for shadow rays. Packets of neighbouring
// camera rays (one permutation for all lanes), of rays in every direction (walked once per
// permutation, each way along each axis), of rays aimed at corners (edge functions of exactly
// 0: decided in double), with lanes left out, and with lanes of no valid direction (the scalar
// test). The loops over every triangle (mesh_loop.hpp) are held to
// the same answers. This binary is built without -march=native, so it tests the
// lane count of plain x86-64 (4, SSE2); the mesh bench checks the same on its machine's width.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "chapters/12_triangles/mesh_loop.hpp"
#include "chapters/12_triangles/mesh_packets.hpp"
#include "common/camera/camera.hpp"
#include "common/maths/random.hpp"
#include "common/shapes/mesh_shapes.hpp"

using namespace raystep;
using namespace raystep::triangles;

namespace {

struct Differences {
    int packets = 0, rays = 0, hits = 0, closest = 0, occluded = 0, loops = 0;
    int mixed = 0;  // packets whose live lanes have more than one shear permutation
};

// Whether the live lanes of p would choose more than one permutation of the axes.
bool mixed_permutations(const RayPacket& p)
{
    int first = -1;
    for (int l = 0; l < kLanes; ++l) {
        if (!((p.live >> l) & 1u)) continue;
        const WatertightRay w = make_watertight_ray(p.origin[l], p.direction[l]);
        const int key = w.kx * 9 + w.ky * 3 + w.kz;
        if (first < 0) first = key;
        if (key != first) return true;
    }
    return false;
}

// One packet against the scalar walk: closest hits, then shadow questions with a tmax at, just
// above and short of each lane's hit.
void compare_packet(const MeshBvh& m, RayPacket p, Differences& d)
{
    TraversalCounters c;
    const PacketHits h = closest_hits(m, p, c);
    ++d.packets;
    d.mixed += mixed_permutations(p);
    for (int l = 0; l < kLanes; ++l) {
        if (!((p.live >> l) & 1u)) {
            d.closest += h.triangle[l] != -1;  // a lane left out has no hit
            continue;
        }
        ++d.rays;
        const auto s = closest_hit(m, p.origin[l], p.direction[l], p.tmax[l], c);
        d.hits += s.has_value();
        d.closest += s ? !(h.triangle[l] == s->triangle && h.t[l] == s->t) : h.triangle[l] != -1;
        // And the loops over every triangle (mesh_loop.hpp), the same answers without the tree.
        const auto by_loop = closest_hit_by_loop(m, p.origin[l], p.direction[l], p.tmax[l], c);
        d.loops += s ? !(by_loop && by_loop->triangle == s->triangle && by_loop->t == s->t) : by_loop.has_value();
        if (m.triangles.size() <= 2000) {
            const PacketHits hl = closest_hits_by_loop(m, p, c);
            d.loops += s ? !(hl.triangle[l] == s->triangle && hl.t[l] == s->t) : hl.triangle[l] != -1;
        }
    }
    for (const float scale : {1.0f, 1.0f + 0x1p-20f, 0.5f}) {
        RayPacket q = p;
        for (int l = 0; l < kLanes; ++l)
            if (h.triangle[l] >= 0) q.tmax[l] = h.t[l] * scale;
        const std::uint32_t blocked = occluded_lanes(m, q, c);
        for (int l = 0; l < kLanes; ++l) {
            const bool live = (q.live >> l) & 1u;
            const bool expected = live && occluded(m, q.origin[l], q.direction[l], q.tmax[l], c);
            d.occluded += ((blocked >> l) & 1u) != static_cast<std::uint32_t>(expected);
        }
    }
}

// Camera rays of a small picture, kLanes neighbours of a row per packet, every few packets
// with some lanes left out.
void camera_packets(const MeshBvh& m, const Camera& camera, Differences& d)
{
    const DirectionTable table(camera);
    int n = 0;
    for (int y = 0; y < camera.height; ++y)
        for (int x0 = 0; x0 < camera.width; x0 += kLanes, ++n) {
            RayPacket p;
            for (int l = 0; l < kLanes; ++l) {
                p.origin[l] = camera.eye;
                p.direction[l] = table.at(std::min(x0 + l, camera.width - 1), y);
                p.tmax[l] = INFINITY;
                if (x0 + l < camera.width && (n % 3 != 0 || l % 2 == 0)) p.live |= 1u << l;
            }
            if (p.live) compare_packet(m, p, d);
        }
}

// Rays from anywhere around the mesh: toward random points of its box, or exactly at its
// corners (shared by several triangles: edge functions of 0).
void scattered_packets(const MeshBvh& m, const Mesh& mesh, bool at_corners, Differences& d)
{
    const BoundingBox box = mesh_bounds(mesh);
    const vec3 middle = 0.5f * (box.lo + box.hi);
    const float reach = glm::length(box.hi - box.lo);
    Random random(at_corners ? 7 : 5);
    for (int k = 0; k < 200; ++k) {
        RayPacket p;
        p.live = (1u << kLanes) - 1u;
        // Half the packets share one origin and aim close together (the SIMD path), half not.
        const bool together = k % 2 == 0;
        const vec3 shared = middle + reach * vec3(random.uniform_float(-1, 1), random.uniform_float(-1, 1), -1.0f);
        for (int l = 0; l < kLanes; ++l) {
            const vec3 from = together ? shared
                                       : middle + reach * glm::normalize(vec3(random.uniform_float(-1, 1),
                                                                              random.uniform_float(-1, 1),
                                                                              random.uniform_float(-1, 1)));
            const vec3 to = at_corners ? mesh.vertices[static_cast<std::size_t>(random.uniform_float(0, 1) *
                                                                                 (mesh.vertices.size() - 1))]
                                       : vec3(random.uniform_float(box.lo.x, box.hi.x),
                                              random.uniform_float(box.lo.y, box.hi.y),
                                              random.uniform_float(box.lo.z, box.hi.z));
            p.origin[l] = from;
            p.direction[l] = glm::normalize(to - from);
            p.tmax[l] = INFINITY;
        }
        compare_packet(m, p, d);
    }
}

// Rays along +z from a grid whose lines run through the cube's edges and its faces' diagonals:
// the sheared corners' coordinates are exactly 0 there, and so are edge functions.
void grid_packets(const MeshBvh& m, float half, Differences& d)
{
    for (int row = 0; row <= 8; ++row) {
        RayPacket p;
        p.live = (1u << kLanes) - 1u;
        for (int l = 0; l < kLanes; ++l) {
            const float step = 2.0f * half / 8.0f;
            p.origin[l] = vec3(-half + step * static_cast<float>(l % 9), -half + step * static_cast<float>(row), -5.0f * half);
            p.direction[l] = vec3(0.0f, 0.0f, 1.0f);
            p.tmax[l] = INFINITY;
        }
        compare_packet(m, p, d);
    }
}

// Camera packets with a lane of no direction and one of a direction with a NaN: make_watertight_ray
// finds no valid shear for them, so the scalar test decides them, first lane or not.
void invalid_lane_packets(const MeshBvh& m, const Camera& camera, Differences& d)
{
    const DirectionTable table(camera);
    for (const int odd : {0, 1, kLanes - 1}) {
        RayPacket p;
        p.live = (1u << kLanes) - 1u;
        for (int l = 0; l < kLanes; ++l) {
            p.origin[l] = camera.eye;
            p.direction[l] = table.at(camera.width / 2 - kLanes / 2 + l, camera.height / 2);
            p.tmax[l] = INFINITY;
        }
        p.direction[odd] = vec3(0.0f);
        p.direction[(odd + 2) % kLanes] = vec3(0.0f, NAN, 1.0f);
        compare_packet(m, p, d);
    }
}

}  // namespace

TEST_CASE("mesh packets: every lane's answer is the scalar walk's, bit for bit")
{
    const std::vector<Mesh> meshes = {icosphere(4, dvec3(0.0), 300.0), cube(dvec3(0.0), 200.0),
                                      terrain(24, dvec3(0.0, 250.0, 300.0), 1500.0, 400.0)};
    Camera camera;
    camera.width = 64, camera.height = 48;
    camera.eye = vec3(0.0f, 0.0f, -60.0f) * 10.0f;
    camera.focal_640 = 255.0f;
    for (const Mesh& mesh : meshes) {
        const MeshBvh m = build_mesh_bvh(mesh);
        Differences d;
        camera_packets(m, camera, d);
        scattered_packets(m, mesh, false, d);
        scattered_packets(m, mesh, true, d);
        grid_packets(m, 200.0f, d);
        invalid_lane_packets(m, camera, d);
        CAPTURE(mesh.triangles.size());
        CHECK(d.rays > 1000);
        CHECK(d.mixed > 200);  // the walk once per permutation is tested
        CHECK(d.hits > 200);  // the rays meet the mesh
        CHECK(d.closest == 0);
        CHECK(d.occluded == 0);
        CHECK(d.loops == 0);
    }
}
