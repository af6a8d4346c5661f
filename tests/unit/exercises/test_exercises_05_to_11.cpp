// The exercises of pages 05 to 11: each worked out with the chapters' own code, and the
// answer the page states checked against it.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "chapters/05_shading/shading.hpp"
#include "chapters/06_shadows/shadows.hpp"
#include "chapters/07_reflections/reflections.hpp"
#include "chapters/07_reflections/scenes.hpp"
#include "chapters/09_refraction/scenes.hpp"
#include "chapters/09_refraction/snell.hpp"
#include "chapters/11_live/look_camera.hpp"
#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "chapters/04_planes/ground_scene.hpp"
#include "common/shading/phong.hpp"
#include "tests/unit/exercises/exercise_page.hpp"

using namespace raystep;
using namespace raystep::exercises;

TEST_CASE("exercise 05.1: a light behind the camera darkens no pixel and keeps the sky")
{
    const Camera camera;
    const DirectionTable table(camera);
    const Scene scene = ground_scene();
    Scene lit = scene;
    lit.lights.push_back({{0.0f, -300.0f, -1200.0f}, vec3(0.4f)});
    Image before(camera.width, camera.height), after(camera.width, camera.height);
    Counters counters;
    render_shaded(scene, camera, table, before, counters);
    render_shaded(lit, camera, table, after, counters);
    int brighter = 0;
    bool darker = false;
    for (std::size_t i = 0; i < before.bytes().size(); ++i) {
        darker = darker || after.bytes()[i] < before.bytes()[i];
        brighter += after.bytes()[i] > before.bytes()[i];
    }
    CHECK(!darker);
    CHECK(brighter > 100000);
    const std::uint8_t* sky = after.pixel(320, 0);
    const std::uint8_t* sky_before = before.pixel(320, 0);
    CHECK(std::equal(sky, sky + 3, sky_before));
    CHECK(states("docs/05-shading.md", 1, "no pixel get darker"));
}

TEST_CASE("exercise 05.2: a light 60 degrees off the normal gives 0.55, no highlight")
{
    const Material m = make_material(vec3(1.0f), 0.9f, 0.9f, 200.0f);
    REQUIRE(m.ambient == doctest::Approx(0.1f));
    const std::vector<PointLight> lights{{{0.0f, 8.66f, -5.0f}, vec3(1.0f)}};
    const vec3 c = phong(m, lights, vec3(0.0f), vec3(0.0f, 0.0f, -1.0f), vec3(0.0f, 0.0f, -1.0f));
    CHECK(c.r == doctest::Approx(0.55f).epsilon(1e-4));
    CHECK(states("docs/05-shading.md", 2, "0.55"));
}

TEST_CASE("exercise 05.3: sRGB writes 0.214 to 0.218 as byte 128, and 0.216 as it is is byte 55")
{
    CHECK(to_byte(encode_srgb(0.2135f)) == 127);
    CHECK(to_byte(encode_srgb(0.2145f)) == 128);
    CHECK(to_byte(encode_srgb(0.2175f)) == 128);
    CHECK(to_byte(encode_srgb(0.2185f)) == 129);
    CHECK(to_byte(0.216f) == 55);
    CHECK(states("docs/05-shading.md", 3, "from 0.214 to 0.218"));
    CHECK(states("docs/05-shading.md", 3, "byte 55"));
}

namespace {

// Chapter 06's light loop with the usual fix: every shadow ray from 10^-3 along the normal.
vec3 direct_light_epsilon(const Scene& scene, const Surface& s, Counters& counters)
{
    vec3 light = ambient_term(s.material);
    const vec3 origin = s.point + 1e-3f * s.normal;
    for (const PointLight& l : scene.lights) {
        ShadowRay shadow;
        if (!shadow_ray_toward(s, origin, l, shadow)) continue;
        if (occluded(shadow.ray, shadow.distance, scene, counters)) continue;
        light += diffuse_and_specular(s.material, l.intensity, shadow.ray.direction, s.normal, s.to_eye);
    }
    return light;
}

// Chapter 06's frame, with its offset or with the fixed epsilon.
Image shadowed(const Scene& scene, const Camera& camera, bool epsilon)
{
    const DirectionTable table(camera);
    Image image(camera.width, camera.height);
    Counters counters;
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            const Ray ray{camera.eye, table.at(x, y)};
            const std::optional<Hit> hit = closest_hit(ray, scene, counters);
            vec3 colour = scene.background;
            if (hit) {
                const Surface s = surface_at(scene, ray, *hit);
                colour = epsilon ? direct_light_epsilon(scene, s, counters) : direct_light(scene, s, counters);
            }
            image.set(x, y, encode_srgb(colour));
        }
    return image;
}

