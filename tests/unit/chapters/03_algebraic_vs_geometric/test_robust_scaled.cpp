// robust_scaled (chapters/03_algebraic_vs_geometric/robust_scaled.hpp): in float it answers what double answers
// where squares overflow or underflow and directions are far from unit length; it calls every
// ray at a sphere of dust (r = 1e-40, seen from 1) in float and double; over float's whole
// exponent range its hit or miss is binary128's but within rounding of tangency; and where the
// plain robust form has no trouble it returns robust's very bits.
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "chapters/03_algebraic_vs_geometric/precision_lab.hpp"
#include "common/maths/random.hpp"
#include "common/shapes/sphere.hpp"
#include "chapters/03_algebraic_vs_geometric/robust_scaled.hpp"
#include "tests/unit/chapters/03_algebraic_vs_geometric/tangency.hpp"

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

std::optional<double> scaled_double(const Case& c)
{
    return intersect_robust_scaled(c.origin, c.direction, c.centre, c.radius, c.tmin);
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

// Dust (chapter 03's family): r = 1e-42 .. 1e-19 at distance 0.5 .. 2, rays along an axis,
// hits and misses near the rim. Scaled so that |f| is about 1, r and |f_perp| stay about 1e-40
// and their squares underflow to 0; and robust's f_perp = f - (b'/a) d carries b'/a's rounding,
// up to 2^-24 |f| along the ray, which is 10^11 radii or more. Both precisions must call every
// ray, and t keep its digits: c / q rounds three times (c, q, the quotient), so 2 ulps at most.
// Returns the float answer's error in ulps (-1 on a miss).
double check_dust(const LabCase& lab)
{
    CAPTURE(lab.input.origin.x);
    CAPTURE(lab.input.origin.y);
    CAPTURE(lab.input.direction.x);
    CAPTURE(lab.input.radius);
    REQUIRE_FALSE(lab.fragile);
    const Verdict in_float = judge<float>(lab, scaled_float(lab.input));
    const Verdict in_double = judge<double>(lab, scaled_double(lab.input));
    CHECK_FALSE(in_float.wrong);
    CHECK_FALSE(in_double.wrong);
    if (in_float.measured) CHECK(in_float.ulps <= 2.0);
    if (in_double.measured) CHECK(in_double.ulps <= 2.0);
    return in_float.measured ? in_float.ulps : -1.0;
}

// A case as hexadecimal floats, for the failure messages.
std::string describe(const Case& k)
{
    char text[400];
    std::snprintf(text, sizeof text, "origin (%a, %a, %a) direction (%a, %a, %a) centre (%a, %a, %a) radius %a",
                  k.origin.x, k.origin.y, k.origin.z, k.direction.x, k.direction.y, k.direction.z,
                  k.centre.x, k.centre.y, k.centre.z, k.radius);
    return text;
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
        // r = 2^-47 along a direction 2^-29 long: a r^2 = 2^-152 underflows. A miss at 1.2 r,
        // a hit at 0.8 r.
        make_case({0, 1.2 * 0x1p-47, -0x1p-29}, {0, 0, 0x1p-29}, {0, 0, 0}, 0x1p-47),
        make_case({0, 0.8 * 0x1p-47, -0x1p-29}, {0, 0, 0x1p-29}, {0, 0, 0}, 0x1p-47),
    };
    for (const Case& c : cases) check_answers_as_double_does(with_reference(c));
    // The plain robust form fails at least one of them in float (which is why this form exists).
    int robust_wrong = 0;
    for (const Case& c : cases)
        robust_wrong += judge<float>(with_reference(c), intersect_robust(vec3(c.origin), vec3(c.direction),
                                                                          vec3(c.centre), float(c.radius), 0.0f)).wrong;
    CHECK(robust_wrong >= 3);
}

