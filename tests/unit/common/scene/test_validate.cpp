// Scene validation (common/maths/checks.hpp, common/scene/scene.hpp): every bad value is a
// SceneError that names the object and the field, before any rendering.
#include <doctest/doctest.h>

#include <limits>
#include <string>

#include "common/scene/scene.hpp"
#include "common/shapes/plane.hpp"
#include "common/maths/checks.hpp"

using namespace raystep;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// The message validation gives, or "" when it accepts the object.
template <typename Object>
std::string message_for(const Object& object, const std::string& name)
{
    try {
        validate(object, name);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("a sound sphere, material and light pass validation")
{
    CHECK(message_for(Sphere{{0, 0, 0}, 1.0f}, "sphere 1") == "");
    CHECK(message_for(Material{}, "sphere 1") == "");
    CHECK(message_for(PointLight{{0, -100, 0}, vec3(1)}, "light 1") == "");
    Material mirror;
    mirror.reflectivity = 1.0f;  // the upper end is allowed
    mirror.colour = vec3(0);     // and so is black
    CHECK(message_for(mirror, "mirror") == "");
}

TEST_CASE("a sphere with a NaN or infinite centre is rejected, naming it")
{
    //! region sphere_centre
    CHECK(message_for(Sphere{{kNaN, 0, 0}, 1.0f}, "sphere 3") ==
          "sphere 3: centre must be finite, got (nan, 0, 0)");
    CHECK(message_for(Sphere{{0, kInf, 0}, 1.0f}, "sphere 3") ==
          "sphere 3: centre must be finite, got (0, inf, 0)");
    CHECK(message_for(Sphere{{0, 0, -kInf}, 1.0f}, "big one") ==
          "big one: centre must be finite, got (0, 0, -inf)");
    //! endregion
}

TEST_CASE("a sphere's radius must be positive and finite")
{
    //! region sphere_radius
    CHECK(message_for(Sphere{{0, 0, 0}, 0.0f}, "sphere 2") ==
          "sphere 2: radius must be a positive finite number, got 0");
    CHECK(message_for(Sphere{{0, 0, 0}, -5.0f}, "sphere 2") ==
          "sphere 2: radius must be a positive finite number, got -5");
    CHECK(message_for(Sphere{{0, 0, 0}, kNaN}, "sphere 2") ==
          "sphere 2: radius must be a positive finite number, got nan");
    CHECK(message_for(Sphere{{0, 0, 0}, kInf}, "sphere 2") ==
          "sphere 2: radius must be a positive finite number, got inf");
    CHECK(message_for(Sphere{{0, 0, 0}, -0.0f}, "sphere 2") != "");
    //! endregion
}

TEST_CASE("a material's colour must be finite and not negative")
{
    //! region material_colour
    Material m;
    m.colour = vec3(0.5f, -0.1f, 0.5f);
    CHECK(message_for(m, "red ball") == "red ball: colour must not be negative, got (0.5, -0.1, 0.5)");
    m.colour = vec3(kNaN, 0.5f, 0.5f);
    CHECK(message_for(m, "red ball") == "red ball: colour must be finite, got (nan, 0.5, 0.5)");
    m.colour = vec3(0.5f, 0.5f, kInf);
    CHECK(message_for(m, "red ball") == "red ball: colour must be finite, got (0.5, 0.5, inf)");
    //! endregion
}

TEST_CASE("reflectivity must lie in [0, 1]; the Phong weights must not be negative or NaN")
{
    //! region material_weights
    Material m;
    m.reflectivity = 1.5f;
    CHECK(message_for(m, "mirror") == "mirror: reflectivity must be in [0, 1], got 1.5");
    m.reflectivity = -0.25f;
    CHECK(message_for(m, "mirror") == "mirror: reflectivity must be in [0, 1], got -0.25");
    m.reflectivity = kNaN;
    CHECK(message_for(m, "mirror") == "mirror: reflectivity must be in [0, 1], got nan");
    m = Material{};
    m.diffuse = -1.0f;
    CHECK(message_for(m, "floor") == "floor: diffuse must be in [0, 1e+06], got -1");
    m = Material{};
    m.shininess = kNaN;
    CHECK(message_for(m, "floor") == "floor: shininess must be in [0, 1e+06], got nan");
    m = Material{};
    m.ambient = kInf;
    CHECK(message_for(m, "floor") == "floor: ambient must be in [0, 1e+06], got inf");
    //! endregion
}

TEST_CASE("a light needs a finite position and a finite, non-negative intensity")
{
    //! region light
    CHECK(message_for(PointLight{{kNaN, 0, 0}, vec3(1)}, "light 2") ==
          "light 2: position must be finite, got (nan, 0, 0)");
    CHECK(message_for(PointLight{{0, 0, 0}, vec3(1, -1, 1)}, "light 2") ==
          "light 2: intensity must not be negative, got (1, -1, 1)");
    CHECK(message_for(PointLight{{0, 0, 0}, vec3(1, kInf, 1)}, "light 2") ==
          "light 2: intensity must be finite, got (1, inf, 1)");
    //! endregion
}

TEST_CASE("a plane needs a normal with a direction: not zero, not NaN or infinite, not too long")
{
    //! region plane_normal
    CHECK(message_for(Plane{{0, 200, 0}, {0, 0, 0}}, "plane 0") ==
          "plane 0: normal must have a non-zero finite length, got (0, 0, 0)");
    CHECK(message_for(Plane{{0, 200, 0}, {0, kNaN, 0}}, "plane 0") ==
          "plane 0: normal must be finite, got (0, nan, 0)");
    CHECK(message_for(Plane{{0, 200, 0}, {kInf, -1, 0}}, "plane 0") ==
          "plane 0: normal must be finite, got (inf, -1, 0)");
    // Finite, but its squared length is not: 1e40 overflows a float, 1e-46 underflows to 0.
    CHECK(message_for(Plane{{0, 200, 0}, {1e20f, 0, 0}}, "plane 0") ==
          "plane 0: normal must have a non-zero finite length, got (1e+20, 0, 0)");
    CHECK(message_for(Plane{{0, 200, 0}, {0, 1e-23f, 0}}, "plane 0") ==
          "plane 0: normal must have a non-zero finite length, got (0, 1e-23, 0)");
    CHECK(message_for(Plane{{0, kNaN, 0}, {0, -1, 0}}, "plane 0") ==
          "plane 0: point must be finite, got (0, nan, 0)");
    //! endregion
    CHECK(message_for(Plane{{0, 200, 0}, {0, -1e-20f, 0}}, "plane 0") == "");  // tiny, but a direction
}
