// What povray_compare compares: each case is a scene, the chapter that draws it, what that chapter
// draws of it (common/scene/scene_files.hpp's PovSettings, which its --export-pov writes too), and
// a bound on the difference in each region. Three more cases change a scene and draw it here with
// the chapter's renderer: chapter 09's glass gallery with one of POV-Ray's by-design differences
// taken out (they show which difference each loose bound is for, docs/povray.md), and the ground
// scene with a checkered sphere, which no built-in scene has.
#pragma once

#include <array>
#include <functional>
#include <string>

#include "chapters/04_planes/ground_scene.hpp"
#include "chapters/06_shadows/shadows.hpp"
#include "chapters/07_reflections/reflections.hpp"
#include "chapters/07_reflections/scenes.hpp"
#include "chapters/09_refraction/render.hpp"
#include "chapters/09_refraction/scenes.hpp"
#include "common/scene/scene_files.hpp"
#include "common/shell/errors.hpp"
#include "povray_regions.hpp"

namespace raystep::regions {

struct Bound {
    double rmse;   // in sRGB levels
    double share;  // of the pixels off by more than 3 levels
};

//! region bounds
// Away from edges, on opaque surfaces, both renderers compute the same formulas, ours in float
// and POV-Ray's in double: the two values differ by a few roundings, far less than a level, so
// a pixel moves by a level where its value lies on a step between two (by two, rarely, where
// glass dims a shadow), never by more than 3: the RMSE stays under 0.1.
constexpr Bound kSame{0.2, 0.0};
// At an edge one renderer's ray can land on the other side of the border, and the pixel takes
// the other colour; near the horizon, where a checker square is smaller than a pixel, that
// happens to a share of the pixels (under 2 % of them at 640x480, RMSE up to 14). A picture
// moved by one pixel puts about 20 % of them over 3 levels (RMSE 24 to 33), the shadows left
// out a quarter to a third, a checker out of phase most of them.
constexpr Bound kEdges{20.0, 0.05};
// Clear glass: under total internal reflection POV-Ray sends the whole ray back, we send tau
// of it; and its conserve_energy takes the whole reflected share out of the transmitted light,
// where ours takes Fresnel's share only. Both are a few percent of a bright reflection, a few
// levels at the rims.
constexpr Bound kClearGlass{1.5, 0.03};
// Glass around a bubble of air: leaving the bubble, POV-Ray's Fresnel term uses the ratio of
// the bubble's index to itself (1: no reflection), where ours uses air's to glass's.
constexpr Bound kShellGlass{6.0, 0.4};
// Absorbing glass: POV-Ray dims only the light that leaves the glass, by the length of its last
// stretch inside; ours dims everything a ray brings back from inside, reflections included.
// POV-Ray's green sphere is brighter by a few levels all over.
constexpr Bound kAbsorbingGlass{6.0, 0.95};
//! endregion

// The bound of glass object i: absorbing, around another transparent object, or clear.
inline Bound glass_bound(const Scene& scene, int i)
{
    const Object& o = scene.objects[static_cast<std::size_t>(i)];
    if (o.material.absorption != vec3(0.0f)) return kAbsorbingGlass;
    const Sphere* outer = std::get_if<Sphere>(&o.shape);
    for (const Object& other : scene.objects) {
        const Sphere* inner = std::get_if<Sphere>(&other.shape);
        if (&other != &o && outer && inner && other.material.transparency > 0.0f &&
            glm::length(inner->centre - outer->centre) + inner->radius < outer->radius)
            return kShellGlass;
    }
    return kClearGlass;
}

using Draw = std::function<void(const Scene&, const Camera&, Image&)>;

struct Case {
    std::string name, what;
    std::string program;  // the chapter that draws it, run with --export-pov; empty: `draw`, here
    Scene scene;
    PovSettings drawn;
    Draw draw{};
};

inline PovSettings glass_drawing(const Scene& scene)
{
    return {"povray_compare: chapter 09's glass gallery, changed", PovLighting::shadowed, true, true, kMaxDepthLimit,
            min_weight_for(scene)};
}

// Chapter 09's renderer, and chapter 06's.
inline void draw_glass(const Scene& scene, const Camera& camera, Image& image)
{
    render_glass(scene, camera, DirectionTable(camera), glass_settings_for(scene, kMaxDepthLimit), 2, image, [] {});
}

inline void draw_shadowed(const Scene& scene, const Camera& camera, Image& image)
{
    Counters counters;
    render_shadowed(scene, camera, DirectionTable(camera), image, counters);
}

inline Case make_case(const std::string& name)
{
    if (name == "ground-flat")
        return {name, "chapter 04's ground scene in flat colours", "04_planes", ground_scene(), {"", PovLighting::flat}};
    if (name == "ground-phong")
        return {name, "chapter 04's ground scene, Phong without shadows", "05_shading", ground_scene(),
                {"", PovLighting::unshadowed}};
    if (name == "ground")
        return {name, "chapter 04's ground scene with shadows", "06_shadows", ground_scene(), {"", PovLighting::shadowed}};
    if (name == "ground-checkered") {  // the big red sphere in squares of 40
        Scene scene = ground_scene();
        scene.objects[0].checker = Checker{{0.95f, 0.9f, 0.8f}, 40.0f};
        return {name, "chapter 04's ground scene, the red sphere checkered", "", scene,
                {"povray_compare: the ground scene, a checkered sphere", PovLighting::shadowed}, draw_shadowed};
    }
    if (name == "gallery") {
        const Scene scene = gallery_scene();
        return {name, "chapter 07's gallery", "07_reflections", scene,
                {"", PovLighting::shadowed, true, false, 4, min_weight_for(scene)}};
    }
    Scene scene = glass_gallery_scene();
    if (name == "glass") return {name, "chapter 09's glass gallery", "09_refraction", scene, glass_drawing(scene)};
    if (name == "glass-clear") {  // the green glass absorbs nothing
        for (Object& o : scene.objects) o.material.absorption = vec3(0.0f);
        return {name, "chapter 09's glass gallery, the green glass clear", "", scene, glass_drawing(scene), draw_glass};
    }
    if (name == "glass-solid") {  // no bubble of air in the hollow sphere
        std::erase_if(scene.objects, [](const Object& o) {
            return o.material.transparency == 1.0f && o.material.refractive_index == kAirIndex;
        });
        return {name, "chapter 09's glass gallery, the hollow sphere solid", "", scene, glass_drawing(scene), draw_glass};
    }
    throw UsageError("unknown case '" + printable(name) +
                     "' (ground-flat, ground-phong, ground, ground-checkered, gallery, glass, glass-clear, glass-solid)");
}

}  // namespace raystep::regions
