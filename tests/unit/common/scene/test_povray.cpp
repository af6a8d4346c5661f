// The POV-Ray export (common/scene/povray.hpp): the numbers it writes read back as ours, its
// camera's rays are ours, its checker is ours square for square, and its weights are our mix.
// The pictures themselves are compared by the povray.* tests (tests/tools/povray_compare.cpp).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "chapters/04_planes/ground_scene.hpp"
#include "chapters/09_refraction/scenes.hpp"
#include "common/maths/random.hpp"
#include "common/scene/povray.hpp"

using namespace raystep;

namespace {

int occurrences(const std::string& text, const std::string& what)
{
    int n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

}  // namespace

TEST_CASE("a number is written as the shortest decimal that reads back as the same float")
{
    Random random(7);
    for (int i = 0; i < 1000; ++i) {
        const float v = static_cast<float>(random.log_uniform(1e-6, 1e6)) * (i % 2 ? -1.0f : 1.0f);
        CHECK(std::strtof(pov_number(v).c_str(), nullptr) == v);
    }
    CHECK(pov_number(0.85f) == "0.85");
    CHECK(pov_number(255.0f) == "255");
}

TEST_CASE("a point has its y negated, and a zero y is written 0, not -0")
{
    CHECK(pov_point({1.5f, 200.0f, -3.0f}) == "<1.5, -200, -3>");
    CHECK(pov_point({0.0f, 0.0f, -600.0f}) == "<0, 0, -600>");
}

TEST_CASE("POV-Ray's ray through every pixel's centre, from the exported camera, is ours through its corner")
{
    for (const auto& [w, h] : {std::pair{640, 480}, std::pair{641, 481}, std::pair{1, 1}, std::pair{997, 13}}) {
        const Camera camera{.width = w, .height = h};
        const vec3 d = pov_direction(camera);
        for (const auto& [x, y] : {std::pair{0, 0}, std::pair{w - 1, h - 1}, std::pair{w / 3, h / 2}}) {
            // POV-Ray's perspective camera (tracepixel.cpp): right = <W,0,0>, up = <0,H,0>.
            const double pov_x = d.x + ((x + 0.5) / w - 0.5) * w;
            const double pov_y = d.y + (0.5 - (y + 0.5) / h) * h;
            const vec3 ours = camera.through_pixel(x, y);
            CHECK(pov_x == doctest::Approx(ours.x).epsilon(1e-12));
            CHECK(pov_y == doctest::Approx(-ours.y).epsilon(1e-12));  // POV-Ray's y is ours negated
            CHECK(d.z == ours.z);
        }
    }
}

TEST_CASE("the exported checker's cubes are our squares: POV-Ray's parity is checker_colour's at every point")
{
    Random random(11);
    for (const vec3 normal : {vec3(0, -1, 0), vec3(1, 0, 0), vec3(0.3f, -0.8f, 0.5f), vec3(0, 0, 1)}) {
        const Plane plane = make_plane({12.0f, 200.0f, -40.0f}, normal);
        const Checker checker{{0.1f, 0.1f, 0.1f}, 120.0f};
        const PovMatrix m = checker_frame(plane, checker);
        vec3 u, v;
        plane_axes(plane.normal, u, v);
        int odd = 0;
        for (int i = 0; i < 2000; ++i) {
            const vec3 p = plane.point + static_cast<float>(random.uniform(-3000, 3000)) * u +
                           static_cast<float>(random.uniform(-3000, 3000)) * v;
            // The point in the pattern's space: the matrix's axes are at right angles.
            const dvec3 local = dvec3(p) - dvec3(m.t);
            auto along = [&](const vec3& axis) { return glm::dot(local, dvec3(axis)) / glm::dot(dvec3(axis), dvec3(axis)); };
            const double parity = std::floor(along(m.x) + 1e-10) + std::floor(along(m.y) + 1e-10) +
                                  std::floor(along(m.z) + 1e-10);  // POV-Ray's checker_pattern
            const bool pov_second = std::fmod(std::abs(parity), 2.0) == 1.0;
            const glm::vec2 uv = surface_coordinates(plane, p);
            const double a = uv.x / checker.size, b = uv.y / checker.size;
            if (std::abs(a - std::round(a)) < 1e-4 || std::abs(b - std::round(b)) < 1e-4) continue;  // on a border
            const bool ours_second = checker_colour(checker, vec3(1.0f), uv) == checker.other_colour;
            CHECK(pov_second == ours_second);
            odd += ours_second;
        }
        CHECK(odd > 800);  // both colours were tried
        CHECK(odd < 1200);
    }
}

TEST_CASE("a mirror's local weights are scaled by 1 - k, so that POV-Ray's local + k reflected is our mix")
{
    const Material chrome = make_material({0.9f, 0.9f, 0.92f}, 0.3f, 0.9f, 300.0f, 0.85f);
    const PovSettings traced{"", PovLighting::shadowed, true, false, 4, 0.001f};
    const std::string f = pov_finish(chrome, traced, false);
    const float local = 1.0f - 0.85f;
    CHECK(f.find("ambient " + pov_number(0.1f * local)) != std::string::npos);
    CHECK(f.find("diffuse " + pov_number(0.3f * local)) != std::string::npos);
    CHECK(f.find("phong " + pov_number(0.9f * local * (1.0f - 0.0f))) != std::string::npos);
    CHECK(f.find("reflection { 0.85 }") != std::string::npos);
    // Chapter 06 draws no mirrors: the same material is exported with its weights as they are.
    const std::string unmirrored = pov_finish(chrome, {"", PovLighting::shadowed}, false);
    CHECK(unmirrored.find("ambient 0.1 diffuse 0.3 phong 0.9") != std::string::npos);
    CHECK(unmirrored.find("reflection") == std::string::npos);
}

TEST_CASE("glass's reflection runs from (1-tau) k to (1-tau) k + tau by Fresnel, its highlight scaled by 1 - tau")
{
    Material m = glass(1.5f);
    m.reflectivity = 0.2f;
    const PovSettings s{"", PovLighting::shadowed, true, true, 16, 0.001f};
    const std::string f = pov_finish(m, s, true);
    const float clear = 1.0f - 0.95f;  // 1 - tau
    std::string reflection = "reflection { ";
    reflection += pov_number(clear * 0.2f) + ", " + pov_number(clear * 0.2f + 0.95f) + " fresnel on } conserve_energy";
    CHECK(f.find(reflection) != std::string::npos);
    CHECK(f.find("phong " + pov_number(0.9f * (1.0f - 0.2f) * clear)) != std::string::npos);
    CHECK(f.find("ambient " + pov_number(0.1f * 0.8f)) != std::string::npos);  // POV-Ray applies 1 - tau itself
}

TEST_CASE("absorption becomes POV-Ray's exponential fade: exp(-(1 - fade_color) d / fade_distance) = exp(-absorption d)")
{
    for (const vec3 absorption : {vec3(0.030f, 0.004f, 0.022f), vec3(4.0f, 2.0f, 0.0f)}) {
        Material m = glass(1.5f, absorption);
        const std::string i = pov_interior(m);
        const std::size_t at = i.find("fade_distance ");
        REQUIRE(at != std::string::npos);
        const double distance = std::strtod(i.c_str() + at + 14, nullptr);
        const std::size_t c = i.find("fade_color rgb <");
        REQUIRE(c != std::string::npos);
        char* end = nullptr;
        const double r = std::strtod(i.c_str() + c + 16, &end);
        const double g = std::strtod(end + 1, &end);
        const double b = std::strtod(end + 1, &end);
        for (int k = 0; k < 3; ++k) {
            const double colour = k == 0 ? r : k == 1 ? g : b;
            CHECK(colour >= 0.0);
            CHECK(colour <= 1.0);
            CHECK((1.0 - colour) / distance == doctest::Approx(absorption[k]).epsilon(1e-6));
        }
    }
    CHECK(pov_interior(glass(1.5f)) == "interior { ior 1.5 }");  // clear glass: no fade
}

TEST_CASE("the file holds every object and light, and what the chapter draws decides the rest")
{
    const Scene scene = ground_scene();
    const Camera camera;
    const std::string flat = povray_scene(scene, camera, {"flat", PovLighting::flat});
    CHECK(occurrences(flat, "\nsphere {") == count_of<Sphere>(scene));
    CHECK(occurrences(flat, "\nplane {") == count_of<Plane>(scene));
    CHECK(occurrences(flat, "light_source") == 0);  // chapter 04: no lights, its colours as sRGB values
    CHECK(occurrences(flat, "srgb <") > 0);
    CHECK(occurrences(flat, "max_trace_level 1\n") == 1);
    const std::string phong = povray_scene(scene, camera, {"phong", PovLighting::unshadowed});
    CHECK(occurrences(phong, "light_source") == static_cast<int>(scene.lights.size()));
    CHECK(occurrences(phong, "no_shadow") == static_cast<int>(scene.objects.size()));
    const std::string shadows = povray_scene(scene, camera, {"shadows", PovLighting::shadowed});
    CHECK(occurrences(shadows, "no_shadow") == 0);
    CHECK(occurrences(shadows, "srgb") == 0);
    const std::string glass_scene = povray_scene(glass_gallery_scene(), camera,
                                                 {"glass", PovLighting::shadowed, true, true, 16, 0.001f});
    CHECK(occurrences(glass_scene, "max_trace_level 17\n") == 1);  // the primary ray is level 1
    CHECK(occurrences(glass_scene, "interior {") == 4);
    CHECK(glass_scene.rfind("// glass\n", 0) == 0);
}
