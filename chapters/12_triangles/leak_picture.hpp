// The leak picture: an icosphere seen from the eye, and a ray from the eye aimed at points all
// along every edge it shows. Each ray that Moeller-Trumbore lets through (no triangle claims it
// where it meets the surface: it goes on to the far side) is a red dot at its pixel. The
// watertight test, on the same rays, leaves none. Written beside the chapter's image.
#pragma once

#include <cmath>
#include <utility>
#include <vector>

#include "chapters/12_triangles/leak_lab.hpp"
#include "chapters/12_triangles/render.hpp"
#include "chapters/12_triangles/scene_bvh.hpp"
#include "chapters/12_triangles/triangle_scene.hpp"
#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/shapes/mesh_shapes.hpp"

namespace raystep {

struct LeakPicture {
    int rays = 0;                     // rays aimed at visible edge points
    int leaks[2] = {0, 0};            // per method, indexed like kTriangleMethods
    int double_hits[2] = {0, 0};
};

inline constexpr int kLeakPictureLevel = 2;
inline constexpr int kPointsPerEdge = 24;

// Points along every edge the eye sees with both of its triangles, evenly spread (none at the
// corners, which the edges share), each in float as close to the edge as float can put it. An
// edge on the outline, between a triangle that faces the eye and one that faces away, is left
// out: a ray along the outline only grazes the mesh, and may miss it rightly by a rounding.
inline std::vector<vec3> points_along_facing_edges(const Mesh& mesh, const vec3& eye, int per_edge)
{
    auto faces_eye = [&](int i) {
        const Triangle tri = triangle_of(mesh, static_cast<std::size_t>(i));
        return glm::dot(geometric_normal(tri), tri.a - eye) < 0.0f;
    };
    std::vector<vec3> points;
    for (const MeshEdge& e : edges_of(mesh)) {
        if (e.triangles.size() != 2 || !faces_eye(e.triangles[0]) || !faces_eye(e.triangles[1])) continue;
        const vec3 p = mesh.vertices[static_cast<std::size_t>(e.a)];
        const vec3 q = mesh.vertices[static_cast<std::size_t>(e.b)];
        for (int s = 0; s < per_edge; ++s) points.push_back(p + (float(s) + 0.5f) / float(per_edge) * (q - p));
    }
    return points;
}

// A red square of side 3 at the pixel where `p` projects (the seed's camera: no turn).
inline void mark(Image& image, const Camera& camera, const vec3& p)
{
    const vec3 d = p - camera.eye;
    const int px = static_cast<int>(std::floor(float(camera.width / 2) + d.x / d.z * camera.focal() + 0.5f));
    const int py = static_cast<int>(std::floor(float(camera.height / 2) + d.y / d.z * camera.focal() + 0.5f));
    for (int y = py - 1; y <= py + 1; ++y)
        for (int x = px - 1; x <= px + 1; ++x)
            if (x >= 0 && y >= 0 && x < camera.width && y < camera.height) image.set_bytes(x, y, 230, 30, 30);
}

inline LeakPicture draw_leak_picture(const Camera& camera, Image& image)
{
    Scene scene;
    scene.background = vec3(0.03f, 0.05f, 0.12f);
    const Mesh mesh = icosphere(kLeakPictureLevel, dvec3(0.0), 250.0);
    add_mesh(scene, mesh, make_material(vec3(0.6f), 0.9f, 0.2f, 20.0f));
    scene.lights.push_back({{-450.0f, -550.0f, -650.0f}, vec3(0.9f)});
    const SceneBvh bvh(scene);
    Counters counters;
    TreeCounters tree;
    const DirectionTable table(camera);
    render_with_bvh(scene, bvh, camera, table, image, counters, tree);

    LeakPicture picture;
    const std::vector<Triangle> tris = triangles_of(mesh);
    for (const vec3& target : points_along_facing_edges(mesh, camera.eye, kPointsPerEdge)) {
        ++picture.rays;
        for (const TriangleMethod m : kTriangleMethods) {
            const int claims = claims_at_target(m, tris, camera.eye, target);
            const int i = static_cast<int>(m);
            picture.leaks[i] += claims == 0;
            picture.double_hits[i] += claims >= 2;
            if (m == TriangleMethod::moller_trumbore && claims == 0) mark(image, camera, target);
        }
    }
    return picture;
}

}  // namespace raystep
