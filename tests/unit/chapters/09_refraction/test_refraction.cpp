// Chapter 09: Snell's law and cos(theta_t) against a binary128 reference on stiff cases,
// Fresnel's two forms, the media a ray is in, absorption, transmitted-ray offsets, The Ray
// Tracer Challenge's refraction scenarios through our functions, and the renderer drawing
// chapter 07's image where there is no glass.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "chapters/07_reflections/reflections.hpp"
#include "chapters/07_reflections/scenes.hpp"
#include "chapters/09_refraction/precision_lab.hpp"
#include "chapters/09_refraction/render.hpp"
#include "chapters/09_refraction/scenes.hpp"
#include "chapters/09_refraction/spawn_lab.hpp"

// libquadmath's correctly rounded square root, declared as chapter 03 declares it: <quadmath.h>
// lives in GCC's private include folder, where clang++ does not look.
extern "C" __float128 sqrtq(__float128);

using namespace raystep;

namespace {

using quad = __float128;
quad q_abs(quad x) { return x < 0 ? -x : x; }
quad q_max(quad a, quad b) { return a < b ? b : a; }
constexpr double kU = 0x1p-24;  // float's unit roundoff

quad q_sqrt(quad x) { return sqrtq(x); }

// The transmitted direction in binary128 from the same float inputs, and whether there is one.
struct QuadDirection {
    bool exists;
    quad x, y, z;
};

QuadDirection refract_reference(const vec3& d, const vec3& n, float eta)
{
    const quad dx = d.x, dy = d.y, dz = d.z, nx = n.x, ny = n.y, nz = n.z, e = eta;
    const quad c = -(dx * nx + dy * ny + dz * nz);
    const quad k = 1 - e * e * (1 - c * c);
    if (k < 0) return {false, 0, 0, 0};
    const quad m = e * c - q_sqrt(k);
    return {true, e * dx + m * nx, e * dy + m * ny, e * dz + m * nz};
}

// The largest difference of a component, relative to the reference's length.
double direction_error(const vec3& t, const QuadDirection& r)
{
    const quad len = q_sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
    const quad e = q_max(q_abs(t.x - r.x), q_max(q_abs(t.y - r.y), q_abs(t.z - r.z)));
    return double(e / len);
}

// A unit direction meeting the surface of normal n = (0, 0, -1) (facing it) at angle theta.
vec3 incoming(double theta) { return vec3(dvec3(std::sin(theta), 0.0, std::cos(theta))); }

const vec3 kNormal{0.0f, 0.0f, -1.0f};

Scene one_sphere(const Sphere& s, const Material& m)
{
    Scene scene;
    scene.add(s, m);
    return scene;
}

Material glass_of(float index)
{
    Material m;
    m.transparency = 1.0f;
    m.refractive_index = index;
    return m;
}

GlassSettings uncut(int max_depth)
{
    GlassSettings g;
    g.trace.max_depth = max_depth;
    g.trace.min_weight = 0.0f;
    return g;
}

}  // namespace

TEST_CASE("refract at normal incidence: straight on, unchanged, at every index")
{
    const vec3 d(0.0f, 0.0f, 1.0f);
    for (const float eta : {1.0f / 1.5f, 1.5f, 1.0f / 2.42f, 2.42f, 1.0f}) {
        const std::optional<vec3> t = refract(d, kNormal, eta);
        REQUIRE(t);
        CHECK(t->x == 0.0f);
        CHECK(t->y == 0.0f);
        CHECK(std::abs(t->z - 1.0f) <= 2.0f * float(kU));
    }
}

