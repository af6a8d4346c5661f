// Where a sphere resting on a big ground sphere has its centre: the scenes that stand spheres
// on a planet-sized ground (common/scene/bench_scene.hpp, chapter 08's random scenes) place them so.
#pragma once

#include <cmath>

#include "common/shapes/sphere.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

// The top of the ground above (x, z), y pointing down, and the centre of a sphere of radius r
// resting there: r above that point. Computed in double and rounded once, so a scene built
// with it is the same on every compiler.
inline vec3 resting_centre(const Sphere& ground, double x, double z, double r)
{
    const double R = ground.radius, cx = ground.center.x, cy = ground.center.y, cz = ground.center.z;
    const double top = cy - std::sqrt(R * R - (x - cx) * (x - cx) - (z - cz) * (z - cz));
    return {static_cast<float>(x), static_cast<float>(top - r), static_cast<float>(z)};
}

}  // namespace raystep
