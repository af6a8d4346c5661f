// Chapter 08's one link to the renderer of chapter 07: the colour seen along one ray, in
// linear light, with chapter 07's reflections, shadows and shading. Everything this chapter
// does (where in a pixel to send rays, how many, how to filter the floor's checker) happens
// around these two functions, so a change inside chapter 07 changes only this file.
#pragma once

#include <optional>

#include "chapters/07_reflections/reflections.hpp"
#include "chapters/07_reflections/scenes.hpp"

namespace raystep {

//! region radiance
// The linear colour seen along a camera ray (chapter 07's trace, from depth 0).
inline vec3 radiance(const Scene& scene, const TraceSettings& settings, const Ray& ray,
                     Counters& tally)
{
    ++tally.primary_rays;
    return trace(scene, ray, 0, 1.0f, settings, tally);
}
//! endregion

// The first surface a camera ray meets, or nothing (the ray sees the background).
inline std::optional<Hit> first_hit(const Scene& scene, const Ray& ray, Counters& tally)
{
    return closest_hit(ray, scene, tally);
}

// The same colour as radiance() for a ray whose first hit is known, with the surface colour
// there given by the caller (a filtered checker, chapters/08_antialiasing/checker_filter.hpp)
// instead of the scene's point sample. The rest is chapter 07's shade at depth 0: its light,
// and its reflected ray traced by chapter 07 itself.
inline vec3 radiance_with_colour(const Scene& scene, const TraceSettings& settings,
                                 const Ray& ray, const Hit& hit, const vec3& colour,
                                 Counters& tally)
{
    ++tally.primary_rays;
    ++tally.per_depth[0];
    Surface s = surface_at(scene, ray, hit);
    s.material.colour = colour;
    return shade(scene, ray, s, 0, 1.0f, settings, tally);
}


}  // namespace raystep