TEST_CASE("refract agrees with a binary128 reference, grazing to near critical, within a few u")
{
    // Into glass at every angle, grazing included: no critical angle on the way in.
    for (const double theta : {0.1, 0.7, 1.3, 1.5, 1.57, 1.5707})
        for (const float eta : {1.0f / 1.5f, 1.0f / 2.42f}) {
            const vec3 d = incoming(theta);
            const std::optional<vec3> t = refract(d, kNormal, eta);
            const QuadDirection r = refract_reference(d, kNormal, eta);
            REQUIRE(r.exists);
            REQUIRE(t);
            CHECK(direction_error(*t, r) < 8.0 * kU);
            CHECK(std::abs(glm::length(*t) - 1.0f) < 8.0f * float(kU));
        }
    // Out of glass toward the critical angle: the direction stays accurate to the last digits
    // down to 1e-6 radians below it, because cos^2(theta_t) is computed without cancellation.
    const double critical = std::asin(1.0 / 1.5);
    for (const double delta : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
        const vec3 d = incoming(critical - delta);
        const QuadDirection r = refract_reference(d, kNormal, 1.5f);
        const std::optional<vec3> t = refract(d, kNormal, 1.5f);
        if (!r.exists) continue;  // the float angle rounded past critical
        REQUIRE(t);
        CAPTURE(delta);
        CHECK(direction_error(*t, r) < 8.0 * kU);
    }
}

// On a sphere the normal comes from a rounded hit point; the reference here takes the hit,
// the normal and the refraction all in binary128 from the same float ray.
TEST_CASE("into tiny, unit and huge glass spheres: the transmitted direction within 1e-5 of binary128")
{
    Random rng(21);
    for (const float r : {1e-3f, 1.0f, 1e6f}) {
        const Sphere s{{0.0f, 0.0f, 3.0f * r}, r};
        double worst = 0.0;
        for (int i = 0; i < 500; ++i) {
            const vec3 target = s.centre + vec3(0.999 * double(r) * rng.unit_vector());
            const vec3 d = glm::normalize(target);
            const std::optional<float> t_hit = intersect_robust(vec3(0.0f), d, s.centre, s.radius);
            if (!t_hit) continue;
            const SurfacePoint at = surface_point(s, *t_hit * d);
            const vec3 n = facing(outward_normal(s, at.point), d);
            const std::optional<vec3> t = refract(d, n, 1.0f / 1.5f);
            REQUIRE(t);
            // binary128: the nearer root of |t d - c|^2 = r^2, its outward normal, Snell.
            const quad dx = d.x, dy = d.y, dz = d.z, cz = s.centre.z, R = s.radius;
            const quad b = dz * cz, disc = b * b - (dx * dx + dy * dy + dz * dz) * (cz * cz - R * R);
            const quad th = (b - q_sqrt(disc)) / (dx * dx + dy * dy + dz * dz);
            const quad px = th * dx, py = th * dy, pz = th * dz - cz;
            const quad len = q_sqrt(px * px + py * py + pz * pz);
            const quad nx = px / len, ny = py / len, nz = pz / len;
            const quad c = -(dx * nx + dy * ny + dz * nz), e = quad(1.0f / 1.5f);
            const quad m = e * c - q_sqrt(1 - e * e * (1 - c * c));
            worst = std::max(worst, direction_error(*t, {true, e * dx + m * nx, e * dy + m * ny, e * dz + m * nz}));
        }
        CAPTURE(r);
        CHECK(worst < 1e-5);
    }
}

TEST_CASE("past the critical angle there is no transmitted ray; at it, the ray grazes the surface")
{
    const double critical = std::asin(1.0 / 1.5);
    CHECK_FALSE(refract(incoming(critical + 1e-4), kNormal, 1.5f));
    CHECK_FALSE(refract(incoming(1.2), kNormal, 1.5f));
    // cos_i exactly at critical in float: cos^2(theta_t) is the rounding of a tiny number of
    // either sign; when a ray exists it lies along the surface, within the rounding.
    const float c = static_cast<float>(std::cos(critical));
    const quad k = 1 - quad(1.5f) * quad(1.5f) * (1 - quad(c) * quad(c));
    const float ours = cos_t_squared(1.5f, c);
    CHECK(std::abs(double(ours) - double(k)) <= kU * std::abs(double(k)) + 1e-15);
    const vec3 d = incoming(critical);
    if (const std::optional<vec3> t = refract(d, kNormal, 1.5f)) CHECK(std::abs(t->z) < 1e-3f);
}

