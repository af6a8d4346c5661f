// The precision lab: the case families, the reference answer and its 1-ulp sensitivity for
// every case, and each method's error against it. docs/03-algebraic-vs-geometric.md reads
// the table this builds.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "chapters/02_closest_hit/closest_hit.hpp"
#include "chapters/03_algebraic_vs_geometric/cases.hpp"
#include "chapters/03_algebraic_vs_geometric/reference.hpp"
#include "chapters/03_algebraic_vs_geometric/variants.hpp"
#include "common/camera/camera.hpp"
#include "common/maths/random.hpp"
#include "common/shell/timing.hpp"

namespace raystep {

// Every generated input is a float: the float methods see exactly what the double ones and
// the reference see.
// The volatile matters: g++ 12 at -O3 (its SLP vectorizer) turned the round trip
// double -> float -> double of three neighbouring values into nothing, so the cases were not
// float at all and differed between -O2 and -O3. A volatile float cannot be optimized away.
inline double to_float(double v)
{
    const volatile float rounded = static_cast<float>(v);
    return static_cast<double>(rounded);
}
inline dvec3 to_float(const dvec3& v) { return {to_float(v.x), to_float(v.y), to_float(v.z)}; }

inline Case make_case(dvec3 origin, dvec3 direction, dvec3 center, double radius, double tmin = 0)
{
    Case c;
    c.origin = to_float(origin);
    c.direction = to_float(direction);
    c.center = to_float(center);
    c.radius = to_float(radius);
    c.tmin = to_float(tmin);
    return c;
}

// A ray from `origin` aimed at a random point within `spread` radii of the sphere's centre:
// some hit, some miss, some graze.
inline Case aimed_case(Random& rng, dvec3 origin, dvec3 center, double radius, double spread,
                       double tmin = 0)
{
    const dvec3 aim = center + rng.in_ball(spread * radius);
    return make_case(origin, glm::normalize(aim - origin), center, radius, tmin);
}

// ---- The reference for a case, and how much it moves when one input moves by one ulp.
struct LabCase {
    Case input;
    Reference ref;
    bool fragile = false;       // some 1-ulp change of one input flips hit <-> miss, or
                                // near <-> far root
    double sensitivity = 0.0;   // largest relative change of t under those changes
    quad t_low = 0, t_high = 0; // the range of t over the changed inputs that still hit
};

inline double* input_slot(Case& c, int i)
{
    switch (i) {
    case 0: return &c.origin.x;    case 1: return &c.origin.y;    case 2: return &c.origin.z;
    case 3: return &c.direction.x; case 4: return &c.direction.y; case 5: return &c.direction.z;
    case 6: return &c.center.x;    case 7: return &c.center.y;    case 8: return &c.center.z;
    default: return &c.radius;
    }
}

//! region sensitivity
inline LabCase with_reference(const Case& input)
{
    LabCase lab;
    lab.input = input;
    lab.ref = reference_intersect(input);
    lab.t_low = lab.t_high = lab.ref.t;
    bool have_range = lab.ref.hit;
    for (int i = 0; i < 10; ++i) {
        for (float towards : {-INFINITY, INFINITY}) {
            Case moved = input;
            double* v = input_slot(moved, i);
            if (!std::isfinite(*v)) continue;  // infinity and NaN have no neighbours
            const float next = std::nextafter(static_cast<float>(*v), towards);
            if (!std::isfinite(next)) continue;
            *v = next;
            const Reference r = reference_intersect(moved);
            if (r.hit != lab.ref.hit || r.root != lab.ref.root) lab.fragile = true;
            if (!r.hit) continue;
            if (!have_range) {  // a miss with moved inputs that hit: their range alone
                lab.t_low = lab.t_high = r.t;
                have_range = true;
            }
            lab.t_low = std::min(lab.t_low, r.t);
            lab.t_high = std::max(lab.t_high, r.t);
            if (lab.ref.hit && lab.ref.t != 0)
                lab.sensitivity = std::max(
                    lab.sensitivity, static_cast<double>(quad_abs((r.t - lab.ref.t) / lab.ref.t)));
        }
    }
    return lab;
}
//! endregion

// ---- The case families (issue 3's list, generated seeded, sized to run in well under a
// second together).
struct Family {
    std::string name;
    std::string what;
    std::vector<LabCase> cases;
};

inline Family make_family(std::string name, std::string what, const std::vector<Case>& inputs)
{
    Family f{std::move(name), std::move(what), {}};
    f.cases.reserve(inputs.size());
    for (const Case& c : inputs) f.cases.push_back(with_reference(c));
    return f;
}

// r = 1 seen from distances spread log-uniformly over [near, far]: the far-sphere failure.
inline std::vector<Case> far_unit_cases(double near, double far, int n, std::uint64_t seed)
{
    Random rng(seed);
    std::vector<Case> cases;
    for (int i = 0; i < n; ++i) {
        const dvec3 center = rng.in_ball(10.0);
        const double distance = rng.log_uniform(near, far);
        cases.push_back(aimed_case(rng, center + distance * rng.unit_vector(), center, 1.0, 1.5));
    }
    return cases;
}

// The origin inside spheres of radius 1, 1e3 and 1e6, and exactly at the centre.
inline std::vector<Case> inside_cases(int n, std::uint64_t seed)
{
    Random rng(seed);
    std::vector<Case> cases;
    const double radii[] = {1.0, 1e3, 1e6};
    for (int i = 0; i < n; ++i) {
        const double r = radii[i % 3];
        const dvec3 center = rng.in_ball(2.0 * r);
        const dvec3 origin = i % 4 == 0 ? center : center + rng.in_ball(0.9 * r);
        cases.push_back(make_case(origin, rng.unit_vector(), center, r));
    }
    return cases;
}

// The chapter-02 scene's camera rays, aimed at its spheres; optionally moved far away and
// with a direction of length `length`.
inline std::vector<Case> scene_cases(int n, std::uint64_t seed, double shift = 0.0,
                                     double length = 1.0)
{
    Random rng(seed);
    const FlatScene scene = chapter02_scene();
    const Camera camera;
    std::vector<Case> cases;
    const dvec3 offset(shift, shift, shift);
    for (int i = 0; i < n; ++i) {
        const Sphere& s = scene.spheres[static_cast<std::size_t>(rng.below(5))];  // the visible five
        const dvec3 eye = dvec3(camera.eye);
        const dvec3 center = dvec3(s.center);
        const dvec3 aim = center + rng.in_ball(1.3 * static_cast<double>(s.radius));
        const dvec3 d = glm::normalize(to_float(aim - eye)) * length;
        cases.push_back(make_case(eye + offset, d, center + offset, s.radius));
    }
    return cases;
}

inline std::vector<Family> make_families(std::uint64_t seed = 3)
{
    std::vector<Family> families;
    auto add = [&](std::string name, std::string what, const std::vector<Case>& inputs) {
        families.push_back(make_family(std::move(name), std::move(what), inputs));
    };

    add("scene", "chapter-02 scene rays", scene_cases(600, seed + 1));
    add("far_unit", "r = 1 at 1e2 .. 1e7", far_unit_cases(1e2, 1e7, 600, seed + 2));

    {  // RTG fig. 7-3: an orthographic view of a unit sphere at 100 .. 4100
        Random rng(seed + 3);
        std::vector<Case> v;
        const double distances[] = {100, 200, 2000, 4100};
        for (int i = 0; i < 600; ++i) {
            const double x = rng.uniform(-1.2, 1.2);
            const double y = rng.uniform(-1.2, 1.2);
            v.push_back(make_case({x, y, -distances[i % 4]}, {0, 0, 1}, {0, 0, 0}, 1.0));
        }
        add("rtg_ortho", "RTG 7-3: r = 1 at 100 .. 4100, parallel rays", v);
    }
    {  // tiny spheres: r = 1e-3 at 1e3, r = 1e-6 at 1 and 1e-2
        Random rng(seed + 4);
        std::vector<Case> v;
        const double setups[3][2] = {{1e-3, 1e3}, {1e-6, 1.0}, {1e-6, 1e-2}};
        for (int i = 0; i < 600; ++i) {
            const double r = setups[i % 3][0], distance = setups[i % 3][1];
            const dvec3 center = rng.in_ball(1.0);
            v.push_back(aimed_case(rng, center + distance * rng.unit_vector(), center, r, 1.5));
        }
        add("tiny", "r = 1e-3 at 1e3, r = 1e-6 at 1 and 1e-2", v);
    }
    {  // a huge sphere as the ground: R = 1e3 .. 1e7, the eye 0.1 .. 10 above it
        Random rng(seed + 5);
        std::vector<Case> v;
        for (int i = 0; i < 600; ++i) {
            const double R = rng.log_uniform(1e3, 1e7), h = rng.log_uniform(0.1, 10.0);
            const double elevation = rng.uniform(-0.6, 0.02), azimuth = rng.uniform(0, 6.283185307179586);
            const dvec3 d(std::cos(elevation) * std::cos(azimuth), std::sin(elevation),
                          std::cos(elevation) * std::sin(azimuth));
            const double x = rng.uniform(-10, 10);
            const double z = rng.uniform(-10, 10);
            v.push_back(make_case({x, h, z}, d, {0, -R, 0}, R));
        }
        add("ground", "R = 1e3 .. 1e7 as ground, eye 0.1 .. 10 up", v);
    }
    {  // grazing (the ray passes 1e-2 .. 1e-7 radii inside or outside the rim) and tangent
        Random rng(seed + 6);
        std::vector<Case> v;
        for (int i = 0; i < 500; ++i) {
            const double r = rng.log_uniform(0.1, 100.0);
            if (i % 5 == 0) {  // exactly tangent in float: a 3-4-5 triangle scaled by 2^k
                const double scale = std::ldexp(1.0, rng.below(10) - 5);
                v.push_back(make_case({3 * scale, 4 * scale, -20 * scale}, {0, 0, 1}, {0, 0, 0}, 5 * scale));
                continue;
            }
            const double sign = rng.below(2) ? 1 : -1;
            const double offset = sign * rng.log_uniform(1e-7, 1e-2);
            const dvec3 center = rng.in_ball(10.0);
            const dvec3 d = rng.unit_vector();
            dvec3 side = glm::normalize(glm::cross(d, rng.unit_vector()));
            const dvec3 origin = center + side * (r * (1 + offset)) - d * (5.0 * r);
            v.push_back(make_case(origin, d, center, r));
        }
        add("grazing", "grazing and exactly tangent rays", v);
    }
    {  // origins on, just outside and just inside the surface; tmin 0 and 1e-3
        Random rng(seed + 7);
        std::vector<Case> v;
        for (int i = 0; i < 600; ++i) {
            const double r = rng.log_uniform(0.5, 50.0);
            const dvec3 center = rng.in_ball(10.0);
            const dvec3 normal = rng.unit_vector();
            const double where[3] = {0.0, 1e-5, -1e-5};  // on, outside, inside (relative)
            const dvec3 origin = center + normal * (r * (1 + where[i % 3]));
            const double tmin = (i / 3) % 2 ? 1e-3 : 0.0;
            v.push_back(make_case(origin, rng.unit_vector(), center, r, tmin));
        }
        add("surface", "origin on/near the surface, tmin 0 and 1e-3", v);
    }
    add("inside", "origin inside (r = 1, 1e3, 1e6) or at the centre", inside_cases(600, seed + 8));
    {  // the sphere behind the origin: outside it and moving away
        Random rng(seed + 9);
        std::vector<Case> v;
        for (int i = 0; i < 400; ++i) {
            const double r = rng.log_uniform(0.1, 100.0);
            const dvec3 center = rng.in_ball(10.0);
            const dvec3 away = rng.unit_vector();
            const dvec3 origin = center + away * (r * rng.log_uniform(1.001, 100.0));
            dvec3 d = rng.unit_vector();
            if (glm::dot(d, center - origin) > 0) d = -d;
            v.push_back(make_case(origin, d, center, r));
        }
        add("behind", "sphere behind the origin", v);
    }
    {
        std::vector<Case> v = scene_cases(300, seed + 10, 0.0, 1e-3);
        const std::vector<Case> w = scene_cases(300, seed + 11, 0.0, 1e3);
        v.insert(v.end(), w.begin(), w.end());
        add("non_unit", "scene rays with |d| = 1e-3 and 1e3", v);
    }
    {
        std::vector<Case> v = scene_cases(300, seed + 12, 1e5);
        const std::vector<Case> w = scene_cases(300, seed + 13, 1e7);
        v.insert(v.end(), w.begin(), w.end());
        add("translated", "scene moved by 1e5 and 1e7", v);
    }
    {  // squares that overflow (> 3.4e38) or underflow (< 1.2e-38) in float
        Random rng(seed + 14);
        std::vector<Case> v;
        const double scales[] = {1e-25, 1e-21, 1e20, 1e25};
        for (int i = 0; i < 400; ++i) {
            const double s = scales[i % 4];
            const dvec3 center = rng.in_ball(10.0 * s);
            if (i % 8 < 4) {  // everything scaled
                v.push_back(aimed_case(rng, center + rng.unit_vector() * (20.0 * s), center, s, 1.5));
            } else {  // a unit scene seen along a direction of length s
                Case c = aimed_case(rng, rng.unit_vector() * 20.0, {0, 0, 0}, 1.0, 1.5);
                c.direction = to_float(c.direction * s);
                v.push_back(c);
            }
        }
        add("extreme", "squares overflow/underflow float", v);
    }
    {  // zero, NaN and infinite inputs, one at a time, in the textbook setting
        std::vector<Case> v;
        const double values[] = {0.0, -0.0, NAN, INFINITY, -INFINITY};
        const Case base = make_case({0, 0, -5}, {0, 0, 1}, {0, 0, 0}, 1.0);
        for (int i = 0; i < 10; ++i)
            for (double value : values) {
                Case c = base;
                *input_slot(c, i) = value;
                v.push_back(c);
            }
        Case zero = base;
        zero.direction = dvec3(0.0);
        v.push_back(zero);
        for (double value : {NAN, INFINITY, -INFINITY}) {
            Case c = base;
            c.tmin = value;
            v.push_back(c);
        }
        add("special", "zero, NaN and infinite inputs", v);
    }
    return families;
}

// ---- Judging one answer.
template <typename T>
double ulp_of(quad x)
{
    const T v = static_cast<T>(quad_abs(x));
    if (!std::isfinite(v)) return std::numeric_limits<double>::infinity();
    return static_cast<double>(std::nextafter(v, std::numeric_limits<T>::infinity()) - v);
}

struct Verdict {
    bool wrong = false;     // misclassified, a non-finite hit, or a t outside what 1 ulp allows
    bool measured = false;  // a non-fragile case both call a hit: its error counts
    double relative = 0.0;  // |t - t_ref| / t_ref
    double ulps = 0.0;      // |t - t_ref| in units of the last place of T at t_ref
};

//! region judge
template <typename T>
Verdict judge(const LabCase& lab, std::optional<T> t)
{
    Verdict v;
    if (t && !std::isfinite(*t)) {
        v.wrong = true;  // never acceptable
        return v;
    }
    if (!lab.fragile) {
        if (t.has_value() != lab.ref.hit) {
            v.wrong = true;
            return v;
        }
        if (!t) return v;
        const quad error = quad_abs(quad(*t) - lab.ref.t);
        v.measured = true;
        v.relative = lab.ref.t != 0 ? static_cast<double>(error / quad_abs(lab.ref.t))
                                    : static_cast<double>(error);
        v.ulps = static_cast<double>(error) / ulp_of<T>(lab.ref.t);
        return v;
    }
    // A fragile case: hit or miss are both answers for inputs within 1 ulp. A hit must lie in
    // the range of t those inputs give, widened by half that range and 4 ulps of T (the
    // method's own roundings).
    if (t) {
        const quad slack = (lab.t_high - lab.t_low) / 2 + 4 * quad(ulp_of<T>(lab.t_high));
        v.wrong = quad(*t) < lab.t_low - slack || quad(*t) > lab.t_high + slack;
    }
    return v;
}
//! endregion

// ---- One method x precision over one family: error figures and run time.
struct Row {
    std::string family;
    std::string method;
    std::string precision;
    int cases = 0;
    int fragile = 0;
    int wrong = 0;
    int measured = 0;
    double median_relative = 0.0;
    double max_relative = 0.0;
    double median_ulps = 0.0;
    double ns_per_call = 0.0;
    double wrong_share() const { return cases ? static_cast<double>(wrong) / cases : 0.0; }
};

template <typename T>
struct Inputs {
    std::vector<vec3_t<T>> origin, direction, center;
    std::vector<T> radius, tmin;
};

template <typename T>
Inputs<T> inputs_in(const Family& family)
{
    Inputs<T> in;
    for (const LabCase& lab : family.cases) {
        const Case& c = lab.input;
        in.origin.push_back(vec3_t<T>(c.origin));
        in.direction.push_back(vec3_t<T>(c.direction));
        in.center.push_back(vec3_t<T>(c.center));
        in.radius.push_back(static_cast<T>(c.radius));
        in.tmin.push_back(static_cast<T>(c.tmin));
    }
    return in;
}

// One timed pass: the method called `repeats` times on every case of the family, in ns per
// call. The sum of the results keeps the compiler from dropping the calls.
template <typename T, int M>
double time_pass(const Inputs<T>& in, int repeats)
{
    const std::size_t n = in.radius.size();
    T sum = 0;
    const Stopwatch watch;
    for (int rep = 0; rep < repeats; ++rep)
        for (std::size_t i = 0; i < n; ++i) {
            const std::optional<T> t =
                intersect_with<T, M>(in.origin[i], in.direction[i], in.center[i], in.radius[i], in.tmin[i]);
            sum += t ? *t : T(1);
        }
    const double ns = watch.elapsed_ms() * 1e6 / (static_cast<double>(repeats) * static_cast<double>(n));
    volatile T sink = sum;
    static_cast<void>(sink);
    return ns;
}

template <typename T, int M>
Row evaluate(const Family& family)
{
    Row row;
    row.family = family.name;
    row.method = std::string(kMethodNames[M]);
    row.precision = sizeof(T) == sizeof(float) ? "float" : "double";
    const Inputs<T> in = inputs_in<T>(family);
    std::vector<double> relative, ulps;
    for (std::size_t i = 0; i < family.cases.size(); ++i) {
        const LabCase& lab = family.cases[i];
        const Verdict v = judge<T>(lab, intersect_with<T, M>(in.origin[i], in.direction[i],
                                                            in.center[i], in.radius[i], in.tmin[i]));
        ++row.cases;
        row.fragile += lab.fragile;
        row.wrong += v.wrong;
        if (v.measured) {
            relative.push_back(v.relative);
            ulps.push_back(v.ulps);
        }
    }
    row.measured = static_cast<int>(relative.size());
    if (!relative.empty()) {
        row.median_relative = median(relative);
        row.max_relative = *std::max_element(relative.begin(), relative.end());
        row.median_ulps = median(ulps);
    }
    return row;
}

template <typename T>
void evaluate_all(const Family& family, std::vector<Row>& rows)
{
    rows.push_back(evaluate<T, kAlgebraic>(family));
    rows.push_back(evaluate<T, kHalfB>(family));
    rows.push_back(evaluate<T, kGeometric>(family));
    rows.push_back(evaluate<T, kPerpDiscriminant>(family));
    rows.push_back(evaluate<T, kRobust>(family));
}

// ns per call for the ten rows of one family (`rows` points at its five float rows, then
// its five double rows): the median of `passes` passes of about 20,000 calls each. The
// passes take turns between the methods, so a slow moment of a shared machine falls on all
// of them alike rather than on whichever ran then.
inline void time_family(const Family& family, int passes, Row* rows)
{
    const Inputs<float> f = inputs_in<float>(family);
    const Inputs<double> d = inputs_in<double>(family);
    const int repeats = static_cast<int>(std::max<std::size_t>(1, 20000 / std::max<std::size_t>(1, family.cases.size())));
    std::vector<std::vector<double>> ns(std::size_t{2} * kMethodCount);
    for (int p = 0; p < passes; ++p) {
        ns[0].push_back(time_pass<float, kAlgebraic>(f, repeats));
        ns[1].push_back(time_pass<float, kHalfB>(f, repeats));
        ns[2].push_back(time_pass<float, kGeometric>(f, repeats));
        ns[3].push_back(time_pass<float, kPerpDiscriminant>(f, repeats));
        ns[4].push_back(time_pass<float, kRobust>(f, repeats));
        ns[5].push_back(time_pass<double, kAlgebraic>(d, repeats));
        ns[6].push_back(time_pass<double, kHalfB>(d, repeats));
        ns[7].push_back(time_pass<double, kGeometric>(d, repeats));
        ns[8].push_back(time_pass<double, kPerpDiscriminant>(d, repeats));
        ns[9].push_back(time_pass<double, kRobust>(d, repeats));
    }
    for (int k = 0; k < 2 * kMethodCount; ++k) rows[k].ns_per_call = median(ns[static_cast<std::size_t>(k)]);
}

// Every family x method x precision; passes = 0 skips the timing (the tests).
inline std::vector<Row> run_lab(const std::vector<Family>& families, int passes)
{
    std::vector<Row> rows;
    for (const Family& family : families) {
        if (family.cases.empty()) continue;
        const std::size_t first = rows.size();
        evaluate_all<float>(family, rows);
        evaluate_all<double>(family, rows);
        if (passes > 0) time_family(family, passes, &rows[first]);
    }
    return rows;
}

}  // namespace raystep
