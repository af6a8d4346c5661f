// Seeded property tests over wide magnitudes: the three intersections against a long double
// reference (the properties and the bound: tests/intersection_properties.hpp), and Phong
// shading's values (common/phong.hpp). The generator is our own (SplitMix64, with our own
// mapping to [0, 1)), not <random>'s distributions, whose output differs between standard
// libraries: the same seed gives the same cases everywhere.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>

#include "common/phong.hpp"
#include "tests/intersection_properties.hpp"

using namespace raystep;
using namespace raystep::properties;

namespace {

class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}

    std::uint64_t next()  // SplitMix64 (S. Vigna)
    {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1p-53; }  // [0, 1)
    double between(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    double power_of_two(double lo, double hi) { return std::exp2(between(lo, hi)); }
    dvec3 in_ball()  // uniform in the unit ball, by rejection
    {
        for (;;) {
            const dvec3 v(between(-1, 1), between(-1, 1), between(-1, 1));
            if (glm::dot(v, v) <= 1.0 && glm::dot(v, v) > 1e-6) return v;
        }
    }
    dvec3 unit() { return glm::normalize(in_ball()); }

private:
    std::uint64_t state_;
};

// A ray aimed near a sphere, at a scale anywhere from 2^-16 to 2^30; the origin from a
// quarter radius to `max_distance` radii from the centre (inside and outside), the direction
// of any length from 2^-10 to 2^10, tmin usually 0.
Input<double> random_case(Random& random, double max_distance)
{
    const double scale = random.power_of_two(-16, 30);
    const dvec3 center = scale * 64.0 * random.in_ball();
    const double radius = scale * random.power_of_two(-4, 4);
    const dvec3 origin =
        center + radius * random.power_of_two(-2, std::log2(max_distance)) * random.unit();
    const dvec3 aim = center + 1.3 * radius * random.in_ball();
    const dvec3 direction = random.power_of_two(-10, 10) * glm::normalize(aim - origin);
    const double tmin =
        random.uniform() < 0.8 ? 0.0 : random.between(-2, 2) * glm::length(aim - origin) /
                                           glm::length(direction);
    return {origin, direction, center, radius, tmin};
}

Input<float> to_float(const Input<double>& in)
{
    return {vec3(in.origin), vec3(in.direction), vec3(in.center), static_cast<float>(in.radius),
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
    const auto t = intersect_robust(in.origin, in.direction, in.center, in.radius, in.tmin);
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
        m.colour = vec3(random.between(0, 2), random.between(0, 2), random.between(0, 2));
        m.ambient = static_cast<float>(random.between(0, 2));
        m.diffuse = static_cast<float>(random.between(0, 2));
        m.specular = static_cast<float>(random.between(0, 2));
        m.shininess = static_cast<float>(random.uniform() < 0.1 ? 0.0 : random.power_of_two(-4, 19));
        const vec3 intensity(random.between(0, 10), random.between(0, 10), random.between(0, 10));
        const vec3 normal(random.unit());
        // Ordinary directions, and the edge cases exactly: the light along the normal, the eye
        // on the mirror direction, light and eye grazing the surface.
        vec3 to_light(random.unit());
        vec3 to_eye(random.unit());
        switch (i % 5) {
            case 1: to_light = normal; break;
            case 2: to_eye = glm::reflect(-to_light, normal); break;
            case 3: to_light = glm::normalize(glm::cross(normal, vec3(random.unit()))); break;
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
    const vec3 c = phong(m, light, vec3(1, 2, 3), vec3(0, 0, -1), vec3(0, 0, -1));
    CHECK(std::isfinite(c.r));
    CHECK(c.r >= 0);
}
