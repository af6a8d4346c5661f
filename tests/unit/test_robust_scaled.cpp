// robust_scaled (common/shapes/sphere_robust_scaled.hpp): in float it answers what double answers
// where squares overflow or underflow and directions are far from unit length, and where the
// plain robust form has no trouble it returns robust's very bits.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "chapters/03_algebraic_vs_geometric/lab.hpp"
#include "common/maths/random.hpp"
#include "common/shapes/sphere.hpp"
#include "common/shapes/sphere_robust_scaled.hpp"

using namespace raystep;

namespace {

std::optional<float> scaled_float(const Case& c)
{
    return intersect_robust_scaled(vec3(c.origin), vec3(c.direction), vec3(c.centre),
                                   static_cast<float>(c.radius), static_cast<float>(c.tmin));
}

std::optional<double> robust_double(const Case& c)
{
    return intersect_robust(c.origin, c.direction, c.centre, c.radius, c.tmin);
}

// The error bound of the chapter's tests: a few times the case's own 1-ulp sensitivity, plus
// the rounding of t itself.
double bound(const LabCase& lab) { return 8.0 * lab.sensitivity + 2.0 * std::numeric_limits<float>::epsilon(); }

void check_answers_as_double_does(const LabCase& lab)
{
    CAPTURE(lab.input.origin.x);
    CAPTURE(lab.input.direction.x);
    CAPTURE(lab.input.radius);
    const std::optional<float> t = scaled_float(lab.input);
    const std::optional<double> expected = robust_double(lab.input);
    if (lab.fragile) return;  // one ulp of an input flips it: either answer is right
    REQUIRE(t.has_value() == lab.ref.hit);
    REQUIRE(expected.has_value() == lab.ref.hit);
    const Verdict v = judge<float>(lab, t);
    CHECK_FALSE(v.wrong);
    if (v.measured) CHECK(v.relative <= bound(lab));
}

}  // namespace

TEST_CASE("robust_scaled in float answers the extreme family as double does, within its sensitivity")
{
    int hits = 0;
    for (const Family& f : make_families())
        if (f.name == "extreme")
            for (const LabCase& lab : f.cases) {
                check_answers_as_double_does(lab);
                hits += lab.ref.hit;
            }
    CHECK(hits > 100);
}

TEST_CASE("robust_scaled: squares past float's range, directions far from unit length, o - c overflowing")
{
    const double big = 1e25, small = 1e-25;
    const Case cases[] = {
        make_case({0, 0, -5 * big}, {0, 0, 1}, {0, 0, 0}, big),              // r^2 overflows: hit at 4e25
        make_case({0, 0.5 * big, -5 * big}, {0, 0, 1}, {0, 0, 0}, big),      // off centre
        make_case({0, 2 * big, -5 * big}, {0, 0, 1}, {0, 0, 0}, big),        // a miss
        make_case({0, 0, -5 * small}, {0, 0, 1}, {0, 0, 0}, small),          // r^2 underflows: hit at 4e-25
        make_case({0, 0, 0}, {0, 0, 1}, {0, 0, 0}, small),                   // inside a tiny sphere
        make_case({0, 0, -5}, {0, 0, 1e-30}, {0, 0, 0}, 1.0),                // |d| = 1e-30: t = 4e30
        make_case({0, 0, -5}, {0, 0, 1e30}, {0, 0, 0}, 1.0),                 // |d| = 1e30: t = 4e-30
        make_case({0, 0, -3e38}, {0, 0, 1e10}, {0, 0, 3e38}, 1e38),          // o - c = 6e38 overflows
        make_case({1e20, 0, -5e20}, {1e-10, 2e-11, 1e-10}, {1e20, 1e20, 0}, 4e20),  // t near 4e30
    };
    for (const Case& c : cases) check_answers_as_double_does(with_reference(c));
    // The plain robust form fails at least one of them in float (which is why this form exists).
    int robust_wrong = 0;
    for (const Case& c : cases)
        robust_wrong += judge<float>(with_reference(c), intersect_robust(vec3(c.origin), vec3(c.direction),
                                                                          vec3(c.centre), float(c.radius), 0.0f)).wrong;
    CHECK(robust_wrong >= 3);
}

TEST_CASE("robust_scaled: NaN, infinite and zero-length inputs miss, as in every method")
{
    const Case base = make_case({0, 0, -5}, {0, 0, 1}, {0, 0, 0}, 1.0);
    for (int i = 0; i < 10; ++i)
        for (double value : {NAN, INFINITY, -INFINITY}) {
            Case c = base;
            *input_slot(c, i) = value;
            CAPTURE(i);
            CAPTURE(value);
            CHECK_FALSE(scaled_float(c));
        }
    Case zero = base;
    zero.direction = dvec3(0.0);
    CHECK_FALSE(scaled_float(zero));
    Case nan_tmin = base;
    nan_tmin.tmin = NAN;
    CHECK_FALSE(scaled_float(nan_tmin));
    Case after = base;
    after.tmin = 4.5;  // past the near root 4: the far root 6
    REQUIRE(scaled_float(after));
    CHECK(*scaled_float(after) == 6.0f);
}

// Where robust has no overflow or underflow anywhere, the scaled form multiplies every value by
// a power of two and back: the same bits, both on the usual path and on the rescaled one.
TEST_CASE("robust_scaled gives robust's bits wherever robust has no trouble (seeded, wide magnitudes)")
{
    Random rng(2026);
    int compared = 0, hits = 0, rescaled = 0;
    for (int i = 0; i < 20000; ++i) {
        const double scale = std::ldexp(1.0, rng.below(121) - 60);  // positions 2^-60 .. 2^60
        const double length = std::ldexp(1.0, rng.below(81) - 40);  // |d| 2^-40 .. 2^40
        const float r = static_cast<float>(scale * rng.log_uniform(0.1, 10.0));
        const vec3 c(rng.in_ball(20.0 * scale));
        const vec3 o = c + vec3(rng.unit_vector() * (scale * rng.log_uniform(0.05, 30.0)));
        const vec3 aim = c + vec3(rng.in_ball(1.5 * static_cast<double>(r)));
        const vec3 d = glm::normalize(aim - o) * static_cast<float>(length);
        // No trouble: every square and product robust forms stays well inside float's normal range.
        const double f = glm::length(dvec3(o - c)), dl = glm::length(dvec3(d));
        const double largest = std::max({f, double(r)}) * std::max(1.0, dl);
        const double smallest = std::min({f, double(r)}) * std::min(1.0, dl);
        if (largest * largest > 0x1p100 || smallest * smallest < 0x1p-100 || dl * dl < 0x1p-100) continue;
        rescaled += std::max(f, double(r)) >= 0x1p30 || std::max(f, double(r)) < 0x1p-30 || dl >= 0x1p30 || dl < 0x1p-30;
        const float tmin = rng.below(4) == 0 ? static_cast<float>(f / dl) : 0.0f;  // sometimes between the roots
        const std::optional<float> expected = intersect_robust(o, d, c, r, tmin);
        const std::optional<float> got = intersect_robust_scaled(o, d, c, r, tmin);
        CAPTURE(i);
        REQUIRE(got.has_value() == expected.has_value());
        if (got) CHECK(std::bit_cast<std::uint32_t>(*got) == std::bit_cast<std::uint32_t>(*expected));
        ++compared;
        hits += got.has_value();
    }
    CHECK(compared > 10000);
    CHECK(hits > 2000);
    CHECK(rescaled > 2000);  // the rescaled path was taken often, not only the usual one
}
