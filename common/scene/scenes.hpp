// The scenes several chapters share: chapter 04's ground scene (five spheres on a checkered
// plane, which chapters 04 to 06 draw), chapter 07's benchmark scene (which chapter 10 renders
// fast and compares with chapter 07), and where a sphere resting on the ground goes. y points
// down: the ground at y = 200 is below the eye, and "up" is -y.
// Introduced in chapter 04.
#pragma once

#include <cmath>

#include "common/scene/scene.hpp"

namespace raystep {

// On the ground plane y = ground_y.
inline Sphere resting_on_plane(float ground_y, float x, float z, float r)
{
    return {{x, ground_y - r, z}, r};
}

// On a ground sphere, above (x, z): the top of the ground there, computed in double and the
// centre rounded to float once.
inline Sphere resting_on_sphere(const Sphere& ground, double x, double z, double r)
{
    const double R = ground.radius, cx = ground.centre.x, cy = ground.centre.y, cz = ground.centre.z;
    const double top = cy - std::sqrt(R * R - (x - cx) * (x - cx) - (z - cz) * (z - cz));
    return {{float(x), float(top - r), float(z)}, float(r)};
}

// The ground scene: five spheres resting on (or floating above) a checkered ground plane, lit
// by two point lights above and to the sides. No material reflects, so chapter 07's renderer
// traces no reflection ray here.
inline constexpr float kGroundY = 200.0f;

//! region ground_scene
inline Scene ground_scene()
{
    Scene scene;
    scene.background = vec3(0.03f, 0.05f, 0.12f);  // linear: about (0.19, 0.25, 0.38) in sRGB
    auto resting = [&](float x, float z, float r, vec3 colour, float specular, float shininess) {
        scene.add(resting_on_plane(kGroundY, x, z, r),
                         make_material(colour, 0.9f, specular, shininess));
    };
    resting(-210.0f, 170.0f, 165.0f, {0.80f, 0.18f, 0.14f}, 0.6f, 60.0f);   // red, large
    resting(200.0f, -10.0f, 105.0f, {0.20f, 0.65f, 0.25f}, 0.5f, 40.0f);    // green
    resting(470.0f, 430.0f, 140.0f, {0.18f, 0.35f, 0.85f}, 0.7f, 120.0f);   // blue, far right
    resting(-20.0f, -190.0f, 55.0f, {0.95f, 0.75f, 0.15f}, 0.4f, 20.0f);    // yellow, small, near
    scene.add(Sphere{{-560.0f, -170.0f, 640.0f}, 150.0f},                   // violet, floating
                     make_material({0.55f, 0.30f, 0.75f}, 0.9f, 0.5f, 30.0f));
    scene.add(make_plane({0.0f, kGroundY, 0.0f}, {0.0f, -1.0f, 0.0f}, "ground"),
                    make_material({0.48f, 0.46f, 0.42f}, 0.9f, 0.15f, 10.0f),
                    Checker{{0.05f, 0.05f, 0.065f}, 120.0f});
    scene.lights.push_back({{-450.0f, -550.0f, -150.0f}, vec3(0.85f)});
    scene.lights.push_back({{600.0f, -350.0f, 50.0f}, vec3(0.45f, 0.42f, 0.38f)});
    return scene;
}
//! endregion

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
