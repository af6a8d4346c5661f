// The Ray Tracer Challenge's refraction scenarios (J. Buck, 2019, ch. 11) through chapter 09's
// functions: n1 and n2 at each hit, the under point, Schlick, when no transmitted ray is
// traced, and shade_hit with a transparent floor.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "chapters/09_refraction/render.hpp"
#include "chapters/09_refraction/scenes.hpp"
#include "common/maths/random.hpp"
#include "tests/unit/chapters/09_refraction/glass_setup.hpp"

using namespace raystep;
using namespace raystep::glass_setup;

// The Ray Tracer Challenge, chapter 11: three glass spheres A (radius 2, n 1.5), B (centre z
// -0.25, n 2.0) and C (centre z 0.25, n 2.5), a ray along z from -4. Its list of n1/n2 at the
// six hits, from our media list and facing test.
TEST_CASE("RTC: n1 and n2 at every hit of the nested spheres")
{
    Scene scene;
    scene.add(Sphere{{0, 0, 0}, 2.0f}, glass_of(1.5f));
    scene.add(Sphere{{0, 0, -0.25f}, 1.0f}, glass_of(2.0f));
    scene.add(Sphere{{0, 0, 0.25f}, 1.0f}, glass_of(2.5f));
    const float expected[6][2] = {{1.0f, 1.5f}, {1.5f, 2.0f}, {2.0f, 2.5f}, {2.5f, 2.5f}, {2.5f, 1.5f}, {1.5f, 1.0f}};
    const float at_t[6] = {2.0f, 2.75f, 3.25f, 4.75f, 5.25f, 6.0f};
    Ray ray{{0, 0, -4}, {0, 0, 1}};
    Media media;
    Counters counters;
    for (int i = 0; i < 6; ++i) {
        const std::optional<Hit> hit = closest_hit(ray, scene, counters);
        REQUIRE(hit);
        const Surface s = surface_at(scene, ray, *hit);
        CHECK(s.point.z + 4.0f == doctest::Approx(at_t[i]));
        const Material& m = scene.objects[std::size_t(hit->object)].material;
        const bool enters = s.entering;
        const IndexPair ni = indices_at(media, hit->object, m.refractive_index, enters);
        CHECK(ni.n1 == expected[i][0]);
        CHECK(ni.n2 == expected[i][1]);
        media = media.crossed(hit->object, m.refractive_index, enters);
        ray.origin = offset_ray_origin(s.point, s.error, s.normal, ray.direction);  // straight on, as RTC's list
    }
    CHECK(media.count == 0);
    CHECK_FALSE(closest_hit(ray, scene, counters));
}

TEST_CASE("RTC: the under point, where a transmitted ray starts, is just beyond the surface")
{
    // RTC checks the under point is below the surface by half its epsilon; ours is pushed by the
    // hit point's error bound, so it is within a few ulps, and always on the far side.
    Random rng(3);
    for (const float r : {1e-3f, 1.0f, 1e6f}) {
        const Sphere s{{0.3f * r, -0.2f * r, 5.0f * r}, r};
        for (int i = 0; i < 200; ++i) {
            const vec3 o(0.0f);
            const vec3 target = s.centre + vec3(0.9 * double(r) * rng.unit_vector());
            const vec3 d = glm::normalize(target - o);
            const std::optional<float> t = intersect_robust(o, d, s.centre, s.radius);
            REQUIRE(t);
            const SurfacePoint at = surface_point(s, o + *t * d);
            const vec3 n = facing(outward_normal(s, at.point), d);
            const std::optional<vec3> w = refract(d, n, 1.0f / 1.5f);
            REQUIRE(w);
            const vec3 under = offset_ray_origin(at.point, at.error, n, *w);
            const double from_centre = glm::length(dvec3(under) - dvec3(s.centre));
            CHECK(from_centre < double(r));
            CHECK(from_centre > double(r) * (1.0 - 1e-5));
        }
    }
}

// RTC's Schlick scenarios on its unit glass sphere (n 1.5): under total internal reflection
// 1.0; looking straight out from the centre 0.04; a ray at y 0.99 entering near grazing
// 0.48873.
TEST_CASE("RTC: Schlick under total internal reflection, head on, and at a small angle")
{
    const Scene scene = one_sphere({{0, 0, 0}, 1.0f}, glass_of(1.5f));
    auto reflectance = [&](const Ray& ray) {
        Counters counters;
        const std::optional<Hit> hit = closest_hit(ray, scene, counters);
        REQUIRE(hit);
        const Surface s = surface_at(scene, ray, *hit);
        const bool enters = s.entering;
        Media media;
        if (!enters) media = media.crossed(0, 1.5f, true);  // the ray starts inside the sphere
        return split_at(media, hit->object, s.material, enters, ray.direction, s.normal, FresnelModel::schlick);
    };
    const float h = std::sqrt(2.0f) / 2.0f;
    const Split tir = reflectance({{0, 0, h}, {0, 1, 0}});
    CHECK(tir.reflectance == 1.0f);
    CHECK_FALSE(tir.transmitted);
    CHECK(reflectance({{0, 0, 0}, {0, 1, 0}}).reflectance == doctest::Approx(0.04).epsilon(1e-4));
    const Split small = reflectance({{0, 0.99f, -2}, {0, 0, 1}});
    CHECK(small.indices.n1 == 1.0f);
    CHECK(small.indices.n2 == 1.5f);
    CHECK(small.reflectance == doctest::Approx(0.48873).epsilon(1e-4));
}