TEST_CASE("robust_scaled: a sphere of r = 1e-40 at distance 1 is hit and missed where the reference says")
{
    const double r = 1e-40;
    const Case cases[] = {
        make_case({0, 3 * r, -1}, {0, 0, 1}, {0, 0, 0}, r),           // 3 radii off: a miss
        make_case({0, 0.5 * r, -1}, {0, 0, 1}, {0, 0, 0}, r),         // half a radius off: a hit
        make_case({0, 1.1 * r, -1}, {0, 0, 1}, {0, 0, 0}, r),         // just outside the rim
        make_case({-1, 0, 0}, {1, 2 * r, 0}, {0, 0, 0}, r),           // tilted by 2r: a miss
        make_case({-1, 0, 0}, {1, 0.6 * r, 0.6 * r}, {0, 0, 0}, r),   // tilted by 0.85r: a hit
        make_case({0, 0.5 * r, -1.3}, {0, 0, 0.7}, {0, 0, 0}, r),     // |d| = 0.7: a hit
        make_case({0.3, 1.5 * r, 2}, {0, 0, -3}, {0.3, 0, 0.5}, r),   // |d| = 3: a miss
        make_case({0, 0.99e-20, -1}, {0, 0, 1}, {0, 0, 0}, 1e-20),    // 2^66 radii away: a hit
        make_case({0, 1.01e-20, -1}, {0, 0, 1}, {0, 0, 0}, 1e-20),    // and a miss
    };
    for (const Case& c : cases) check_dust(with_reference(c));
}

TEST_CASE("robust_scaled calls every ray of the dust family right, in float and double")
{
    int hits = 0, misses = 0, robust_wrong = 0;
    std::vector<double> ulps;
    for (const Family& f : make_families())
        if (f.name == "dust")
            for (const LabCase& lab : f.cases) {
                if (const double e = check_dust(lab); e >= 0) ulps.push_back(e);
                hits += lab.ref.hit;
                misses += !lab.ref.hit;
                const Case& c = lab.input;
                robust_wrong += judge<float>(lab, intersect_robust(vec3(c.origin), vec3(c.direction), vec3(c.centre),
                                                                   float(c.radius), 0.0f)).wrong;
            }
    CHECK(hits > 200);
    CHECK(misses > 200);
    CHECK(robust_wrong > 150);  // the plain robust form in float fails this family
    std::sort(ulps.begin(), ulps.end());
    CHECK(ulps[ulps.size() / 2] <= 0.5);  // the median below half an ulp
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

// Over float's whole exponent range (radius, distance, direction length and place drawn
// independently, log-uniform; tests/unit/chapters/03_algebraic_vs_geometric/tangency.hpp): hit or
// miss as binary128 says except within rounding of tangency, and robust's bits wherever robust has
// no overflow or underflow, except where robust's hit or miss is the wrong one (only for spheres
// decided by the moment).
TEST_CASE("robust_scaled in float over the whole exponent range: binary128's hit or miss, robust's bits")
{
    using namespace raystep::tangency;
    Random random(20260101);
    int inputs = 0, hits = 0, misses = 0, far_hits = 0, far_misses = 0, allowed = 0;
    int unrepresentable = 0, compared = 0, robust_wrong = 0;
    for (int i = 0; i < 200000; ++i) {
        const Case k = wide_case(random, i % 2 == 0);
        if (!finite_in_float(k)) continue;
        ++inputs;
        const raystep::Reference ref = reference_intersect(k);
        if (!t_representable(ref)) {
            ++unrepresentable;
            continue;
        }
        const vec3 o(k.origin), d(k.direction), c(k.centre);
        const float r = static_cast<float>(k.radius);
        const std::optional<float> got = intersect_robust_scaled(o, d, c, r);
        CAPTURE(describe(k));
        const Tangency t = tangency_of(k);
        if (got.has_value() != ref.hit) {
            CHECK(quad_abs(t.distance - quad(k.radius)) <= t.margin);
            CHECK_FALSE(t.far);  // a far sphere is the moment's to decide, exact far below S
            ++allowed;
            continue;
        }
        ref.hit ? ++hits : ++misses;
        if (t.far) ref.hit ? ++far_hits : ++far_misses;
        if (!robust_untroubled(k)) continue;
        ++compared;
        const std::optional<float> robust = intersect_robust(o, d, c, r);
        if (robust.has_value() != got.has_value()) {
            CHECK(t.maybe_far);  // robust is the one that is wrong
            ++robust_wrong;
        } else if (got) {
            CHECK(std::bit_cast<std::uint32_t>(*got) == std::bit_cast<std::uint32_t>(*robust));
        }
    }
    MESSAGE("inputs " << inputs << ": hits " << hits << " (far " << far_hits << "), misses " << misses
            << " (far " << far_misses << "), allowed within rounding of tangency " << allowed
            << ", t past float's range " << unrepresentable << "; robust's bits compared " << compared
            << ", robust wrong there " << robust_wrong);
    CHECK(inputs > 150000);
    CHECK(hits > 50000);
    CHECK(far_hits > 5000);    // rays through a far speck of a sphere...
    CHECK(far_misses > 5000);  // ...and rays just beside one
    CHECK(allowed < inputs / 200);
    CHECK(compared > 3000);
}
