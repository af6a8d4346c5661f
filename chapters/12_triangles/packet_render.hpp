// Chapter 12's picture drawn a packet at a time, fast enough to fly (the window: --window):
// the scene's triangles go into one mesh tree (mesh_bvh.hpp) and are searched kLanes rays at
// once (mesh_packets.hpp); the few objects without a place in it, the ground and the sphere,
// are tested lane by lane beside it; each lane is then shaded as render.hpp shades one ray,
// and its shadow rays go through the tree in packets too, one light at a time.
//
// The picture is render_with_bvh's, and the same bytes for any number of threads. The two
// share every rule but one: of two triangles hit at the same t, the mesh tree keeps the one
// earlier in its own order, the scene's tree the one earlier in the scene. A ray exactly over a
// shared edge does not make such a tie (the watertight test's tie rule gives it to one of the
// two triangles); triangles that overlap, or touch at one point from different sides, can. The
// report counts the pixels that differ (none, at the seed's 640x480), and
// tests/unit/chapters/12_triangles/test_packet_render.cpp holds its scenes to the same bytes.
#pragma once

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <optional>
#include <variant>
#include <vector>

#include "chapters/10_fast/primary_rays.hpp"
#include "chapters/10_fast/workers.hpp"
#include "chapters/12_triangles/mesh_packets.hpp"
#include "chapters/12_triangles/render.hpp"

namespace raystep {

// One of the scene's objects outside the mesh tree, and its place in the scene.
template <typename Shape>
struct Numbered {
    int object;
    Shape shape;
};

// The scene split for the packets: its triangles as one mesh (triangle i is the scene's
// object `object_of[i]`), and its planes and spheres, each kind in a list of its own. (Tested
// through std::visit, the variant's optional result was put together in memory and read back
// at once, a stall of the store buffer: 35.0 ms a frame against 29.9 on one thread, one run.)
struct SplitScene {
    Mesh triangles;
    std::vector<int> object_of;
    std::vector<Numbered<Plane>> planes;
    std::vector<Numbered<Sphere>> spheres;
};

inline SplitScene split_scene(const Scene& scene)
{
    SplitScene split;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Shape& shape = scene.objects[i].shape;
        const int object = static_cast<int>(i);
        if (const Plane* p = std::get_if<Plane>(&shape)) split.planes.push_back({object, *p});
        if (const Sphere* s = std::get_if<Sphere>(&shape)) split.spheres.push_back({object, *s});
        const Triangle* t = std::get_if<Triangle>(&shape);
        if (t == nullptr) continue;
        const int first = static_cast<int>(split.triangles.vertices.size());
        split.triangles.vertices.insert(split.triangles.vertices.end(), {t->a, t->b, t->c});
        split.triangles.triangles.push_back({first, first + 1, first + 2});
        split.object_of.push_back(static_cast<int>(i));
    }
    return split;
}

class PacketRenderer {
public:
    // `normals`: the scene's corner normals (triangle_scene's), or none: flat.
    PacketRenderer(const Scene& scene, const Camera& camera, int threads, const CornerNormals* normals = nullptr)
        : scene_(scene), camera_(camera), normals_(normals), split_(split_scene(scene)),
          tree_(triangles::build_mesh_bvh(split_.triangles)), primary_(camera, true, false),
          workers_(threads > 0 ? threads : fast::Workers::cpus(), false)
    {
    }
    PacketRenderer(const PacketRenderer&) = delete;  // holds references to the scene
    PacketRenderer& operator=(const PacketRenderer&) = delete;

    // A moving camera, as chapter 10's renderer takes it (chapter 11's window turns it).
    void set_view(const vec3& eye, const glm::mat3& turn) { primary_.set_view(eye, turn); }
    void set_camera_table(fast::DirectionTableSoA table) { primary_.set_table(std::move(table)); }

    int threads() const { return workers_.count(); }

    // One frame; `tree` gets the boxes the packets tested (each box once for all its lanes).
    void render(Image& image, Counters& counters, TreeCounters* tree = nullptr) const
    {
        std::atomic<int> next_row{0};
        std::vector<Counters> part(static_cast<std::size_t>(workers_.count()));
        std::vector<triangles::TraversalCounters> walked(part.size());
        workers_.run([&](int id) {  // rows handed out one at a time: the model's rows cost more
            for (int y = next_row++; y < camera_.height; y = next_row++)
                for (int x0 = 0; x0 < camera_.width; x0 += simd::kLanes)
                    render_packet(x0, y, image, part[static_cast<std::size_t>(id)], walked[static_cast<std::size_t>(id)]);
        });
        for (std::size_t i = 0; i < part.size(); ++i) {
            part[i].intersection_tests += static_cast<std::uint64_t>(walked[i].primitives_tested);
            counters += part[i];
            if (tree) tree->nodes_visited += static_cast<std::uint64_t>(walked[i].nodes_visited);
        }
    }

private:
    using Lanes = std::uint32_t;  // one bit per lane
    static constexpr int kLanes = simd::kLanes;

    // The camera rays of pixels x0 .. x0 + kLanes - 1 of row y, in the mesh packets' form.
    triangles::RayPacket camera_packet(int x0, int y) const
    {
        const fast::Packet p = primary_.packet(x0, y);
        alignas(64) float d[3][kLanes];
        std::memcpy(d[0], &p.dx, sizeof d[0]);
        std::memcpy(d[1], &p.dy, sizeof d[1]);
        std::memcpy(d[2], &p.dz, sizeof d[2]);
        triangles::RayPacket rays;
        const int lanes = std::min(kLanes, camera_.width - x0);
        for (int l = 0; l < kLanes; ++l) {
            rays.origin[l] = primary_.eye();
            rays.direction[l] = {d[0][l], d[1][l], d[2][l]};
            rays.tmax[l] = INFINITY;
        }
        rays.live = (Lanes{1} << lanes) - 1u;  // kLanes is at most 16
        return rays;
    }

