// Chapter 12's tessellation lab: how many triangles does a mesh need before its picture is as
// good as the shape it stands for? One sphere on chapter 04's ground, drawn once exactly (a
// Sphere, chapter 02's quadratic) and then as icospheres of level 0 to 7 (20 to 327,680
// triangles) with the same centre, radius and material, each through the scene's tree
// (render_with_bvh) at the program's size. Each mesh's image is compared with the exact one in
// sRGB levels (chapter 08's image_error), over the whole image and over the sphere's pixels
// alone; beside the error stand the tree's build time and the render time: error against time,
// as chapter 03 weighs its methods.
//
// The icosphere's corners lie ON the sphere, so between its corners every triangle is a chord,
// inside the sphere: the mesh is a little smaller than the sphere (its outline shrinks, its
// shadow too), and each triangle is flat, so its one normal is the sphere's only at its
// middle. Both errors fall as the triangles shrink, each level halving every edge: the gap
// under a triangle by about 4 times a level (it goes as the square of the edge), the normal's
// tilt by about 2 times (as the edge). The tilt is what the eye sees longest: flat facets in
// the shading, brightest in the highlight; the error over the sphere halves level by level.
// The level-0 mesh (an icosahedron) has no corner at the bottom and floats a little above the
// ground; from level 1 on a corner sits where the sphere touches it.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "chapters/08_antialiasing/image_error.hpp"
#include "chapters/12_triangles/render.hpp"
#include "chapters/12_triangles/scene_bvh.hpp"
#include "chapters/12_triangles/tessellation_plot_lab.hpp"
#include "chapters/12_triangles/triangle_scene.hpp"
#include "common/image/compare.hpp"
#include "common/shapes/mesh_shapes.hpp"
#include "common/shell/progress.hpp"
#include "common/shell/report.hpp"

namespace raystep {

inline constexpr int kTessellationLastLevel = 7;  // 327,680 triangles: see tessellation_scene
inline constexpr float kLabRadius = 150.0f;
// 400 in front of the eye: about 96 pixels of radius at 640x480, a ninth of the image.
inline constexpr float kLabZ = -200.0f;
// An RMSE over the sphere below one sRGB level: the mesh's picture is off by less than the
// 8-bit image's own step, the rounding every render already has.
inline constexpr double kGoodEnoughLevels = 1.0;

// Chapter 04's red sphere's material: a bright highlight shows a facet's tilt best.
inline Material lab_material()
{
    return make_material({0.80f, 0.18f, 0.14f}, 0.9f, 0.6f, 60.0f);
}

inline Sphere lab_sphere()
{
    return resting_on_plane(kGroundY, 0.0f, kLabZ, kLabRadius);
}

inline Scene exact_scene()
{
    Scene scene = ground_and_lights();
    scene.add(lab_sphere(), lab_material());
    return scene;
}

// The icosphere of `level` with the exact sphere's centre and radius: 20 * 4^level triangles,
// each an object of the scene (add_mesh), so level 7's 327,680 are as many objects in the tree.
inline Scene tessellation_scene(int level)
{
    Scene scene = ground_and_lights();
    const Sphere s = lab_sphere();
    add_mesh(scene, icosphere(level, dvec3(s.centre), double(s.radius)), lab_material());
    return scene;
}

// One scene drawn: its image, which pixels show the sphere (the eye's ray hits anything but
// the ground), and the times.
struct LabRender {
    Image image;
    std::vector<bool> on_sphere;
    int triangles = 0;
    double build_ms = 0.0;   // the tree, once per scene
    double render_ms = 0.0;  // the frame, median of `frames` runs
};

// The eye's rays once more, through the same tree, for the object each one hits; not timed.
inline std::vector<bool> sphere_pixels(const SceneBvh& bvh, const Camera& camera,
                                       const DirectionTable& table)
{
    std::vector<bool> mask(static_cast<std::size_t>(camera.width) *
                           static_cast<std::size_t>(camera.height));
    Counters counters;
    TreeCounters tree;
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            const std::optional<Hit> hit =
                bvh.closest_hit({camera.eye, table.at(x, y)}, counters, tree);
            mask[static_cast<std::size_t>(y) * static_cast<std::size_t>(camera.width) +
                 static_cast<std::size_t>(x)] = hit && hit->object != 0;
        }
    return mask;
}

inline LabRender render_lab_scene(const Scene& scene, const Camera& camera,
                                  const DirectionTable& table, int frames)
{
    LabRender out{Image(camera.width, camera.height), {}, count_of<Triangle>(scene)};
    const Stopwatch watch;
    const SceneBvh bvh(scene);
    out.build_ms = watch.elapsed_ms();
    out.render_ms = time_runs(frames, [&] {
                        Counters counters;
                        TreeCounters tree;
                        render_with_bvh(scene, bvh, camera, table, out.image, counters, tree);
                    }).median_ms;
    out.on_sphere = sphere_pixels(bvh, camera, table);
    return out;
}

// How far a mesh's image is from the exact sphere's. The sphere's pixels are those where
// either image shows it: the mesh's outline lies inside the sphere's, but counting both keeps
// the measure fair to any mesh.
struct SphereError {
    std::uint64_t differing = 0;  // pixels with any byte different
    std::uint64_t off = 0;        // pixels with some channel off by more than 1 level
    int largest = 0;              // levels
    ErrorFigures all;             // over the whole image
    ErrorFigures sphere;          // over the sphere's pixels
};