TEST_CASE("cos^2(theta_t): the double form stays within 1 u where every float form loses thousands")
{
    for (const float eta : {1.5f, 1.0f / 0.75f, 2.42f}) {
        for (const double delta : {1e-1, 1e-3, 1e-5}) {
            const std::array<double, 5> worst = worst_cos_t2_error(eta, delta);
            CAPTURE(eta);
            CAPTURE(delta);
            CHECK(worst[4] <= 1.001);  // double: one rounding to float, and nothing measurable besides
            if (delta <= 1e-3)
                for (std::size_t f = 0; f < 4; ++f) CHECK(worst[f] > 100.0);  // the cancellation
        }
    }
}

TEST_CASE("Fresnel exact: head on ((n1-n2)/(n1+n2))^2, 1 past critical, Rp = 0 at Brewster's angle")
{
    CHECK(fresnel_exact(1.0f, 1.5f, 1.0f) == doctest::Approx(0.04).epsilon(1e-6));
    CHECK(fresnel_exact(1.5f, 1.0f, 1.0f) == doctest::Approx(0.04).epsilon(1e-6));
    CHECK(fresnel_exact(1.5f, 1.0f, std::cos(1.0f)) == 1.0f);
    // Brewster: tan(theta) = n2 / n1, where the parallel part vanishes and R = Rs / 2.
    const double brewster = std::atan(1.5);
    const double ct = std::cos(std::asin(std::sin(brewster) / 1.5)), ci = std::cos(brewster);
    const double rs = (ci - 1.5 * ct) / (ci + 1.5 * ct);
    CHECK(fresnel_exact(1.0f, 1.5f, float(ci)) == doctest::Approx(0.5 * rs * rs).epsilon(1e-5));
    // The same surface reflects the same share both ways (Stokes): R(theta_i) in = R(theta_t) out.
    for (const double theta : {0.2, 0.6, 1.0, 1.4}) {
        const double t = std::asin(std::sin(theta) / 1.5);
        CHECK(fresnel_exact(1.0f, 1.5f, float(std::cos(theta))) ==
              doctest::Approx(fresnel_exact(1.5f, 1.0f, float(std::cos(t)))).epsilon(1e-4));
    }
    // Grazing, everything is reflected.
    CHECK(fresnel_exact(1.0f, 1.5f, 1e-6f) == doctest::Approx(1.0).epsilon(1e-4));
    // Between equal indices there is no surface to the light, even for a tangent ray (0 / 0).
    for (const float c : {0.0f, 0.5f, 1.0f}) {
        CHECK(fresnel_exact(2.5f, 2.5f, c) == 0.0f);
        CHECK(fresnel_schlick(2.5f, 2.5f, c) == 0.0f);
    }
}

TEST_CASE("Schlick matches the exact form head on and grazing, and stays within 0.04 between")
{
    CHECK(fresnel_schlick(1.0f, 1.5f, 1.0f) == doctest::Approx(fresnel_exact(1.0f, 1.5f, 1.0f)));
    CHECK(fresnel_schlick(1.0f, 1.5f, 0.0f) == doctest::Approx(1.0));
    double largest = 0.0;
    for (int i = 0; i <= 900; ++i) {
        const float c = float(std::cos(i * M_PI / 1800.0));
        largest = std::max(largest, double(std::abs(fresnel_schlick(1.0f, 1.5f, c) - fresnel_exact(1.0f, 1.5f, c))));
        largest = std::max(largest, double(std::abs(fresnel_schlick(1.5f, 1.0f, c) - fresnel_exact(1.5f, 1.0f, c))));
    }
    CHECK(largest > 0.01);  // they do differ
    CHECK(largest < 0.04);
}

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

