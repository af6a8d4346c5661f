// A surface's material: its colour and the weights of the Phong terms (common/shading/phong.hpp),
// and how much of a mirror it is (chapter 07). Colours are linear RGB.
#pragma once

#include <string>

#include "common/scene/validate.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

struct Material {
    vec3 colour{1.0f};
    float ambient = 0.1f;
    float diffuse = 0.9f;
    float specular = 0.9f;
    float shininess = 200.0f;
    float reflectivity = 0.0f;  // 0: no mirror at all, 1: a perfect mirror
};

inline void validate(const Material& m, const std::string& name)
{
    require_non_negative(m.colour, name + ": colour");
    require_in_range(m.ambient, 0.0f, 1e6f, name + ": ambient");
    require_in_range(m.diffuse, 0.0f, 1e6f, name + ": diffuse");
    require_in_range(m.specular, 0.0f, 1e6f, name + ": specular");
    require_in_range(m.shininess, 0.0f, 1e6f, name + ": shininess");
    require_in_range(m.reflectivity, 0.0f, 1.0f, name + ": reflectivity");
}

}  // namespace raystep
