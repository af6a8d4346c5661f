// Seeded property tests over wide magnitudes: the three intersections against a long double
// reference (the properties and the bound: tests/unit/support/intersection_properties.hpp), and
// Phong shading's values (common/shading/phong.hpp). The generator is common/maths/random.hpp's,
// not <random>'s distributions, whose output differs between standard libraries: the same seed
// gives the same cases everywhere.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>

#include "common/shading/phong.hpp"
#include "common/maths/random.hpp"
#include "tests/unit/support/intersection_properties.hpp"

using namespace raystep;
using namespace raystep::properties;

namespace {

// Spread evenly over the powers of two from 2^lo to 2^hi.
double power_of_two(Random& random, double lo, double hi)
{
    return std::exp2(random.uniform(lo, hi));
}

// A point uniform in the unit ball.
dvec3 in_ball(Random& random)
{
    return random.in_ball(1.0);
}

// Three draws, one statement each: the order of a constructor's arguments is unspecified.
vec3 random_vec3(Random& random, double lo, double hi)
{
    const double x = random.uniform(lo, hi);
    const double y = random.uniform(lo, hi);
    const double z = random.uniform(lo, hi);
    return vec3(x, y, z);
}

// A ray aimed near a sphere, at a scale anywhere from 2^-16 to 2^30; the origin from a
// quarter radius to `max_distance` radii from the centre (inside and outside), the direction
// of any length from 2^-10 to 2^10, tmin usually 0.
Input<double> random_case(Random& random, double max_distance)
{
    const double scale = power_of_two(random, -16, 30);
    const dvec3 centre = scale * 64.0 * in_ball(random);
    const double radius = scale * power_of_two(random, -4, 4);
    const double distance = radius * power_of_two(random, -2, std::log2(max_distance));
    const dvec3 origin = centre + distance * random.unit_vector();
    const dvec3 aim = centre + 1.3 * radius * in_ball(random);
    const dvec3 direction = power_of_two(random, -10, 10) * glm::normalize(aim - origin);
    const bool zero_tmin = random.uniform() < 0.8;
    const double tmin = zero_tmin ? 0.0
                                  : random.uniform(-2, 2) * glm::length(aim - origin) /
                                        glm::length(direction);
    return {origin, direction, centre, radius, tmin};
}

Input<float> to_float(const Input<double>& in)
{
    return {vec3(in.origin), vec3(in.direction), vec3(in.centre), static_cast<float>(in.radius),
            static_cast<float>(in.tmin)};
}

template <typename T>
void check_many(const Input<T>& in, Tally& tally)
{
    const std::string problem = check(in, &tally);
    if (!problem.empty()) FAIL_CHECK(problem << "\n  " << describe(in));
}

}  // namespace

TEST_CASE("intersections near the sphere (|f| up to 16 r): all three agree with the reference")
{
    for (const bool in_float : {true, false}) {
        CAPTURE(in_float);
        Random random(in_float ? 20240601 : 20240602);
        Tally tally;
        for (int i = 0; i < 40000; ++i) {
            const Input<double> in = random_case(random, 16);
            if (in_float)
                check_many(to_float(in), tally);
            else
                check_many(in, tally);
        }
        // The checks are not vacuous: most cases reach each of them.
        CHECK(tally.safe_range == tally.inputs);
        CHECK(tally.well_conditioned > tally.inputs / 2);
        CHECK(tally.agreed_hits > tally.inputs / 4);
        CHECK(tally.agreed_misses > tally.inputs / 50);
        CHECK(tally.all_three_agreed > tally.inputs / 4);
    }
}

TEST_CASE("intersections with the sphere far away (up to 2^20 r): robust holds its bound")
{
    for (const bool in_float : {true, false}) {
        CAPTURE(in_float);
        Random random(in_float ? 7 : 8);
        Tally tally;
        for (int i = 0; i < 40000; ++i) {
            const Input<double> in = random_case(random, 0x1p20);
            if (in_float)
                check_many(to_float(in), tally);
            else
                check_many(in, tally);
        }
        CHECK(tally.robust_hits_bounded > tally.inputs / 4);
        CHECK(tally.agreed_hits > tally.inputs / 10);
    }
}

TEST_CASE("the false hit at t = 0 when the discriminant overflows (found by fuzz_intersect)")
{
    // |d| r > 2^64 in float: a (r^2 - |f_perp|^2) overflows although each factor is finite.
    const float k = 0x1.454544p+39f;
    const Input<float> in{{0, 0, -0x1.ffff44p+9f}, {k, k, k}, {k, k, k}, k, -0x1p+10f};
    const auto t = intersect_robust(in.origin, in.direction, in.centre, in.radius, in.tmin);
    REQUIRE(t);
    CHECK(*t == doctest::Approx(0.42265f).epsilon(1e-4));  // 1 - 1/sqrt(3): the near surface
    CHECK(check(in) == "");
}

TEST_CASE("Phong shading: finite and non-negative for every valid material and light")
{
    Random random(99);
    int lit = 0;
    for (int i = 0; i < 100000; ++i) {
        Material m;
        m.colour = random_vec3(random, 0, 2);
        m.ambient = static_cast<float>(random.uniform(0, 2));
        m.diffuse = static_cast<float>(random.uniform(0, 2));
        m.specular = static_cast<float>(random.uniform(0, 2));
        const bool matte = random.uniform() < 0.1;
        m.shininess = static_cast<float>(matte ? 0.0 : power_of_two(random, -4, 19));
        const vec3 intensity = random_vec3(random, 0, 10);
        const vec3 normal(random.unit_vector());
        // Ordinary directions, and the edge cases exactly: the light along the normal, the eye
        // on the mirror direction, light and eye grazing the surface.
        vec3 to_light(random.unit_vector());
        vec3 to_eye(random.unit_vector());
        switch (i % 5) {
            case 1: to_light = normal; break;
            case 2: to_eye = glm::reflect(-to_light, normal); break;
            case 3: to_light = glm::normalize(glm::cross(normal, vec3(random.unit_vector()))); break;
            default: break;
        }
        const vec3 c = ambient_term(m) + diffuse_and_specular(m, intensity, to_light, normal, to_eye);
        const bool ok = std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) &&
                        c.r >= 0 && c.g >= 0 && c.b >= 0;
        if (!ok) FAIL_CHECK("shade (" << c.r << ", " << c.g << ", " << c.b << ") case " << i);
        if (glm::dot(to_light, normal) > 0) ++lit;
    }
    CHECK(lit > 30000);
}

TEST_CASE("Phong with the light exactly at the point: no NaN (the direction to it is undefined)")
{
    const Material m;
    const PointLight light{{1, 2, 3}, vec3(1)};
    const vec3 c = phong(m, {light}, vec3(1, 2, 3), vec3(0, 0, -1), vec3(0, 0, -1));
    CHECK(std::isfinite(c.r));
    CHECK(c.r >= 0);
}
