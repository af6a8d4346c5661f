// Chapter 12's scene: chapter 04's ground and lights, and on the ground a model made of
// triangles (read from an OBJ file, or a cube when none is given), an icosphere, and beside it
// the true sphere it stands for. Every triangle of a mesh is an object of the scene, with the
// mesh's material: the scene stays one list of objects, and every chapter's loops take it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "chapters/12_triangles/smooth.hpp"
#include "common/scene/scene.hpp"
#include "common/shapes/mesh.hpp"
#include "common/shapes/mesh_shapes.hpp"

namespace raystep {

//! region add_mesh
// Each triangle of the mesh as an object with material m. A triangle that scaling squeezed
// onto a line (its corners rounded to float) has no plane, and is left out; how many were is
// returned.
inline int add_mesh(Scene& scene, const Mesh& mesh, const Material& m)
{
    scene.objects.reserve(scene.objects.size() + mesh.triangles.size());
    int left_out = 0;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const Triangle t = triangle_of(mesh, i);
        if (has_zero_area(t)) {
            ++left_out;
            continue;
        }
        scene.add(t, m);
    }
    return left_out;
}
//! endregion

// Models are usually drawn with y up; here y points down (common/scene/scene.hpp). Turning the
// model half a turn about the x axis (y to -y and z to -z) stands it up and keeps its winding
// (a mirror, y to -y alone, would turn every normal inward); a turn by `yaw` radians about the
// vertical then shows the side the scene wants toward the eye. In double, rounded once.
inline Mesh turned_upright(Mesh mesh, double yaw)
{
    const double c = std::cos(yaw), s = std::sin(yaw);
    const auto turn = [&](const vec3& v) {
        const dvec3 up(v.x, -double(v.y), -double(v.z));
        return vec3(dvec3(c * up.x + s * up.z, up.y, -s * up.x + c * up.z));
    };
    for (vec3& v : mesh.vertices) v = turn(v);
    for (vec3& n : mesh.normals) n = turn(n);
    return mesh;
}

// The mesh scaled and moved (placed_in_box, common/shapes/mesh.hpp) so that its box's largest
// side is `size`, its middle above (x, z) and its bottom (its largest y) on the ground.
inline Mesh standing_on_ground(const Mesh& mesh, float x, float z, float size)
{
    const BoundingBox box = mesh_bounds(mesh);
    const vec3 extent = box.hi - box.lo;
    const float half_height = 0.5f * size * extent.y / std::max({extent.x, extent.y, extent.z});
    return placed_in_box(mesh, {x, kGroundY - half_height, z}, size);
}

inline constexpr int kSceneIcosphereLevel = 2;  // 320 triangles: facets the eye can count

// Chapter 04's ground and its two lights, and nothing on the ground yet: the ground is object 0.
inline Scene ground_and_lights()
{
    Scene scene;
    scene.background = vec3(0.03f, 0.05f, 0.12f);
    scene.add(make_plane({0.0f, kGroundY, 0.0f}, {0.0f, -1.0f, 0.0f}, "ground"),
              make_material({0.48f, 0.46f, 0.42f}, 0.9f, 0.15f, 10.0f), Checker{{0.05f, 0.05f, 0.065f}, 120.0f});
    scene.lights.push_back({{-450.0f, -550.0f, -150.0f}, vec3(0.85f)});
    scene.lights.push_back({{600.0f, -350.0f, 50.0f}, vec3(0.45f, 0.42f, 0.38f)});
    return scene;
}

// With `normals`, the model's corner normals go there (if its file has them), its shadow rays
// from the lifted point (smooth.hpp); without, or for a file without normals, it is flat.
inline Scene triangle_scene(const Mesh& model, CornerNormals* normals = nullptr)
{
    Scene scene = ground_and_lights();
    const Mesh standing = standing_on_ground(model, -230.0f, -80.0f, 420.0f);
    const int first = static_cast<int>(scene.objects.size());
    add_mesh(scene, standing, make_material({0.80f, 0.55f, 0.30f}, 0.9f, 0.5f, 40.0f));
    if (normals != nullptr) add_corner_normals(*normals, standing, first, true);
    const float r = 120.0f;
    add_mesh(scene, icosphere(kSceneIcosphereLevel, dvec3(120.0, kGroundY - r, -40.0), r),
             make_material({0.20f, 0.65f, 0.25f}, 0.9f, 0.5f, 40.0f));
    scene.add(resting_on_plane(kGroundY, 400.0f, -40.0f, r), make_material({0.20f, 0.65f, 0.25f}, 0.9f, 0.5f, 40.0f));
    return scene;
}

}  // namespace raystep
