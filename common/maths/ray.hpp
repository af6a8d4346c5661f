// A ray: an origin and a direction; the point at parameter t is origin + t * direction.
#pragma once

#include "common/maths/vec.hpp"

namespace raystep {

struct Ray {
    vec3 origin;
    vec3 direction;  // unit length for camera rays; the intersections accept any length

    vec3 at(float t) const { return origin + t * direction; }
};

}  // namespace raystep