// The scene with every length multiplied by k.
Scene scaled(Scene scene, float k)
{
    for (Object& o : scene.objects) {
        if (Sphere* s = std::get_if<Sphere>(&o.shape)) {
            s->centre *= k;
            s->radius *= k;
        }
        if (Plane* p = std::get_if<Plane>(&o.shape)) p->point *= k;
        o.checker.size *= k;
    }
    for (PointLight& l : scene.lights) l.position *= k;
    return scene;
}

// How many pixels of a and b differ by more than one level in some channel.
int pixels_apart(const Image& a, const Image& b)
{
    int n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            bool apart = false;
            for (int c = 0; c < 3; ++c) apart = apart || std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c])) > 1;
            n += apart;
        }
    return n;
}

}  // namespace

TEST_CASE("exercise 06.1 and 06.2: a fixed epsilon suits this scene, and fails it scaled by 1024")
{
    const Scene scene = ground_scene();
    const Camera camera;
    const Image offset = shadowed(scene, camera, false);
    const int here = pixels_apart(offset, shadowed(scene, camera, true));
    const Scene big = scaled(scene, 1024.0f);
    const Camera far{.eye = 1024.0f * camera.eye};
    const int big_offset = pixels_apart(offset, shadowed(big, far, false));
    const int big_epsilon = pixels_apart(offset, shadowed(big, far, true));
    CHECK(here == 1);
    CHECK(big_offset == 0);  // a power of two scales every rounding with the scene
    CHECK(big_epsilon == 6390);
    // The speckles are on the spheres: on the ground, the point moved back onto the plane is
    // exactly on it, and 10^-3 is less than a float step there, so the origin stays on it.
    const Image acne = shadowed(big, far, true), clean = shadowed(big, far, false);
    const DirectionTable table(far);
    int differing = 0, on_spheres = 0;
    Counters counters;
    for (int y = 0; y < far.height; ++y)
        for (int x = 0; x < far.width; ++x) {
            if (std::equal(acne.pixel(x, y), acne.pixel(x, y) + 3, clean.pixel(x, y))) continue;
            ++differing;
            const std::optional<Hit> hit = closest_hit({far.eye, table.at(x, y)}, big, counters);
            on_spheres += hit && std::holds_alternative<Sphere>(big.objects[static_cast<std::size_t>(hit->object)].shape);
        }
    CHECK(differing > 0);
    CHECK(on_spheres == differing);
    CHECK(states("docs/06-shadows.md", 1, "one pixel in 307,200"));
    CHECK(states("docs/06-shadows.md", 2, "exactly the same image"));
    CHECK(states("docs/06-shadows.md", 2, with_commas(static_cast<unsigned long long>(big_epsilon)) + " pixels"));
}

TEST_CASE("exercise 06.3: the test for a light behind the surface saves 21,149 shadow rays")
{
    const Scene scene = ground_scene();
    const Camera camera;
    const DirectionTable table(camera);
    Image image(camera.width, camera.height);
    Counters unlit, shadows;
    render_shaded(scene, camera, table, image, unlit);
    render_shadowed(scene, camera, table, image, shadows);
    REQUIRE(scene.lights.size() == 2);
    const std::uint64_t saved = 2 * unlit.hits - shadows.shadow_rays;
    CHECK(saved == 21149);
    CHECK(states("docs/06-shadows.md", 3, with_commas(unlit.hits)));
    CHECK(states("docs/06-shadows.md", 3, with_commas(shadows.shadow_rays)));
    CHECK(states("docs/06-shadows.md", 3, "= " + with_commas(saved)));
}

TEST_CASE("exercise 07.2: inside a chrome sphere every depth traces every ray, in the dark")
{
    const Scene scene = gallery_scene();
    const Camera camera{.eye = {-190.0f, 10.0f, 330.0f}};
    REQUIRE(glm::length(std::get<Sphere>(scene.objects[0].shape).centre - camera.eye) == 0.0f);
    const DirectionTable table(camera);
    Image image(camera.width, camera.height);
    Counters counters;
    render_frame(scene, camera, table, trace_settings_for(scene, 4), image, counters);
    for (int d = 0; d <= 4; ++d) CHECK(counters.per_depth[static_cast<std::size_t>(d)] == 307200);
    CHECK(counters.shadow_rays > 0);
    CHECK(counters.hits == 5 * 307200 + counters.shadow_rays);  // every shadow ray blocked
    const auto [darkest, brightest] = std::minmax_element(image.bytes().begin(), image.bytes().end());
    CHECK(int(*brightest) - int(*darkest) <= 2);  // flat: the same light in every direction
    CHECK(states("docs/07-reflections.md", 2, "every byte " + std::to_string(*darkest) + " or " + std::to_string(*brightest)));
    CHECK(states("docs/07-reflections.md", 2, "307,200 rays"));
    CHECK(states("docs/07-reflections.md", 2, "`0.85⁴` ≈ 0.52"));
    CHECK(std::pow(scene.objects[0].material.reflectivity, 4.0f) == doctest::Approx(0.52f).epsilon(0.01));
}

