// What chapter 09's glass tests set up: a scene of one sphere, a clear glass of a given index,
// and settings that trace to a given depth with no weight cut-off.
#pragma once

#include "chapters/09_refraction/render.hpp"

namespace raystep::glass_setup {

inline Scene one_sphere(const Sphere& s, const Material& m)
{
    Scene scene;
    scene.add(s, m);
    return scene;
}

inline Material glass_of(float index)
{
    Material m;
    m.transparency = 1.0f;
    m.refractive_index = index;
    return m;
}

inline GlassSettings uncut(int max_depth)
{
    GlassSettings g;
    g.trace.max_depth = max_depth;
    g.trace.min_weight = 0.0f;
    return g;
}

}  // namespace raystep::glass_setup
