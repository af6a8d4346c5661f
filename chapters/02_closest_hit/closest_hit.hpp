// Chapter 02: fire a ray through every pixel, test it against every sphere, keep the closest
// hit, and colour the pixel with that sphere's flat colour (or the background).
// docs/02-closest-hit.md walks through this file.
#pragma once

#include <optional>
#include <variant>

#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/scene/counters.hpp"
#include "common/scene/scene.hpp"
#include "common/shapes/sphere.hpp"

namespace raystep {

// Five spheres that overlap in depth, so the picture is only right if the nearest hit wins,
// and a sixth behind the eye, which must not be drawn. Each is a colour and nothing more: the
// scene's objects (common/scene/scene.hpp) have a material, and this chapter reads only its
// colour.
//! region scene
inline Scene chapter02_scene()
{
    Scene scene;
    scene.background = vec3(0.10f, 0.14f, 0.28f);
    auto add = [&](vec3 centre, float radius, vec3 colour) {
        scene.add(Sphere{centre, radius}, flat_colour(colour));
    };
    add({-300.0f, 70.0f, 260.0f}, 400.0f, {0.90f, 0.25f, 0.20f});   // red, middle left
    add({300.0f, -80.0f, 420.0f}, 520.0f, {0.20f, 0.55f, 0.90f});   // blue, large, behind
    add({70.0f, 200.0f, 60.0f}, 210.0f, {0.95f, 0.80f, 0.20f});     // yellow, in front of both
    add({590.0f, 340.0f, 180.0f}, 190.0f, {0.25f, 0.75f, 0.35f});   // green, lower right
    add({-760.0f, -470.0f, 600.0f}, 360.0f, {0.65f, 0.35f, 0.80f}); // violet, far upper left
    add({0.0f, 0.0f, -900.0f}, 150.0f, {1.0f, 1.0f, 1.0f});         // behind the eye: unseen
    return scene;
}
//! endregion

// The seed's loop: every sphere is tested, the nearest hit so far is kept. This chapter's
// scenes hold spheres only (validate_spheres_only says so before anything is drawn).
//! region closest_hit
inline std::optional<Hit> closest_sphere_hit(const Ray& ray, const Scene& scene, Counters& counters)
{
    std::optional<Hit> closest;
    for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
        ++counters.intersection_tests;
        const Sphere& s = std::get<Sphere>(scene.objects[static_cast<std::size_t>(i)].shape);
        const std::optional<float> t =
            intersect_geometric(ray.origin, ray.direction, s.centre, s.radius);
        if (t && (!closest || *t < closest->t)) closest = Hit{*t, i};
    }
    return closest;
}
//! endregion

// Chapter 02 knows one shape: a scene with anything else is refused, in one line.
inline void validate_spheres_only(const Scene& scene)
{
    validate(scene);
    if (count_of<Sphere>(scene) != static_cast<int>(scene.objects.size()))
        throw SceneError("chapter 02 draws spheres only");
}

//! region render
inline void render(const Scene& scene, const Camera& camera, const DirectionTable& table,
                   Image& image, Counters& counters)
{
    for (int y = 0; y < camera.height; ++y) {
        for (int x = 0; x < camera.width; ++x) {
            const Ray ray{camera.eye, table.at(x, y)};
            ++counters.primary_rays;
            const std::optional<Hit> hit = closest_sphere_hit(ray, scene, counters);
            if (hit) ++counters.hits;
            image.set(x, y, hit ? scene.objects[static_cast<std::size_t>(hit->object)].material.colour
                                : scene.background);
        }
    }
}
//! endregion

}  // namespace raystep