TEST_CASE("exercise 07.3: between half mirrors the weight stops every path after 12 bounces")
{
    const Scene scene = facing_mirrors_scene(0.5f);
    const Camera camera{.width = 160, .height = 120};
    const DirectionTable table(camera);
    Image image(camera.width, camera.height);
    Counters counters;
    const TraceSettings settings = trace_settings_for(scene, kMaxDepthLimit);
    render_frame(scene, camera, table, settings, image, counters);
    for (int d = 1; d <= 12; ++d) CHECK(counters.per_depth[static_cast<std::size_t>(d)] == 19080);
    for (int d = 13; d <= 16; ++d) CHECK(counters.per_depth[static_cast<std::size_t>(d)] == 0);
    CHECK(fixed(settings.min_weight * 1e4, 1) == "1.9");
    CHECK(states("docs/07-reflections.md", 3, "depths 1 to 12 trace 19,080 rays each"));
    CHECK(states("docs/07-reflections.md", 3, "1.9·10⁻⁴"));
}

TEST_CASE("exercise 09.1: from water into air the critical angle is 48.8 degrees")
{
    const double critical = std::asin(1.0 / 1.33) * 180.0 / 3.14159265358979323846;
    CHECK(fixed(critical, 1) == "48.8");
    const auto cos_of = [](double degrees) { return float(std::cos(degrees * 3.14159265358979323846 / 180.0)); };
    CHECK(fresnel_exact(1.33f, 1.0f, cos_of(critical - 0.05)) < 1.0f);
    CHECK(fresnel_exact(1.33f, 1.0f, cos_of(critical + 0.05)) == 1.0f);
    CHECK(states("docs/09-refraction.md", 1, "≈ 48.8°"));
}

TEST_CASE("exercise 09.3: light meeting the shell at more than 60.6 degrees is mirrored by its inner surface")
{
    const Scene scene = glass_gallery_scene();
    // The shell: the two concentric spheres of the gallery's glass (the outer of glass, the
    // inner of air).
    float outer = 0.0f, inner = 0.0f;
    const std::vector<Sphere> spheres = shapes_of<Sphere>(scene);
    for (std::size_t i = 0; i + 1 < spheres.size(); ++i)
        if (spheres[i].centre == spheres[i + 1].centre) {
            outer = spheres[i].radius;
            inner = spheres[i + 1].radius;
        }
    CHECK(outer == 62.0f);
    CHECK(inner == 54.0f);
    const double limit = std::asin(double(inner) / outer) * 180.0 / 3.14159265358979323846;
    CHECK(fixed(limit, 1) == "60.6");
    // A ray meeting the outer surface at (0, 0, -R) at angle a from the normal, refracted in:
    // is it past the critical angle where it meets the inner surface?
    const auto mirrored_inside = [&](double degrees) {
        const float a = float(degrees * 3.14159265358979323846 / 180.0);
        const vec3 p{0.0f, 0.0f, -outer}, n{0.0f, 0.0f, -1.0f};
        const vec3 d{std::sin(a), 0.0f, std::cos(a)};
        const std::optional<vec3> t = refract(d, n, 1.0f / 1.5f);
        REQUIRE(t);
        const std::optional<float> s = intersect_robust(p, *t, vec3(0.0f), inner);
        REQUIRE(s);
        const vec3 q = p + *s * *t;
        const vec3 facing_normal = glm::normalize(q);  // outward: it faces the ray from the glass
        return cos_t_squared(1.5f, -glm::dot(*t, facing_normal)) < 0.0f;
    };
    CHECK(!mirrored_inside(limit - 0.5));
    CHECK(mirrored_inside(limit + 0.5));
    CHECK(states("docs/09-refraction.md", 3, "θi ≈ 60.6°"));
    CHECK(states("docs/09-refraction.md", 3, "62"));
    CHECK(states("docs/09-refraction.md", 3, "54"));
}

TEST_CASE("exercise 11.3: a yaw of 90 degrees turns straight ahead to +x and right to -z")
{
    live::LookCamera c;
    c.yaw = 1.57079632679f;
    const glm::mat3 turn = live::turn_of(c);
    const auto near = [](const vec3& a, const vec3& b) { return glm::length(a - b) < 1e-6f; };
    CHECK(near(turn * vec3(0.0f, 0.0f, 1.0f), vec3(1.0f, 0.0f, 0.0f)));
    CHECK(near(turn * vec3(1.0f, 0.0f, 0.0f), vec3(0.0f, 0.0f, -1.0f)));
    CHECK(near(turn * vec3(0.0f, 1.0f, 0.0f), vec3(0.0f, 1.0f, 0.0f)));
    CHECK(states("docs/11-live.md", 3, "forward is `(1, 0, 0)` and right `(0, 0, −1)`"));
    CHECK(states("docs/11-live.md", 3, "Down stays `(0, 1, 0)`"));
}
