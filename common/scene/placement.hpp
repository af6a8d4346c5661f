// Introduced in chapter 04: where a sphere resting on the ground goes. y points down, so a
// sphere of radius r rests on a surface when its centre is r above (at lower y than) the
// surface's top at that (x, z).
#pragma once

#include <cmath>

#include "common/shapes/sphere.hpp"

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

}  // namespace raystep