TEST_CASE("Beer-Lambert: through a clear-index absorbing sphere the light falls as exp(-sigma 2r)")
{
    // Index 1 and full transparency: no bending and no reflection, only absorption on the way.
    Material m = glass_of(1.0f);
    m.absorption = vec3(0.01f, 0.002f, 0.0f);
    for (const float r : {1e-3f, 1.0f, 50.0f, 1e6f}) {
        Scene scene = one_sphere({{0, 0, 3.0f * r}, r}, m);
        scene.background = vec3(1.0f);
        Counters tally;
        const vec3 c = trace_glass(scene, {{0, 0, 0}, {0, 0, 1}}, Media{}, 0, 1.0f, uncut(4), tally);
        for (int i = 0; i < 3; ++i) {
            CAPTURE(r);
            CHECK(c[i] == doctest::Approx(std::exp(-2.0 * double(m.absorption[i]) * double(r))).epsilon(1e-4));
        }
        CHECK(tally.refraction_rays[1] == 1);
        CHECK(tally.refraction_rays[2] == 1);
    }
}

TEST_CASE("a hollow sphere: four surfaces crossed straight through the centre, n1/n2 right at each")
{
    Scene scene;
    scene.add(Sphere{{0, 0, 0}, 10.0f}, glass_of(1.5f));
    scene.add(Sphere{{0, 0, 0}, 9.0f}, air_inside());
    const float pairs[4][2] = {{1.0f, 1.5f}, {1.5f, 1.0f}, {1.0f, 1.5f}, {1.5f, 1.0f}};
    Ray ray{{0, 0, -50}, {0, 0, 1}};
    Media media;
    Counters counters;
    for (int i = 0; i < 4; ++i) {
        const std::optional<Hit> hit = closest_hit(ray, scene, counters);
        REQUIRE(hit);
        const Surface s = surface_at(scene, ray, *hit);
        const Material& m = scene.objects[std::size_t(hit->object)].material;
        const bool enters = s.entering;
        const Split split = split_at(media, hit->object, m, enters, ray.direction, s.normal, FresnelModel::exact);
        CHECK(split.indices.n1 == pairs[i][0]);
        CHECK(split.indices.n2 == pairs[i][1]);
        REQUIRE(split.transmitted);
        CHECK(std::abs(split.transmitted->x) < 1e-6f);
        media = media.crossed(hit->object, m.refractive_index, enters);
        ray = {offset_ray_origin(s.point, s.error, s.normal, *split.transmitted), *split.transmitted};
    }
    CHECK(media.count == 0);
}

TEST_CASE("no transmitted ray finds its own surface: radius 1e-4 to 1e6, centres up to 1e6 away")
{
    for (std::uint32_t seed = 1; seed <= 3; ++seed) {
        const RefractSpawnStats s = refract_spawn_trials(seed, 200, 1e-4, 1e6, 1.0, 1e6, 20, 1.5f);
        CHECK(s.rays > 5000);
        CHECK(s.offset_failures == 0);
        CHECK(s.naive_failures > s.rays / 4);  // the raw point fails about half the time
    }
    // A fixed epsilon fails both ends: it skips a tiny sphere's far side, and is lost in a huge
    // sphere's rounding.
    CHECK(refract_spawn_trials(4, 20, 1e-4, 1e-4, 1e-2, 1e-2, 50, 1.5f).epsilon_failures > 100);
    CHECK(refract_spawn_trials(5, 20, 1e4, 1e4, 1e6, 1e6, 50, 1.5f).epsilon_failures > 100);
    CHECK(refract_spawn_trials(6, 20, 1.0, 1.0, 100.0, 100.0, 50, 1.5f).epsilon_failures == 0);
}

TEST_CASE("on chapter 07's gallery chapter 09 draws chapter 07's bytes, with no refraction work")
{
    const Scene scene = gallery_scene();
    Camera camera;
    camera.width = 96;
    camera.height = 72;
    const DirectionTable table(camera);
    Image ours(camera.width, camera.height), theirs(camera.width, camera.height);
    const GlassSettings settings = glass_settings_for(scene, 4);
    CHECK_FALSE(settings.glass_shadows);
    const Counters tally = render_glass(scene, camera, table, settings, 2, ours, [] {});
    Counters counters;
    render_frame(scene, camera, table, settings.trace, theirs, counters);
    CHECK(ours.bytes() == theirs.bytes());
    CHECK(tally.shadow_rays == counters.shadow_rays);
    CHECK(tally.reflection_rays == counters.reflection_rays);
    CHECK(tally.intersection_tests == counters.intersection_tests);
    CHECK(tally.per_depth == counters.per_depth);
    CHECK(tally.fresnel_terms == 0);
    CHECK(tally.total_internal_reflections == 0);
    for (const std::uint64_t n : tally.refraction_rays) CHECK(n == 0);
}

