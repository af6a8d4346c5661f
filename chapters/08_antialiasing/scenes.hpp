// Chapter 08's scenes: chapter 07's gallery (through the one adapter to chapter 07), and
// "specks", where adaptive sampling fails: features thinner than a pixel, which one ray a
// pixel mostly misses, so the first pass sees nothing there to refine.
#pragma once

#include <string>

#include "chapters/07_reflections/scenes.hpp"
#include "chapters/08_antialiasing/radiance.hpp"

namespace raystep {

//! region specks
// A grid of 55 small white spheres in front of a dark wall, each about half a pixel across at
// 320x240 (radius 2.2 at 1,200 from the eye, where a pixel there spans 9.4).
inline Scene specks_scene()
{
    Scene scene;
    scene.background = vec3(0.02f, 0.025f, 0.06f);
    const Material white = make_material({0.95f, 0.95f, 0.90f}, 0.9f, 0.3f, 20.0f, 0.0f);
    for (int row = 0; row < 5; ++row)
        for (int column = 0; column < 11; ++column)
            scene.add(Sphere{{-600.0f + 120.0f * static_cast<float>(column),
                               -400.0f + 200.0f * static_cast<float>(row), 600.0f}, 2.2f}, white);
    scene.add(make_plane({0.0f, 0.0f, 700.0f}, {0.0f, 0.0f, -1.0f}, "wall"),
                    make_material({0.05f, 0.05f, 0.07f}, 0.9f, 0.0f, 1.0f, 0.0f));
    scene.lights.push_back({{-300.0f, -500.0f, -400.0f}, vec3(1.0f)});
    return scene;
}
//! endregion

inline Scene scene_named(const std::string& name)
{
    return name == "specks" ? specks_scene() : gallery_scene();
}

}  // namespace raystep