    // The nearest of a lane's mesh hit and the other objects: the nearer, and of two at the
    // same t the object earlier in the scene (the scene tree's rule, which makes the order of
    // the tests below of no account).
    std::optional<Hit> nearest(const Ray& ray, float mesh_t, int mesh_triangle, Counters& c) const
    {
        Hit best{mesh_t, mesh_triangle < 0 ? -1 : split_.object_of[static_cast<std::size_t>(mesh_triangle)]};
        const float a = glm::dot(ray.direction, ray.direction);
        const auto keep_nearer = [&](const auto& others) {
            for (const auto& o : others) {
                ++c.intersection_tests;
                const std::optional<float> t = intersect(o.shape, ray, a, 0.0f);
                if (t && (*t < best.t || (*t == best.t && (best.object < 0 || o.object < best.object))))
                    best = {*t, o.object};
            }
        };
        keep_nearer(split_.planes);
        keep_nearer(split_.spheres);
        if (best.object < 0) return std::nullopt;
        ++c.hits;
        return best;
    }

    // Is one of the other objects closer than `distance` along the shadow ray?
    bool blocked_by_others(const Ray& ray, float distance, Counters& c) const
    {
        const float a = glm::dot(ray.direction, ray.direction);
        const auto any_nearer = [&](const auto& others) {
            for (const auto& o : others) {
                ++c.intersection_tests;
                const std::optional<float> t = intersect(o.shape, ray, a, 0.0f);
                if (t && *t < distance) return true;
            }
            return false;
        };
        return any_nearer(split_.planes) || any_nearer(split_.spheres);
    }

    //! region render_packet
    // One packet: the camera rays' nearest hits, then for each light the shadow rays of the lanes
    // it lights, in one packet, each lane's light added in the order direct_light adds it.
    void render_packet(int x0, int y, Image& image, Counters& c, triangles::TraversalCounters& walked) const
    {
        const triangles::RayPacket rays = camera_packet(x0, y);
        c.primary_rays += static_cast<std::uint64_t>(std::popcount(rays.live));
        const triangles::PacketHits mesh = triangles::closest_hits(tree_, rays, walked);
        ShadedSurface surface[kLanes];
        vec3 colour[kLanes];
        Lanes shaded = 0;  // the lanes that hit something
        for (Lanes live = rays.live; live != 0; live &= live - 1) {
            const int l = std::countr_zero(live);
            const Ray ray{rays.origin[l], rays.direction[l]};
            const std::optional<Hit> hit = nearest(ray, mesh.t[l], mesh.triangle[l], c);
            colour[l] = scene_.background;
            if (!hit) continue;
            surface[l] = shaded_surface(scene_, normals_, ray, *hit);
            colour[l] = ambient_term(surface[l].surface.material);
            shaded |= Lanes{1} << l;
        }
        for (const PointLight& light : scene_.lights) add_light(light, surface, shaded, colour, c, walked);
        for (Lanes live = rays.live; live != 0; live &= live - 1) {
            const int l = std::countr_zero(live);
            image.set(x0 + l, y, encode_srgb(colour[l]));
        }
    }
    //! endregion

    // One light's share of the shaded lanes: their shadow rays toward it in one packet, and its
    // diffuse and specular light added where nothing is in the way.
    void add_light(const PointLight& light, const ShadedSurface* surface, Lanes shaded, vec3* colour, Counters& c,
                   triangles::TraversalCounters& walked) const
    {
        triangles::RayPacket shadows;
        ShadowRay shadow[kLanes];
        for (; shaded != 0; shaded &= shaded - 1) {
            const int l = std::countr_zero(shaded);
            if (!shadow_ray_toward(surface[l].surface, surface[l].shadow_origin, light, shadow[l])) continue;
            shadows.origin[l] = shadow[l].ray.origin;
            shadows.direction[l] = shadow[l].ray.direction;
            shadows.tmax[l] = shadow[l].distance;
            shadows.live |= Lanes{1} << l;
        }
        if (shadows.live == 0) return;
        c.shadow_rays += static_cast<std::uint64_t>(std::popcount(shadows.live));
        Lanes blocked = triangles::occluded_lanes(tree_, shadows, walked);
        for (Lanes open = shadows.live & ~blocked; open != 0; open &= open - 1) {  // the planes and spheres
            const int l = std::countr_zero(open);
            if (blocked_by_others(shadow[l].ray, shadow[l].distance, c)) blocked |= Lanes{1} << l;
        }
        c.hits += static_cast<std::uint64_t>(std::popcount(blocked));
        for (Lanes lit = shadows.live & ~blocked; lit != 0; lit &= lit - 1) {
            const int l = std::countr_zero(lit);
            const Surface& s = surface[l].surface;
            colour[l] += diffuse_and_specular(s.material, light.intensity, shadow[l].ray.direction, s.normal, s.to_eye);
        }
    }

    const Scene& scene_;
    const Camera camera_;
    const CornerNormals* normals_;
    SplitScene split_;
    triangles::MeshBvh tree_;
    fast::PrimaryRays primary_;
    mutable fast::Workers workers_;  // run() is one frame at a time, as render() is
};

}  // namespace raystep
