// A scene written out as POV-Ray 3.7's scene description language (SDL), for an outside check
// of our pictures: POV-Ray draws the same spheres, planes, checkers, Phong highlights, hard
// shadows, mirrors and glass with code that shares nothing with ours. What a chapter draws of a
// scene (flat colours, Phong, shadows, mirrors, glass) is part of what is written, so POV-Ray
// draws the chapter's picture, not a richer one. docs/povray.md lists what the translation
// keeps, what POV-Ray does differently by design, and how far the two pictures agree.
// Conventions: our y points down the screen and POV-Ray's up, so every y is negated (which
// also turns our right-handed frame into POV-Ray's left-handed one); colours are linear light
// on both sides (assumed_gamma 1.0), encoded to sRGB when the PNG is written.
// The pieces of the file; povray.cpp puts them together as povray_scene (scene_files.hpp).
// Introduced in chapter 04, through the scene-file library.
#pragma once

#include <charconv>
#include <cmath>
#include <initializer_list>
#include <string>
#include <string_view>
#include <variant>

#include "common/camera/camera.hpp"
#include "common/maths/vec.hpp"
#include "common/scene/scene.hpp"
#include "common/scene/scene_files.hpp"
#include "common/shapes/plane.hpp"
#include "common/shapes/sphere.hpp"

