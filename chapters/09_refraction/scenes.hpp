// Chapter 09's scenes: chapter 07's gallery with three glass spheres in front (a solid one, a
// hollow one and a coloured one), and, to show the same code on a scene without glass,
// chapter 07's gallery itself.
#pragma once

#include "chapters/07_reflections/scenes.hpp"

namespace raystep {

// Clear glass: nearly all of its light is Fresnel's mix of the reflected and the transmitted
// ray; the rest, a faint white surface with a sharp highlight, shows where the lights are.
inline Material glass(float index, vec3 absorption = vec3(0.0f))
{
    Material m = make_material({1.0f, 1.0f, 1.0f}, 0.2f, 0.9f, 300.0f, 0.0f);
    m.transparency = 0.95f;
    m.refractive_index = index;
    m.absorption = absorption;
    return m;
}

// The air inside a hollow sphere: all transmission, and the index of air.
inline Material air_inside()
{
    Material m = make_material({0.0f, 0.0f, 0.0f}, 0.0f, 0.0f, 1.0f, 0.0f);
    m.ambient = 0.0f;
    m.transparency = 1.0f;
    m.refractive_index = 1.0f;
    return m;
}

//! region glass_gallery
inline Scene glass_gallery_scene()
{
    Scene scene;
    scene.background = kGalleryBackground;
    add_gallery_spheres(scene);
    const Sphere solid = resting_on_plane(kGroundY, -235.0f, -180.0f, 72.0f);
    scene.add(solid, glass(1.5f));
    // A glass shell 8 units thick: two concentric spheres, the inner one of air.
    const Sphere shell = resting_on_plane(kGroundY, 120.0f, -220.0f, 62.0f);
    scene.add(shell, glass(1.5f));
    scene.add(Sphere{shell.centre, shell.radius - 8.0f}, air_inside());
    // Green glass: it absorbs red and blue over the length a ray travels inside.
    scene.add(resting_on_plane(kGroundY, -70.0f, -300.0f, 40.0f),
              glass(1.5f, {0.030f, 0.004f, 0.022f}));
    add_gallery_floor_and_lights(scene);
    return scene;
}
//! endregion

}  // namespace raystep
