// A sphere: every point at distance `radius` from `centre`.
// Introduced in chapter 02.
#pragma once

#include "common/maths/vec.hpp"

namespace raystep {

struct Sphere {
    vec3 centre;
    float radius;
};

}  // namespace raystep
