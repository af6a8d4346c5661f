// Chapter 07's scenes: the gallery (its image), two facing mirrors (the recursion that only the
// depth limit or the weight cut-off can stop), and the benchmark scene, which chapter 10 renders
// fast and compares with chapter 07's renderer.
#pragma once

#include "common/scene/scene.hpp"

namespace raystep {

// Two chrome spheres side by side, each showing the other; coloured spheres around them, some
// glossy, some matte, one half mirror.
inline void add_gallery_spheres(Scene& scene)
{
    auto resting = [&](float x, float z, float r, const Material& m) {
        scene.add(resting_on_plane(kGroundY, x, z, r), m);
    };
    const Material chrome = make_material({0.90f, 0.90f, 0.92f}, 0.3f, 0.9f, 300.0f, 0.85f);
    resting(-190.0f, 330.0f, 190.0f, chrome);
    resting(205.0f, 250.0f, 150.0f, chrome);
    resting(-5.0f, -50.0f, 68.0f, make_material({0.85f, 0.12f, 0.10f}, 0.9f, 0.6f, 60.0f, 0.0f));
    resting(-340.0f, 80.0f, 75.0f, make_material({0.12f, 0.60f, 0.22f}, 0.9f, 0.4f, 30.0f, 0.0f));
    resting(260.0f, -110.0f, 55.0f, make_material({0.55f, 0.22f, 0.75f}, 0.9f, 0.5f, 50.0f, 0.0f));
    resting(530.0f, 520.0f, 115.0f, make_material({0.10f, 0.30f, 0.85f}, 0.9f, 0.7f, 120.0f, 0.1f));
    resting(-620.0f, 1000.0f, 230.0f, make_material({0.85f, 0.62f, 0.25f}, 0.6f, 0.8f, 80.0f, 0.45f));
    resting(420.0f, 1300.0f, 260.0f, make_material({0.75f, 0.73f, 0.70f}, 0.9f, 0.3f, 20.0f, 0.0f));
}

// A slightly reflective checkered floor, a warm key light and a cool fill light.
inline void add_gallery_floor_and_lights(Scene& scene)
{
    scene.add(make_plane({0.0f, kGroundY, 0.0f}, {0.0f, -1.0f, 0.0f}, "floor"),
              make_material({0.45f, 0.44f, 0.42f}, 0.9f, 0.2f, 20.0f, 0.2f),
              Checker{{0.04f, 0.04f, 0.05f}, 120.0f});
    scene.lights.push_back({{-600.0f, -700.0f, -250.0f}, vec3(0.95f, 0.88f, 0.78f)});
    scene.lights.push_back({{700.0f, -400.0f, 50.0f}, vec3(0.30f, 0.36f, 0.48f)});
}

inline constexpr vec3 kGalleryBackground{0.02f, 0.025f, 0.06f};

// The gallery: its spheres on its floor, under its lights.
inline Scene gallery_scene()
{
    Scene scene;
    scene.background = kGalleryBackground;
    add_gallery_spheres(scene);
    add_gallery_floor_and_lights(scene);
    return scene;
}

// Two parallel mirror planes at x = -w and x = +w, facing each other, with the given
// reflectivity, and a light between them: a ray across bounces forever unless stopped.
inline Scene facing_mirrors_scene(float reflectivity, float w = 400.0f)
{
    Scene scene;
    scene.background = vec3(0.0f);
    const Material mirror = make_material({0.8f, 0.8f, 0.8f}, 0.9f, 0.0f, 1.0f, reflectivity);
    scene.add(make_plane({-w, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, "left mirror"), mirror);
    scene.add(make_plane({w, 0.0f, 0.0f}, {-1.0f, 0.0f, 0.0f}, "right mirror"), mirror);
    scene.lights.push_back({{0.0f, 0.0f, 0.0f}, vec3(1.0f)});
    return scene;
}

// The benchmark scene: five spheres on a huge ground sphere (four resting on it, one
// floating), two lights, reflections to depth 4, the seed's camera at 640x480. Every value here
// is part of the benchmark's definition: change none of them.
inline constexpr int kBenchMaxDepth = 4;  // reflection rays up to depth 4

inline Scene bench_scene()
{
    Scene scene;
    scene.background = vec3(0.10f, 0.14f, 0.28f);
    // The Phong weights of every object; only the colour and the reflectivity vary.
    auto material = [](vec3 colour, float reflectivity) {
        return make_material(colour, 0.9f, 0.6f, 32.0f, reflectivity);
    };
    const Sphere ground{{0.0f, 5150.0f, 300.0f}, 5000.0f};
    scene.add(ground, material({0.55f, 0.55f, 0.50f}, 0.3f));
    auto resting = [&](double x, double z, double r, vec3 colour, float reflectivity) {
        scene.add(resting_on_sphere(ground, x, z, r), material(colour, reflectivity));
    };
    resting(0.0, 100.0, 150.0, {0.9f, 0.2f, 0.2f}, 0.5f);
    resting(-330.0, 0.0, 100.0, {0.2f, 0.8f, 0.3f}, 0.3f);
    resting(320.0, -50.0, 110.0, {0.2f, 0.3f, 0.9f}, 0.4f);
    resting(-120.0, -250.0, 50.0, {0.9f, 0.8f, 0.2f}, 0.0f);
    scene.add(Sphere{{120.0f, -250.0f, 450.0f}, 180.0f}, material({0.9f, 0.9f, 0.9f}, 0.5f));
    scene.lights.push_back({{-500.0f, -600.0f, -300.0f}, vec3(0.8f)});
    scene.lights.push_back({{400.0f, -500.0f, 100.0f}, vec3(0.5f, 0.5f, 0.45f)});
    return scene;
}

}  // namespace raystep
