// Judging the methods: the reference answer for a case and how far it moves when one input
// moves by one ulp (its sensitivity), whether a method's answer is right, and its error
// figures over a family. docs/03-appendix-lab.md explains both.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "chapters/03_algebraic_vs_geometric/cases.hpp"
#include "chapters/03_algebraic_vs_geometric/reference.hpp"
#include "common/maths/vec.hpp"
#include "common/shell/report.hpp"

namespace raystep {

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
    case 6: return &c.centre.x;    case 7: return &c.centre.y;    case 8: return &c.centre.z;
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

// ---- One method x precision over one family: error figures (the run time is filled in by
// the timing, timing_lab.hpp).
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
    std::vector<vec3_t<T>> origin, direction, centre;
    std::vector<T> radius, tmin;
};

template <typename T>
Inputs<T> inputs_in(const std::vector<LabCase>& cases)
{
    Inputs<T> in;
    for (const LabCase& lab : cases) {
        const Case& c = lab.input;
        in.origin.push_back(vec3_t<T>(c.origin));
        in.direction.push_back(vec3_t<T>(c.direction));
        in.centre.push_back(vec3_t<T>(c.centre));
        in.radius.push_back(static_cast<T>(c.radius));
        in.tmin.push_back(static_cast<T>(c.tmin));
    }
    return in;
}

// The error figures of one method (its place `index` in the list, its call `intersect`) in
// precision T over one family.
template <typename T, typename Call>
Row evaluate(const std::vector<LabCase>& cases, const Inputs<T>& in, std::string_view method,
             const Call& intersect)
{
    Row row;
    row.method = std::string(method);
    row.precision = sizeof(T) == sizeof(float) ? "float" : "double";
    std::vector<double> relative, ulps;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const LabCase& lab = cases[i];
        const Verdict v = judge<T>(lab, intersect(in.origin[i], in.direction[i], in.centre[i],
                                                  in.radius[i], in.tmin[i]));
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

}  // namespace raystep
