// The shadow terminator, measured and drawn: two icospheres of level 1, both shaded with the
// sphere's own normals blended across their triangles (smooth.hpp), lit from above. The
// left one starts its shadow rays from the flat triangle, the right one from Hanika's lifted
// point. A point the blended normal turns toward the light, whose shadow ray is stopped by its
// own sphere, is a point in the terminator's jagged band: the scene has nothing else that
// could stop it (the light is above both, and neither shades the other). Written
// beside the chapter's image; the report counts those points for each sphere.
#pragma once

#include <optional>
#include <string>

#include "chapters/12_triangles/render.hpp"
#include "chapters/12_triangles/scene_bvh.hpp"
#include "chapters/12_triangles/smooth.hpp"
#include "chapters/12_triangles/triangle_scene.hpp"
#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/shapes/mesh_shapes.hpp"
#include "common/shell/report.hpp"

namespace raystep {

inline constexpr int kTerminatorLevel = 1;  // 80 triangles: the band is wide enough to see

struct TerminatorCounts {
    int lit_by_blended[2] = {0, 0};   // [0]: the left sphere (flat start), [1]: the right (lifted)
    int self_shadowed[2] = {0, 0};
};

struct TerminatorScene {
    Scene scene;
    CornerNormals normals;
    int first_right = 0;  // objects from here on are the right sphere's
};

inline TerminatorScene terminator_scene()
{
    TerminatorScene t;
    t.scene.background = vec3(0.03f, 0.05f, 0.12f);
    const Material m = make_material({0.80f, 0.55f, 0.30f}, 0.9f, 0.3f, 30.0f);
    for (const bool lift : {false, true}) {
        const vec3 centre(lift ? 230.0f : -230.0f, 0.0f, 0.0f);
        const Mesh mesh = with_sphere_normals(icosphere(kTerminatorLevel, dvec3(centre), 190.0), centre);
        const int first = static_cast<int>(t.scene.objects.size());
        if (lift) t.first_right = first;
        add_mesh(t.scene, mesh, m);
        add_corner_normals(t.normals, mesh, first, lift);
    }
    // From above, a little in front: the line where the light turns away runs across both
    // spheres' middles, and neither sphere is between the other and the light.
    t.scene.lights.push_back({{0.0f, -1500.0f, -150.0f}, vec3(0.95f)});
    return t;
}

// Draws the two spheres and counts, per sphere, the points lit by the blended normal and of
// those the ones whose shadow ray the sphere itself stops.
inline TerminatorCounts draw_terminator_picture(const Camera& camera, Image& image)
{
    const TerminatorScene t = terminator_scene();
    const SceneBvh bvh(t.scene);
    const DirectionTable table(camera);
    Counters counters;
    TreeCounters tree;
    TerminatorCounts counts;
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            const Ray ray{camera.eye, table.at(x, y)};
            const std::optional<Hit> hit = bvh.closest_hit(ray, counters, tree);
            if (!hit) {
                image.set(x, y, encode_srgb(t.scene.background));
                continue;
            }
            const ShadedSurface s = shaded_surface(t.scene, &t.normals, ray, *hit);
            const int side = hit->object >= t.first_right ? 1 : 0;
            for (const PointLight& l : t.scene.lights) {
                ShadowRay shadow;
                if (!shadow_ray_toward(s.surface, s.shadow_origin, l, shadow)) continue;
                ++counts.lit_by_blended[side];
                counts.self_shadowed[side] += bvh.occluded(shadow.ray, shadow.distance, counters, tree) ? 1 : 0;
            }
            image.set(x, y, encode_srgb(direct_light(bvh, t.scene, s.surface, s.shadow_origin, counters, tree)));
        }
    return counts;
}

// The terminator picture's counts: shadow rays toward a light the blended normal faces, and of
// them the ones the point's own sphere stops, from the flat triangle and from the lifted point.
inline void report_terminator(Report& report, const TerminatorCounts& counts)
{
    report.heading("smooth shading: shadow rays toward a light the blended normal faces, icospheres of level " +
                   std::to_string(kTerminatorLevel));
    const char* starts[2] = {"from the flat triangle", "from the lifted point"};
    const char* keys[2] = {"flat", "lifted"};
    for (int i = 0; i < 2; ++i) {
        report.count(std::string("terminator_") + keys[i] + "_rays", std::string(starts[i]) + ": rays",
                     static_cast<std::uint64_t>(counts.lit_by_blended[i]));
        report.count(std::string("terminator_") + keys[i] + "_blocked",
                     std::string(starts[i]) + ": stopped by its own sphere",
                     static_cast<std::uint64_t>(counts.self_shadowed[i]));
    }
}

}  // namespace raystep
