// Chapter 03: the six ray-sphere intersections against the binary128 reference, and the
// lesson in numbers: far from a small sphere the textbook forms misclassify rays, the robust
// form does not. Tolerances are error bounds from each case's 1-ulp sensitivity.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "chapters/03_algebraic_vs_geometric/cases_lab.hpp"
#include "chapters/03_algebraic_vs_geometric/precision_lab.hpp"

using namespace raystep;

namespace {

template <typename T>
std::optional<T> run(int method, const Case& c)
{
    return intersect_with<T>(method, vec3_t<T>(c.origin), vec3_t<T>(c.direction), vec3_t<T>(c.centre),
                             static_cast<T>(c.radius), static_cast<T>(c.tmin));
}

Case textbook(double oy, double oz)
{
    return make_case({0, oy, oz}, {0, 0, 1}, {0, 0, 0}, 1.0);
}

template <typename T>
void check_textbook(int method)
{
    CAPTURE(kMethodNames[static_cast<std::size_t>(method)]);
    CAPTURE(sizeof(T));
    // Every input and every intermediate is a small whole number here: the answers are exact.
    const std::optional<T> through = run<T>(method, textbook(0, -5));  // roots 4 and 6
    REQUIRE(through);
    CHECK(*through == T(4));
    const std::optional<T> tangent = run<T>(method, textbook(1, -5));  // a double root at 5
    REQUIRE(tangent);
    CHECK(*tangent == T(5));
    CHECK_FALSE(run<T>(method, textbook(2, -5)));  // passes 1 above the sphere
    const std::optional<T> inside = run<T>(method, textbook(0, 0));  // roots -1 and 1
    REQUIRE(inside);
    CHECK(*inside == T(1));
    CHECK_FALSE(run<T>(method, textbook(0, 5)));  // the sphere is behind: roots -6 and -4
}

// The error bound for a backward-stable method: its answer is the exact one for inputs moved
// by a few ulps each, so its error is at most a few times the 1-ulp sensitivity, plus the
// rounding of t itself. The robust form rounds each input's contribution at most about four
// times (f, b', f_perp, the discriminant); kInputUlps = 8 is twice that.
constexpr double kInputUlps = 8.0;

template <typename T>
double bound(const LabCase& lab)
{
    const double u = std::numeric_limits<T>::epsilon();
    return kInputUlps * lab.sensitivity + 2.0 * u;
}

}  // namespace

TEST_CASE("the textbook cases, for every method in float and in double")
{
    for (int m = 0; m < kMethodCount; ++m) {
        check_textbook<float>(m);
        check_textbook<double>(m);
    }
}

TEST_CASE("the reference gives the textbook answers, and the right root")
{
    const Reference through = reference_intersect(textbook(0, -5));
    CHECK(through.hit);
    CHECK(static_cast<double>(through.t) == 4.0);
    CHECK(through.root == 0);
    const Reference inside = reference_intersect(textbook(0, 0));
    CHECK(inside.hit);
    CHECK(static_cast<double>(inside.t) == 1.0);
    CHECK(inside.root == 1);
    CHECK_FALSE(reference_intersect(textbook(2, -5)).hit);
    CHECK_FALSE(reference_intersect(textbook(0, 5)).hit);
    // tmin beyond the near root: the far one; beyond both: nothing.
    Case c = textbook(0, -5);
    c.tmin = 4.5;
    CHECK(static_cast<double>(reference_intersect(c).t) == 6.0);
    c.tmin = 6.0;
    CHECK_FALSE(reference_intersect(c).hit);
}

TEST_CASE("fragile cases: an exactly tangent ray flips with one ulp, a central one does not")
{
    CHECK(with_reference(textbook(1, -5)).fragile);
    const LabCase central = with_reference(textbook(0.25, -5));
    CHECK_FALSE(central.fragile);
    // Moving oz by one ulp (2^-21 at 5) moves t by the same amount: relative 2^-21 / t.
    CHECK(central.sensitivity > 0.0);
    CHECK(central.sensitivity < 1e-6);
}

TEST_CASE("RTG's setting: at distance 4100 the textbook float discriminant rounds to 0")
{
    // C = 4100^2 - 1 = 16,809,999 needs 25 bits; float rounds it to 4100^2, so B^2 - 4AC = 0
    // and the ray through the centre is reported tangent at 4100 instead of hitting at 4099.
    const Case c = make_case({0, 0, -4100}, {0, 0, 1}, {0, 0, 0}, 1.0);
    const std::optional<float> textbook_float = run<float>(kAlgebraic, c);
    const std::optional<float> robust_float = run<float>(kRobust, c);
    const std::optional<double> textbook_double = run<double>(kAlgebraic, c);
    REQUIRE(textbook_float);
    REQUIRE(robust_float);
    REQUIRE(textbook_double);
    CHECK(*textbook_float == 4100.0f);
    CHECK(*robust_float == 4099.0f);
    CHECK(*textbook_double == 4099.0);
}