// RTC: the refracted colour is black for an opaque surface, at the depth limit and under total
// internal reflection. Ours: no transmitted ray is traced at all, and the counters say so.
TEST_CASE("RTC: no transmitted ray from an opaque surface, at the depth limit, or under TIR")
{
    const Sphere unit{{0, 0, 0}, 1.0f};
    const Ray from_outside{{0, 0, -5}, {0, 0, 1}};
    Counters opaque;
    trace_glass(one_sphere(unit, Material{}), from_outside, Media{}, 0, 1.0f, uncut(5), opaque);
    CHECK(opaque.fresnel_terms == 0);
    CHECK(opaque.refraction_rays[1] == 0);
    Counters at_limit;
    trace_glass(one_sphere(unit, glass_of(1.5f)), from_outside, Media{}, 0, 1.0f, uncut(0), at_limit);
    CHECK(at_limit.fresnel_terms == 1);
    CHECK(at_limit.refraction_rays[1] == 0);
    CHECK(at_limit.reflection_rays == 0);
    Counters tir;
    Media inside;
    inside = inside.crossed(0, 1.5f, true);
    const float h = std::sqrt(2.0f) / 2.0f;
    trace_glass(one_sphere(unit, glass_of(1.5f)), {{0, 0, h}, {0, 1, 0}}, inside, 0, 1.0f, uncut(1), tir);
    // The reflected ray meets the sphere at 45 degrees again: a second total reflection.
    CHECK(tir.total_internal_reflections == 2);
    CHECK(tir.refraction_rays[1] == 0);
    CHECK(tir.reflection_rays == 1);
}

// RTC's shade_hit with a transparent floor (transparency 0.5, n 1.5) over a red ball (ambient
// 0.5), seen at 45 degrees. RTC adds the refracted colour to the surface's (0.93642, 0.68642,
// 0.68642 in its lit world); ours mixes, energy-conserving as chapter 07 does:
//     (1 - tau)(1 - k) local + ((1 - tau) k + tau R) reflected + tau (1 - R) transmitted.
// With no lights and a black background, local is the floor's ambient 0.1, the reflected ray
// sees black and the transmitted ray the ball's ambient red, 0.5: the value is worked out here
// from Fresnel's formula in double, independently of the renderer.
TEST_CASE("RTC: shade_hit with a transparent floor, and with a transparent, reflective one (our mix)")
{
    for (const bool reflective : {false, true}) {
        for (const FresnelModel model : {FresnelModel::exact, FresnelModel::schlick}) {
            Scene scene;
            Material floor = make_material(vec3(1.0f), 0.9f, 0.9f, 200.0f, reflective ? 0.5f : 0.0f);
            floor.transparency = 0.5f;
            floor.refractive_index = 1.5f;
            scene.add(make_plane({0, -1, 0}, {0, 1, 0}), floor);
            Material ball = make_material({1, 0, 0}, 0.9f, 0.9f, 200.0f);
            ball.ambient = 0.5f;
            scene.add(Sphere{{0, -3.5f, -0.5f}, 1.0f}, ball);
            const float h = std::sqrt(2.0f) / 2.0f;
            GlassSettings settings = uncut(5);
            settings.fresnel = model;
            settings.glass_shadows = true;
            Counters tally;
            const vec3 c = trace_glass(scene, {{0, 0, -3}, {0, -h, h}}, Media{}, 0, 1.0f, settings, tally);

            const double ci = std::sqrt(0.5), ct = std::sqrt(1.0 - 0.5 / 2.25);
            const double rs = (ci - 1.5 * ct) / (ci + 1.5 * ct), rp = (ct - 1.5 * ci) / (ct + 1.5 * ci);
            const double r = model == FresnelModel::exact ? 0.5 * (rs * rs + rp * rp)
                                                          : 0.04 + 0.96 * std::pow(1.0 - ci, 5.0);
            const double k = reflective ? 0.5 : 0.0;
            const double local = 0.5 * (1.0 - k) * 0.1;
            CAPTURE(reflective);
            CHECK(c.r == doctest::Approx(local + 0.5 * (1.0 - r) * 0.5).epsilon(1e-5));
            CHECK(c.g == doctest::Approx(local).epsilon(1e-5));
            CHECK(c.b == doctest::Approx(local).epsilon(1e-5));
            CHECK(tally.refraction_rays[1] == 1);
        }
    }
}
