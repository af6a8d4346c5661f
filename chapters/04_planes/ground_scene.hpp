// Chapter 04's scene, which chapters 05 and 06 draw too: five spheres resting on (or floating
// above) a checkered ground plane, lit by two point lights above and to the sides. No material
// reflects, so chapter 07's renderer traces no reflection ray here.
#pragma once

#include "common/scene/scene.hpp"

namespace raystep {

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

}  // namespace raystep