TEST_CASE("r = 1 at 2e3 .. 1e6 in float: robust keeps every ray right, the textbook forms do not")
{
    const Family far = make_family("far", "r = 1 at 2e3 .. 1e6", far_unit_cases(2e3, 1e6, 800, 17));
    int robust_wrong = 0, algebraic_wrong = 0, geometric_wrong = 0, measured = 0;
    for (const LabCase& lab : far.cases) {
        const Verdict robust = judge<float>(lab, run<float>(kRobust, lab.input));
        robust_wrong += robust.wrong;
        algebraic_wrong += judge<float>(lab, run<float>(kAlgebraic, lab.input)).wrong;
        geometric_wrong += judge<float>(lab, run<float>(kGeometric, lab.input)).wrong;
        if (!robust.measured) continue;
        ++measured;
        CAPTURE(lab.sensitivity);
        // The bound from this ray's own sensitivity; and a flat 1e-6 (the chapter's promise), which holds
        // too (the bound exceeds it only for rays that pass within a few % of the rim).
        CHECK(robust.relative <= bound<float>(lab));
        CHECK(robust.relative <= 1e-6);
    }
    const double n = static_cast<double>(far.cases.size());
    CHECK(robust_wrong == 0);
    CHECK(algebraic_wrong / n >= 0.05);
    CHECK(geometric_wrong / n >= 0.05);
    CHECK(measured > 200);  // enough hits to mean something
}

TEST_CASE("origin inside (r = 1, 1e3, 1e6, and at the centre): every method within 10 ulps")
{
    // From inside, c < 0: the far root adds terms of like sign, nothing cancels, and each
    // method's t is a handful of roundings from the truth. Two bounds, both asserted: the
    // sensitivity-derived one, and a flat 10 ulps of t (the chapter's promise).
    const Family inside = make_family("inside", "inside", inside_cases(300, 23));
    for (const LabCase& lab : inside.cases) {
        REQUIRE_FALSE(lab.fragile);
        REQUIRE(lab.ref.hit);
        for (int m = 0; m < kMethodCount; ++m) {
            CAPTURE(kMethodNames[static_cast<std::size_t>(m)]);
            const Verdict f = judge<float>(lab, run<float>(m, lab.input));
            const Verdict d = judge<double>(lab, run<double>(m, lab.input));
            CHECK_FALSE(f.wrong);
            CHECK_FALSE(d.wrong);
            CHECK(f.relative <= bound<float>(lab));
            CHECK(d.relative <= bound<double>(lab));
            CHECK(f.ulps <= 10.0);
            CHECK(d.ulps <= 10.0);
        }
    }
}

TEST_CASE("special values: NaN and infinite inputs miss; no method ever returns a non-finite hit")
{
    const std::vector<Family> families = make_families();
    int checked = 0;
    for (const Family& family : families) {
        if (family.name != "special" && family.name != "extreme") continue;
        for (const LabCase& lab : family.cases) {
            bool non_finite_input = false;
            for (int i = 0; i < 10; ++i) non_finite_input |= !std::isfinite(*input_slot(const_cast<Case&>(lab.input), i));
            for (int m = 0; m < kMethodCount; ++m) {
                CAPTURE(kMethodNames[static_cast<std::size_t>(m)]);
                const std::optional<float> f = run<float>(m, lab.input);
                const std::optional<double> d = run<double>(m, lab.input);
                if (f) CHECK(std::isfinite(*f));
                if (d) CHECK(std::isfinite(*d));
                if (non_finite_input) {
                    CHECK_FALSE(f);
                    CHECK_FALSE(d);
                }
                ++checked;
            }
        }
    }
    CHECK(checked > 2000);
    // A zero direction is no ray.
    Case zero = textbook(0, -5);
    zero.direction = dvec3(0.0);
    for (int m = 0; m < kMethodCount; ++m) {
        CHECK_FALSE(run<float>(m, zero));
        CHECK_FALSE(run<double>(m, zero));
    }
}

