// A scene: a list of objects, each a shape (a sphere, a plane or a triangle) with its material
// and its texture; the point lights; and the colour of rays that miss everything. And the first
// question every chapter asks of it: what does a ray hit first (chapter 02's loop, over every
// kind of shape)? Chapters 02 to 11 draw scenes of this shape, each using what it has learned so
// far (02 and 04 only the colours, 05 the lights, 07 reflectivity, 09 transparency); chapter 12
// adds triangles, and meshes made of them.
//
// A shape is one file (common/shapes/sphere.hpp, plane.hpp, triangle.hpp) that gives the same
// few functions: shape_name, validate, intersect, outward_normal, enters, surface_point and
// surface_coordinates. `Shape` below lists the kinds; a new kind of shape is its file and one
// more entry in that list, and every loop here and in common/shading/surface.hpp takes it.
// The materials come first.
// Introduced in chapter 02.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common/maths/checks.hpp"
#include "common/maths/vec.hpp"
#include "common/scene/counters.hpp"
#include "common/shapes/plane.hpp"
#include "common/shapes/sphere.hpp"
#include "common/shapes/triangle.hpp"

namespace raystep {

// What a surface is made of: its colour and the weights of the Phong terms
// (common/shading/phong.hpp), how much of a mirror it is (chapter 07), and how much of it is
// clear glass (chapter 09); and its texture, a checker of two colours laid out in the surface's
// own coordinates, which gives the eye a sense of depth and of where a plane is. Colours are
// linear RGB.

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

//! region object
using Shape = std::variant<Sphere, Plane, Triangle>;

struct Object {
    Shape shape;
    Material material;
    Checker checker;  // its texture; size 0: the material's colour everywhere
};

// A point light: all its light leaves one point, with an RGB intensity (linear).
struct PointLight {
    vec3 position;
    vec3 intensity{1.0f};
};

inline void validate(const PointLight& light, const std::string& name)
{
    require_finite(light.position, name + ": position");
    require_non_negative(light.intensity, name + ": intensity");
}

struct Scene {
    std::vector<Object> objects;  // Hit::object is a position in this list
    std::vector<PointLight> lights;
    vec3 background{0.0f};

    void add(const Shape& shape, const Material& m, const Checker& checker = {})
    {
        objects.push_back({shape, m, checker});
    }
};
//! endregion

// How many of the scene's objects are of kind S (a Sphere, a Plane).
template <typename S>
int count_of(const Scene& scene)
{
    int n = 0;
    for (const Object& o : scene.objects) n += std::holds_alternative<S>(o.shape) ? 1 : 0;
    return n;
}

// Where a sphere standing on the ground goes. y points down, so a sphere of radius r rests on
// a surface when its centre is r above (at lower y than) the surface's top. Every scene here
// has its ground at y = 200, below the eye.
inline constexpr float kGroundY = 200.0f;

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

// The scene's shapes of kind S, in the order of its objects.
template <typename S>
std::vector<S> shapes_of(const Scene& scene)
{
    std::vector<S> out;
    for (const Object& o : scene.objects)
        if (const S* shape = std::get_if<S>(&o.shape)) out.push_back(*shape);
    return out;
}

// An object's name in messages and reports: its kind and its place among objects of that kind
// ("sphere 2", "plane 0").
inline std::string object_name(const Scene& scene, int object)
{
    const Shape& shape = scene.objects[static_cast<std::size_t>(object)].shape;
    int same_kind = 0;
    for (int i = 0; i < object; ++i)
        same_kind += scene.objects[static_cast<std::size_t>(i)].shape.index() == shape.index() ? 1 : 0;
    return std::visit([](const auto& s) { return std::string(shape_name(s)); }, shape) + " " +
           std::to_string(same_kind);
}

// Every value checked before anything is drawn: one bad number is one line on stderr. An
// object is named by its kind and its place among objects of that kind ("sphere 2").
inline void validate(const Scene& scene)
{
    std::vector<int> seen(std::variant_size_v<Shape>, 0);
    for (const Object& o : scene.objects) {
        std::visit([&](const auto& shape) {
            const std::string name =
                std::string(shape_name(shape)) + " " + std::to_string(seen[o.shape.index()]++);
            validate(shape, name);
            validate(o.material, name);
            validate(o.checker, name);
        }, o.shape);
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        validate(scene.lights[i], "light " + std::to_string(i));
    require_non_negative(scene.background, "background");
}

// The colour of object o at the point p of its surface (`shape` is o's own): the material's,
// or the checker's square there, in the shape's surface coordinates.
template <typename S>
vec3 colour_at(const Object& o, const S& shape, const vec3& p)
{
    if (!has_pattern(o.checker)) return o.material.colour;
    return checker_colour(o.checker, o.material.colour, surface_coordinates(shape, p));
}

inline vec3 colour_at(const Object& o, const vec3& p)
{
    return std::visit([&](const auto& shape) { return colour_at(o, shape, p); }, o.shape);
}

// The hit record: where along the ray the closest surface is, and which object it belongs to.
struct Hit {
    float t;     // ray parameter of the hit: the point is ray.at(t)
    int object;  // its position in Scene::objects
};

//! region closest_hit
// Every object is tested, the nearest hit beyond tmin wins; spheres by chapter 03's robust
// test after the cheap look (common/shapes/sphere.hpp), planes by chapter 04's.
inline std::optional<Hit> closest_hit(const Ray& ray, const Scene& scene, Counters& counters,
                                      float tmin = 0.0f)
{
    // The best hit so far as two plain numbers (object -1: none), made an optional once at the
    // end, and each test's answer as a plain t (infinity: no hit): GCC keeps an optional's flag
    // in memory, and each read of it after a write stalls the loop (docs/07-reflections.md).
    float closest_t = INFINITY;  // every hit is finite (first_root_after, intersect_plane)
    int closest = -1;
    const float a = glm::dot(ray.direction, ray.direction);  // the same for every sphere
    const int objects = static_cast<int>(scene.objects.size());
    for (int i = 0; i < objects; ++i) {
        const float t = std::visit(
            [&](const auto& shape) { return intersect(shape, ray, a, tmin).value_or(INFINITY); },
            scene.objects[static_cast<std::size_t>(i)].shape);
        if (t < closest_t) {
            closest_t = t;
            closest = i;
        }
    }
    counters.intersection_tests += static_cast<std::uint64_t>(objects);
    if (closest < 0) return std::nullopt;
    ++counters.hits;
    return Hit{closest_t, closest};
}
//! endregion

}  // namespace raystep
