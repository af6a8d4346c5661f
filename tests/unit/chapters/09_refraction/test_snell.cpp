// Chapter 09's interface (chapters/09_refraction/snell.hpp): Snell's law and cos(theta_t)
// against a binary128 reference on stiff cases, and Fresnel's two forms.
#include <doctest/doctest.h>

#include <cmath>

#include "chapters/09_refraction/precision_lab.hpp"
#include "chapters/09_refraction/render.hpp"
#include "common/maths/random.hpp"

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