inline SphereError error_against(const LabRender& mesh, const LabRender& exact)
{
    std::vector<bool> either(exact.on_sphere.size());
    for (std::size_t i = 0; i < either.size(); ++i)
        either[i] = exact.on_sphere[i] || mesh.on_sphere[i];
    // image_error's second set of figures is over the pixels of a mask: here, the sphere's.
    const ImageError e = image_error(mesh.image, exact.image, either);
    const PixelDifferences d = compare_pixels(mesh.image, exact.image);
    // image_error gives the share of pixels off by more than a level; times the pixel count,
    // rounded to a whole number, it is that count again (the division is off by far less than
    // half a pixel).
    const auto off =
        static_cast<std::uint64_t>(std::llround(e.all.share_off * double(e.all.pixels)));
    return {d.differing, off, d.largest, e.all, e.edges};
}

struct TessellationRow {
    int level = 0;
    int triangles = 0;
    double build_ms = 0.0;
    double render_ms = 0.0;
    SphereError error;
};

struct TessellationLab {
    LabRender exact;
    std::vector<TessellationRow> rows;  // from the first level asked for to the last
};

// How many scenes the lab draws: the exact sphere, and one per level.
inline int tessellation_scenes(int first, int last)
{
    return last - first + 2;
}

// The exact sphere, then every level from `first` to `last`; one progress unit per scene.
// Each mesh's scene and tree are dropped before the next is made: level 7's take tens of MB.
inline TessellationLab run_tessellation_lab(const Camera& camera, int first, int last, int frames,
                                            Progress& progress)
{
    const DirectionTable table(camera);
    TessellationLab lab{render_lab_scene(exact_scene(), camera, table, frames), {}};
    progress.advance();
    for (int level = first; level <= last; ++level) {
        const LabRender mesh = render_lab_scene(tessellation_scene(level), camera, table, frames);
        lab.rows.push_back(
            {level, mesh.triangles, mesh.build_ms, mesh.render_ms, error_against(mesh, lab.exact)});
        progress.advance();
    }
    return lab;
}

// The verdict: the first level whose RMSE over the sphere is under `threshold` levels; none
// if no level reaches it.
inline const TessellationRow* first_good_level(const TessellationLab& lab,
                                               double threshold = kGoodEnoughLevels)
{
    for (const TessellationRow& r : lab.rows)
        if (r.error.sphere.rmse < threshold) return &r;
    return nullptr;
}

inline void report_tessellation_level(Report& report, const TessellationRow& r)
{
    const std::string key = "tess_L" + std::to_string(r.level) + "_";
    const std::string tag = "level " + std::to_string(r.level) + ": ";
    const SphereError& e = r.error;
    report.count(key + "triangles", tag + "triangles", static_cast<std::uint64_t>(r.triangles));
    report.measured(key + "build_ms", tag + "tree built in", r.build_ms, "ms");
    report.measured(key + "render_ms", tag + "render time", r.render_ms, "ms");
    report.count(key + "differing", tag + "pixels differing", e.differing);
    report.count(key + "off", tag + "pixels off by more than 1 level", e.off);
    report.number(key + "rmse", tag + "RMSE, whole image", e.all.rmse, "levels", 3);
    report.number(key + "sphere_rmse", tag + "RMSE, sphere's pixels", e.sphere.rmse, "levels", 3);
    report.count(key + "max", tag + "largest difference, levels",
                 static_cast<std::uint64_t>(e.largest));
}

inline void report_tessellation(Report& report, const TessellationLab& lab)
{
    report.heading("the tessellation lab: icospheres against the exact sphere (radius " +
                   Report::format(kLabRadius, 4) + "), errors in sRGB levels");
    std::uint64_t exact_pixels = 0;
    for (const bool on : lab.exact.on_sphere) exact_pixels += on ? 1 : 0;
    report.count("tess_exact_pixels", "exact sphere: its pixels", exact_pixels);
    report.measured("tess_exact_build_ms", "exact sphere: tree built in", lab.exact.build_ms, "ms");
    report.measured("tess_exact_render_ms", "exact sphere: render time", lab.exact.render_ms, "ms");
    for (const TessellationRow& r : lab.rows) report_tessellation_level(report, r);
    const TessellationRow* good = first_good_level(lab);
    // The label short enough to keep the report's columns where they are.
    const std::string verdict =
        "verdict: sphere's RMSE under " + Report::format(kGoodEnoughLevels, 3) + " level from";
    if (good == nullptr) {
        report.text("tess_verdict", verdict, "no level");
        return;
    }
    report.text("tess_verdict", verdict,
                "level " + std::to_string(good->level) + ", " +
                    Report::grouped(std::uint64_t(good->triangles)) + " triangles");
    report.json_only("tess_verdict_level", good->level);
    report.measured("tess_verdict_over_exact", "its render time / the exact sphere's",
                    good->render_ms / lab.exact.render_ms, "x");
}

// The numbers the figure draws (tessellation_plot_lab.hpp).
inline TessellationCurve tessellation_curve(const TessellationLab& lab)
{
    TessellationCurve curve{lab.exact.render_ms, kGoodEnoughLevels, {}};
    for (const TessellationRow& r : lab.rows)
        curve.points.push_back(
            {r.level, r.triangles, r.render_ms, r.error.sphere.rmse, r.error.all.rmse});
    return curve;
}

}  // namespace raystep