namespace raystep {

// The pieces one after the other. (Built by appending: g++ 12 warns falsely, GCC bug 105651,
// on "text" + std::string, and -Werror builds would fail.)
inline std::string joined(std::initializer_list<std::string_view> pieces)
{
    std::string text;
    for (const std::string_view piece : pieces) text += piece;
    return text;
}

// A float as the shortest decimal that reads back as the same float.
inline std::string pov_number(float value)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

// A point or direction in POV-Ray's frame: y negated.
inline std::string pov_point(const vec3& p)
{
    return joined({"<", pov_number(p.x), ", ", pov_number(0.0f - p.y), ", ", pov_number(p.z), ">"});  // 0 - y: no -0
}

// A colour (no y to negate). In flat mode the chapter writes colours as display values, not
// through the sRGB curve, so they are given to POV-Ray as sRGB values (`srgb`), which it
// decodes to linear light and encodes back when it writes the PNG.
inline std::string pov_colour(const vec3& c, PovLighting lighting, float transmit = 0.0f)
{
    const std::string rgb = joined({pov_number(c.r), ", ", pov_number(c.g), ", ", pov_number(c.b)});
    const std::string_view kind = lighting == PovLighting::flat ? "srgb" : "rgb";
    if (transmit == 0.0f) return joined({kind, " <", rgb, ">"});
    return joined({kind, "t <", rgb, ", ", pov_number(transmit), ">"});
}

//! region pov_camera
// The seed's camera. POV-Ray's ray through pixel (x, y) is direction + ((x + 0.5) / W - 0.5)
// right + (0.5 - (y + 0.5) / H) up: through the pixel's centre. Ours goes through
// (x - W/2, y - H/2, focal) with W/2 and H/2 whole numbers, a corner; this direction moves
// POV-Ray's rays onto ours (half a pixel left and up at an even size), in POV-Ray's frame.
inline vec3 pov_direction(const Camera& camera)
{
    const float w = static_cast<float>(camera.width), h = static_cast<float>(camera.height);
    return {w / 2.0f - 0.5f - static_cast<float>(camera.width / 2),
            static_cast<float>(camera.height / 2) - h / 2.0f + 0.5f, camera.focal()};
}

inline std::string pov_camera(const Camera& camera)
{
    const vec3 d = pov_direction(camera);
    return joined({"camera {\n  perspective\n  location ", pov_point(camera.eye), "\n  direction <", pov_number(d.x),
                   ", ", pov_number(d.y), ", ", pov_number(d.z), ">\n  right <", std::to_string(camera.width),
                   ", 0, 0>\n  up <0, ", std::to_string(camera.height), ", 0>\n}\n"});
}
//! endregion

//! region pov_finish
// Our weights in POV-Ray's finish. A mirror of reflectivity k sends (1 - k) of its local
// light and k of the reflected ray's; POV-Ray adds its reflection to the whole local light, so
// the local weights are scaled by (1 - k) here. Glass of transparency tau sends (1 - tau) of
// that and tau of Fresnel's mix: POV-Ray scales ambient and diffuse by (1 - transmit) itself
// but not its Phong highlight, which is scaled here; the reflection runs from (1 - tau) k
// head on to (1 - tau) k + tau at grazing, by Fresnel's exact formula (`fresnel on`), and
// conserve_energy takes the reflected share out of the transmitted one.
inline std::string pov_finish(const Material& m, const PovSettings& s, bool glass)
{
    if (s.lighting == PovLighting::flat) return "finish { ambient 1 diffuse 0 }";
    const float k = s.reflections ? m.reflectivity : 0.0f;
    const float tau = glass ? m.transparency : 0.0f;
    std::string f = joined({"finish { ambient ", pov_number(m.ambient * (1.0f - k)), " diffuse ",
                            pov_number(m.diffuse * (1.0f - k)), " phong ",
                            pov_number(m.specular * (1.0f - k) * (1.0f - tau)), " phong_size ", pov_number(m.shininess)});
    if (glass)
        f += joined({" reflection { ", pov_number((1.0f - tau) * k), ", ", pov_number((1.0f - tau) * k + tau),
                     " fresnel on } conserve_energy"});
    else if (k > 0.0f)
        f += joined({" reflection { ", pov_number(k), " }"});
    return f + " }";
}
//! endregion

//! region pov_interior
// What is inside glass: its index, and Beer-Lambert absorption as POV-Ray's exponential fade
// (fade_power 1001 or more), under which light keeps exp(-(1 - fade_color) d / fade_distance)
// over a length d: fade_color = 1 - absorption * fade_distance, with the distance short enough
// to keep every channel of it in [0, 1].
inline std::string pov_interior(const Material& m)
{
    std::string i = joined({"interior { ior ", pov_number(m.refractive_index)});
    const float most = std::max({m.absorption.r, m.absorption.g, m.absorption.b});
    if (most > 0.0f) {
        const float distance = most > 1.0f ? 1.0f / most : 1.0f;
        i += joined({" fade_power 1001 fade_distance ", pov_number(distance), " fade_color rgb <",
                     pov_number(1.0f - m.absorption.r * distance), ", ", pov_number(1.0f - m.absorption.g * distance),
                     ", ", pov_number(1.0f - m.absorption.b * distance), ">"});
    }
    return i + " }";
}
//! endregion

// A POV-Ray matrix: the images of the x, y and z axes, then the translation (our frame).
struct PovMatrix {
    vec3 x, y, z, t;
};

inline std::string pov_matrix(const PovMatrix& m)
{
    auto row = [](const vec3& v) {
        return joined({pov_number(v.x), ", ", pov_number(0.0f - v.y), ", ", pov_number(v.z)});
    };
    return joined({"matrix <", row(m.x), ", ", row(m.y), ", ", row(m.z), ", ", row(m.t), ">"});
}

//! region pov_checker
// POV-Ray's checker alternates unit cubes: the second colour where floor(x) + floor(y) + floor(z)
// is odd, the rule of our checker_colour in two dimensions. The matrix lays those cubes on
// the plane's own axes (plane_axes, the ones surface_coordinates measures along), one square
// `size` wide, with the plane through the middle of a layer of cubes so that the third floor
// is the same all over it.
inline PovMatrix checker_frame(const Plane& plane, const Checker& checker)
{
    vec3 u, v;
    plane_axes(plane.normal, u, v);
    const float s = checker.size;
    return {s * u, s * v, s * plane.normal, plane.point - 0.5f * s * plane.normal};
}

inline std::string pov_checker(const Plane& plane, const Checker& checker, const std::string& first,
                               const std::string& second)
{
    return joined({"checker ", first, " ", second, " ", pov_matrix(checker_frame(plane, checker))});
}

// A triangle's squares are those of its plane (common/shapes/triangle.hpp).
inline std::string pov_checker(const Triangle& triangle, const Checker& checker, const std::string& first,
                               const std::string& second)
{
    return pov_checker(plane_of(triangle), checker, first, second);
}

// On a sphere our squares are measured in arcs: radius x longitude (atan2(x, -z)) and radius x
// latitude (toward -y, which is POV-Ray's +y). POV-Ray's checker has no such layout, so the
// same parity is written as a function of the point relative to the centre.
inline std::string pov_checker(const Sphere& sphere, const Checker& checker, const std::string& first,
                               const std::string& second)
{
    const std::string r_over_s = pov_number(sphere.radius / checker.size);
    return joined({"function { mod(abs(floor(", r_over_s, " * atan2(x, -z)) + floor(", r_over_s,
                   " * asin(max(-1, min(1, y / sqrt(x * x + y * y + z * z)))))), 2) } color_map { [0.5 ", first,
                   "] [0.5 ", second, "] } translate ", pov_point(sphere.centre)});
}
//! endregion

// The pigment of object o: its colour, or its checker; glass lets `transmit` of the light through.
inline std::string pov_pigment(const Object& o, PovLighting lighting, float transmit)
{
    const std::string first = pov_colour(o.material.colour, lighting, transmit);
    if (!has_pattern(o.checker)) return joined({"pigment { ", first, " }"});
    const std::string second = pov_colour(o.checker.other_colour, lighting, transmit);
    const auto checker = [&](const auto& shape) { return pov_checker(shape, o.checker, first, second); };
    return joined({"pigment { ", std::visit(checker, o.shape), " }"});
}

inline std::string pov_shape(const Sphere& s)
{
    return joined({"sphere { ", pov_point(s.centre), ", ", pov_number(s.radius)});
}

inline std::string pov_shape(const Triangle& t)
{
    return joined({"triangle { ", pov_point(t.a), ", ", pov_point(t.b), ", ", pov_point(t.c)});
}

// POV-Ray's plane is every point p with dot(p, normal) = offset.
inline std::string pov_shape(const Plane& p)
{
    return joined({"plane { ", pov_point(p.normal), ", ", pov_number(glm::dot(p.normal, p.point))});
}

inline std::string pov_object(const Scene& scene, int index, const PovSettings& s)
{
    const Object& o = scene.objects[static_cast<std::size_t>(index)];
    const bool is_glass = s.glass && s.lighting != PovLighting::flat && o.material.transparency > 0.0f;
    const float transmit = is_glass ? o.material.transparency : 0.0f;
    const auto shape = [](const auto& sh) { return pov_shape(sh); };
    std::string text = joined({"// ", object_name(scene, index), "\n", std::visit(shape, o.shape), "\n  texture {\n    ",
                               pov_pigment(o, s.lighting, transmit), "\n    ", pov_finish(o.material, s, is_glass),
                               "\n  }\n"});
    if (is_glass) text += joined({"  ", pov_interior(o.material), "\n"});
    // Chapter 05's lights reach every surface they face: no object casts a shadow. (A
    // `shadowless` light would do that too, but POV-Ray gives such a light no highlight.)
    if (s.lighting == PovLighting::unshadowed) text += "  no_shadow\n";
    return text + "}\n";
}

inline std::string pov_light(const PointLight& l, PovLighting lighting)
{
    return joined({"light_source { ", pov_point(l.position), ", ", pov_colour(l.intensity, lighting), " }\n"});
}

// How to render the file, and POV-Ray's settings: one ray a pixel, as we trace them; the depth
// as a trace level, which counts the primary ray too; the weight cut-off.
inline std::string pov_preamble(const Camera& camera, const PovSettings& s)
{
    const int trace_level = 1 + (s.reflections || s.glass ? s.max_depth : 0);
    return joined({"// ", s.title, "\n// Written by raystep for POV-Ray 3.7. Draw it as raystep does, one ray a pixel:\n",
                   "//   povray +ISCENE.pov +OIMAGE.png +W", std::to_string(camera.width), " +H",
                   std::to_string(camera.height), " -A\n",
                   "// raystep's y points down the screen, POV-Ray's up: every y here is negated.\n",
                   "#version 3.7;\nglobal_settings {\n  assumed_gamma 1.0\n  ambient_light rgb <1, 1, 1>\n",
                   "  max_trace_level ", std::to_string(trace_level), "\n  adc_bailout ", pov_number(s.min_weight),
                   "\n}\n"});
}

}  // namespace raystep
