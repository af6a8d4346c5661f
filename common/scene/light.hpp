// A point light: all its light leaves one point, with an RGB intensity (linear).
#pragma once

#include <string>

#include "common/scene/validate.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

struct PointLight {
    vec3 position;
    vec3 intensity{1.0f};
};

inline void validate(const PointLight& light, const std::string& name)
{
    require_finite(light.position, name + ": position");
    require_non_negative(light.intensity, name + ": intensity");
}

}  // namespace raystep