TEST_CASE("the glass gallery: every ray's colour within brightest_light, the cut-off moves no pixel by a code")
{
    const Scene scene = glass_gallery_scene();
    validate(scene);
    const float brightest = brightest_light(scene);
    Camera camera;
    camera.width = 80;
    camera.height = 60;
    const DirectionTable table(camera);
    GlassSettings cut = glass_settings_for(scene, 8), all = cut;
    all.trace.min_weight = 0.0f;
    Counters tally;
    for (std::size_t i = 0; i < table.size(); ++i) {
        const vec3 c = trace_glass(scene, {camera.eye, table[i]}, Media{}, 0, 1.0f, all, tally);
        REQUIRE(std::max({c.r, c.g, c.b}) <= brightest * (1.0f + 1e-6f));  // up to rounding
    }
    Image a(80, 60), b(80, 60);
    const Counters ta = render_glass(scene, camera, table, cut, 1, a, [] {});
    const Counters tb = render_glass(scene, camera, table, all, 2, b, [] {});
    for (std::size_t i = 0; i < a.bytes().size(); ++i)
        REQUIRE(std::abs(int(a.bytes()[i]) - int(b.bytes()[i])) <= 1);
    CHECK(ta.total_internal_reflections > 0);
    std::uint64_t cut_rays = 0, all_rays = 0;
    for (std::size_t d = 0; d < ta.per_depth.size(); ++d) {
        cut_rays += ta.per_depth[d];
        all_rays += tb.per_depth[d];
    }
    CHECK(cut_rays < all_rays);  // the cut-off prunes glass branches too
}

TEST_CASE("a material's glass values are checked: transparency in [0, 1], index at least 1, absorption >= 0")
{
    auto message = [](const Material& m) {
        try {
            validate(m, "sphere 2");
        } catch (const SceneError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    Material m = glass_of(1.5f);
    CHECK(message(m) == "");
    m.transparency = std::numeric_limits<float>::quiet_NaN();
    CHECK(message(m) == "sphere 2: transparency must be in [0, 1], got nan");
    m = glass_of(0.9f);
    CHECK(message(m) == "sphere 2: refractive index must be in [1, 100], got 0.9");
    m = glass_of(1.5f);
    m.absorption = vec3(0.1f, -0.1f, 0.0f);
    CHECK(message(m) == "sphere 2: absorption must not be negative, got (0.1, -0.1, 0)");
    m.absorption = vec3(std::numeric_limits<float>::infinity());
    CHECK(message(m) == "sphere 2: absorption must be finite, got (inf, inf, inf)");
}

// Every chord of a sphere meets its surface at the same angle at both ends: light that entered
// a solid sphere from outside meets its inside at theta_t, below critical, however often it is
// reflected there. Total internal reflection needs a second surface, as in the hollow sphere.
TEST_CASE("a solid glass sphere never reflects totally what came in from outside; a shell does")
{
    auto total_reflections = [](bool hollow) {
        Scene scene;
        scene.background = vec3(0.5f);
        scene.add(Sphere{{0, 0, 0}, 100.0f}, glass(1.5f));
        if (hollow) scene.add(Sphere{{0, 0, 0}, 85.0f}, air_inside());
        scene.lights.push_back({{-300, -300, -300}, vec3(1)});
        Camera camera;
        camera.width = 120;
        camera.height = 90;
        camera.eye = vec3(0, 0, -400);
        const DirectionTable table(camera);
        Image image(camera.width, camera.height);
        const Counters tally = render_glass(scene, camera, table, uncut(12), 1, image, [] {});
        REQUIRE(tally.fresnel_terms > 2000);
        return tally.total_internal_reflections;
    };
    CHECK(total_reflections(false) == 0);
    CHECK(total_reflections(true) > 100);
}
