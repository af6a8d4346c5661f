// The mesh bench's crossover table: small closed meshes (the cube, icospheres of level 0 to 3),
// in view and around the eye, searched by a loop over every triangle and through the tree, one
// ray at a time and in packets, for the camera rays of a small picture. Where the tree starts
// to pay is where a mesh stops being small enough to trace without one.
#pragma once

#include <functional>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "chapters/10_fast/bench/table_text.hpp"
#include "chapters/12_triangles/bench/mesh_rays.hpp"
#include "chapters/12_triangles/mesh_loop.hpp"
#include "common/shapes/mesh_shapes.hpp"
#include "common/shell/report.hpp"

namespace raystep::bench {

// The closest hits of every ray of `s`, by `search` (one of the four), one thread.
template <typename Search>
void closest_each(const RaySet& s, ClosestHits& out, Search&& search)
{
    for (std::size_t i = 0; i < s.rays.size(); ++i) {
        const auto h = search(s.rays[i], s.tmax[i]);
        out.t[i] = h ? h->t : INFINITY;
        out.triangle[i] = h ? h->triangle : -1;
    }
}

template <typename Search>
void closest_in_packets(const RaySet& s, ClosestHits& out, Search&& search)
{
    for (int y = 0; y < s.height; ++y)
        for (int x0 = 0; x0 < s.width; x0 += simd::kLanes) {
            const triangles::PacketHits h = search(packet_at(s, x0, y));
            for (int l = 0; l < simd::kLanes && x0 + l < s.width; ++l)
                out.t[s.at(x0 + l, y)] = h.t[l], out.triangle[s.at(x0 + l, y)] = h.triangle[l];
        }
}

// The table on stdout and its array in the JSON. Each search's answers must be the tree's.
inline void print_crossover(const Camera& camera, int rounds, std::ostringstream& json)
{
    // Each mesh twice: in the middle of the picture, where most rays miss its box (one box test
    // each), and around the eye, where every ray enters the box and meets the mesh.
    struct Small { std::string name; Mesh mesh; };
    std::vector<Small> meshes;
    for (const bool around : {false, true}) {
        const std::string where = around ? ", around the eye" : "";
        const double size = around ? 3000.0 : 350.0;
        meshes.push_back({"cube" + where, cube(dvec3(0.0), size * 0.7)});
        for (int level = 0; level <= 3; ++level)
            meshes.push_back({"icosphere" + std::to_string(level) + where, icosphere(level, dvec3(0.0), size)});
    }
    const RaySet rays = camera_rays(camera);
    std::cout << "\ncrossover: the camera rays at " << camera.width << "x" << camera.height
              << ", 1 thread, median of " << rounds << " (ms a frame)\n  " << pad("mesh", 28, true) << pad("triangles", 10)
              << pad("loop", 10) << pad("tree", 10) << pad("loop, packets", 15) << pad("tree, packets", 15) << "\n";
    json << ",\n  \"crossover\": [";
    for (std::size_t k = 0; k < meshes.size(); ++k) {
        const triangles::MeshBvh tree = triangles::build_mesh_bvh(meshes[k].mesh);
        triangles::TraversalCounters c;
        auto answers = [&] { return ClosestHits{std::vector<float>(rays.rays.size()), std::vector<int>(rays.rays.size())}; };
        std::vector<ClosestHits> found(4, answers());
        const std::vector<std::function<void()>> searches = {
            [&] { closest_each(rays, found[0], [&](const Ray& r, float tmax) { return triangles::closest_hit_by_loop(tree, r.origin, r.direction, tmax, c); }); },
            [&] { closest_each(rays, found[1], [&](const Ray& r, float tmax) { return triangles::closest_hit(tree, r.origin, r.direction, tmax, c); }); },
            [&] { closest_in_packets(rays, found[2], [&](const triangles::RayPacket& p) { return triangles::closest_hits_by_loop(tree, p, c); }); },
            [&] { closest_in_packets(rays, found[3], [&](const triangles::RayPacket& p) { return triangles::closest_hits(tree, p, c); }); }};
        std::vector<std::vector<double>> times(searches.size());
        for (int round = rounds > 1 ? -1 : 0; round < rounds; ++round)  // a warm-up, but in a quick run
            for (std::size_t s = 0; s < searches.size(); ++s) {
                Stopwatch watch;
                searches[s]();
                if (round >= 0) times[s].push_back(watch.elapsed_ms());
            }
        for (std::size_t s = 0; s < searches.size(); ++s) {
            const Agreement a = compare(found[1], found[s]);
            if (a.hit_or_miss || a.other_triangle || a.largest_t_difference > 0.0)
                throw std::logic_error(meshes[k].name + ": a loop's answers differ from the tree's");
        }
        std::cout << "  " << pad(meshes[k].name, 28, true) << pad(Report::grouped(meshes[k].mesh.triangles.size()), 10);
        json << (k ? "," : "") << "\n    {\"mesh\": \"" << meshes[k].name << "\", \"triangles\": " << meshes[k].mesh.triangles.size()
             << ", \"loop_ms\": " << median(times[0]) << ", \"tree_ms\": " << median(times[1])
             << ", \"loop_packets_ms\": " << median(times[2]) << ", \"tree_packets_ms\": " << median(times[3]) << "}";
        for (std::size_t s = 0; s < searches.size(); ++s) std::cout << pad(approx(median(times[s]), 2), s < 2 ? 10 : 15);
        std::cout << "\n";
    }
    json << "\n  ]";
    std::cout << "  every search found the tree's hits, ray for ray\n";
}

}  // namespace raystep::bench
