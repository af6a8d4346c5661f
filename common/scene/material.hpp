// What a surface is made of: its colour and the weights of the Phong terms
// (common/shading/phong.hpp), how much of a mirror it is (chapter 07), and how much of it is
// clear glass (chapter 09); and its texture, a checker of two colours laid out in the surface's
// own coordinates, which gives the eye a sense of depth and of where a plane is. Colours are
// linear RGB.
// Introduced in chapter 02.
#pragma once

#include <cmath>
#include <string>

#include "common/maths/checks.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

struct Material {
    vec3 colour{1.0f};
    float ambient = 0.1f;
    float diffuse = 0.9f;
    float specular = 0.9f;
    float shininess = 200.0f;
    float reflectivity = 0.0f;  // 0: no mirror at all, 1: a perfect mirror
    // Chapter 09. The defaults are no glass at all: nothing changes for an opaque material.
    float transparency = 0.0f;      // 0: opaque, 1: all of its light is Fresnel's mix of the
                                    // reflected and the transmitted ray
    float refractive_index = 1.0f;  // of what is inside: 1 air, about 1.5 glass
    vec3 absorption{0.0f};          // per unit length inside, per channel (Beer-Lambert)
};

// A material from its colour and weights, with the ambient weight every scene here uses.
inline Material make_material(vec3 colour, float diffuse, float specular, float shininess,
                              float reflectivity = 0.0f)
{
    Material m;
    m.colour = colour;
    m.ambient = 0.1f;
    m.diffuse = diffuse;
    m.specular = specular;
    m.shininess = shininess;
    m.reflectivity = reflectivity;
    return m;
}

// A material that is only a colour (chapter 02's spheres, chapter 04's flat pictures).
inline Material flat_colour(vec3 colour)
{
    Material m;
    m.colour = colour;
    return m;
}

inline void validate(const Material& m, const std::string& name)
{
    require_non_negative(m.colour, name + ": colour");
    require_in_range(m.ambient, 0.0f, 1e6f, name + ": ambient");
    require_in_range(m.diffuse, 0.0f, 1e6f, name + ": diffuse");
    require_in_range(m.specular, 0.0f, 1e6f, name + ": specular");
    require_in_range(m.shininess, 0.0f, 1e6f, name + ": shininess");
    require_in_range(m.reflectivity, 0.0f, 1.0f, name + ": reflectivity");
    require_in_range(m.transparency, 0.0f, 1.0f, name + ": transparency");
    require_in_range(m.refractive_index, 1.0f, 100.0f, name + ": refractive index");
    require_non_negative(m.absorption, name + ": absorption");
}

// A checker: squares of side `size` in the surface's coordinates (common/shapes/plane.hpp,
// sphere.hpp), alternating the material's colour and `other_colour`.
struct Checker {
    vec3 other_colour;    // the second colour (the first is the material's)
    float size = 0.0f;    // side of a square; 0: no pattern, the surface is plain
};

inline bool has_pattern(const Checker& checker) { return checker.size > 0.0f; }

inline void validate(const Checker& checker, const std::string& name)
{
    require_non_negative(checker.other_colour, name + ": checker colour");
    if (!(checker.size >= 0.0f) || !std::isfinite(checker.size))
        throw SceneError(name + ": checker size must be finite and not negative, got " +
                         describe(checker.size));
}

//! region checker
// The colour at surface coordinates uv: which square uv falls in, counted along both axes.
inline vec3 checker_colour(const Checker& checker, const vec3& colour, const glm::vec2& uv)
{
    if (!has_pattern(checker)) return colour;
    const float a = std::floor(uv.x / checker.size);
    const float b = std::floor(uv.y / checker.size);
    const bool odd = std::fmod(a + b, 2.0f) != 0.0f;  // fmod keeps the sign: -1 is odd too
    return odd ? checker.other_colour : colour;
}
//! endregion

}  // namespace raystep
