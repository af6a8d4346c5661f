// A sphere: every point at distance `radius` from `center`.
#pragma once

#include "common/maths/vec.hpp"

namespace raystep {

struct Sphere {
    vec3 center;
    float radius;
};

}  // namespace raystep