TEST_CASE("the origin on the surface, the ray tangent there: both roots 0, a hit only if tmin < 0")
{
    // b' = 0 and the discriminant is 0, so the robust form's q is 0 (c / q would be 0 / 0).
    Case c = make_case({1, 0, 0}, {0, 1, 0}, {0, 0, 0}, 1.0, -1.0);
    CHECK(reference_intersect(c).hit);
    for (int m = 0; m < kMethodCount; ++m) {
        CAPTURE(kMethodNames[static_cast<std::size_t>(m)]);
        const std::optional<float> f = run<float>(m, c);
        REQUIRE(f);
        CHECK(*f == 0.0f);
        const std::optional<double> d = run<double>(m, c);
        REQUIRE(d);
        CHECK(*d == 0.0);
    }
    c.tmin = 0.0;  // the default: a ray leaving a surface must not hit it again at t = 0
    CHECK_FALSE(reference_intersect(c).hit);
    for (int m = 0; m < kMethodCount; ++m) {
        CHECK_FALSE(run<float>(m, c));
        CHECK_FALSE(run<double>(m, c));
    }
}

TEST_CASE("non-unit directions: t is the parameter of the given d, the same hit point")
{
    for (double length : {1e-3, 1e3}) {
        Case c = textbook(0, -5);
        c.direction = dvec3(0, 0, length);
        for (int m = 0; m < kMethodCount; ++m) {
            CAPTURE(kMethodNames[static_cast<std::size_t>(m)]);
            const std::optional<double> t = run<double>(m, c);
            REQUIRE(t);
            CHECK(*t * length == doctest::Approx(4.0).epsilon(1e-15));
        }
    }
}

TEST_CASE("cases reader: numbers, comments, an optional tmin; a bad line names its number")
{
    std::istringstream good("# a comment\n0 0 -5  0 0 1  0 0 0 1\n\n0 0 0 0 0 1 0 0 0 1 0.5 # tmin\n"
                            "nan 0 0 0 0 1 0 0 0 inf\n");
    const std::vector<Case> cases = read_cases(good, true);  // --special: NaN and inf allowed
    REQUIRE(cases.size() == 3);
    CHECK(cases[0].line == 2);
    CHECK(cases[0].origin.z == -5.0);
    CHECK(cases[0].tmin == 0.0);
    CHECK(cases[1].line == 4);
    CHECK(cases[1].tmin == 0.5);
    CHECK(std::isnan(cases[2].origin.x));

    auto error_of = [](const std::string& text) {
        std::istringstream in(text);
        try {
            read_cases(in);
        } catch (const UsageError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK(error_of("0 0 -5 0 0 1 0 0 0 1\n\n1 2 3\n").rfind("line 3: expected 10 or 11 numbers", 0) == 0);
    CHECK(error_of("0 0 -5 0 0 1 0 0 0 1x\n").rfind("line 1: '1x' is not a number", 0) == 0);
    CHECK(error_of("0 0 -5 0 0 1 0 0 0 1 0 7\n").rfind("line 1: more than 11 numbers", 0) == 0);
    CHECK(error_of("0 0 -5 0 0 1 0 0 0 1e999\n").rfind("line 1: '1e999' is out of range", 0) == 0);
    CHECK(error_of("# only a comment\n") == "no error");
    // Without --special, NaN, infinity and values past float's largest are refused, line named.
    CHECK(error_of("0 0 -5 0 0 1 0 0 0 1\nnan 0 -5 0 0 1 0 0 0 1\n")
              .rfind("line 2: 'nan' is not a finite float", 0) == 0);
    CHECK(error_of("0 0 -5 0 0 -inf 0 0 0 1\n").rfind("line 1: '-inf' is not a finite float", 0) == 0);
    CHECK(error_of("0 0 -5 0 0 1 0 0 0 3.5e38\n").rfind("line 1: '3.5e38' is not a finite float", 0) == 0);
    CHECK(error_of("0 0 -5 0 0 1 0 0 0 3.4e38\n") == "no error");
    // A control character in a word is shown as \xNN (fuzz_cases found byte 0x04 echoed raw).
    CHECK(error_of("\n\n\x04\n") == "line 3: '\\x04' is not a number");
    // A byte-order mark before the first number is skipped, not read as part of it.
    CHECK(error_of("\xEF\xBB\xBF" "0 0 -5 0 0 1 0 0 0 1\n") == "no error");
    // A long word is echoed cut to 40 characters; a runaway line is refused, not held whole.
    CHECK(error_of(std::string(100, 'x') + "\n") == "line 1: '" + std::string(40, 'x') + "...' is not a number");
    CHECK(error_of(std::string(5000, '1') + "\n").rfind("line 1: longer than 4096 characters ('111", 0) == 0);
    // A long comment is skipped, whatever its length.
    CHECK(error_of("0 0 -5 0 0 1 0 0 0 1 # " + std::string(10000, 'c') + "\n") == "no error");
}
