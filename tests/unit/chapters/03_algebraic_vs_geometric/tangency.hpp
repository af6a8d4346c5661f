// Rays over float's whole exponent range, and what "within rounding of tangency" means for them:
// the property test of robust_scaled
// (tests/unit/chapters/03_algebraic_vs_geometric/test_robust_scaled.cpp) allows a hit or miss that
// differs from the binary128 reference only there, and counts how often it did.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "chapters/03_algebraic_vs_geometric/families_lab.hpp"
#include "chapters/03_algebraic_vs_geometric/judging_lab.hpp"
#include "chapters/03_algebraic_vs_geometric/reference.hpp"
#include "common/maths/random.hpp"
#include "common/maths/vec.hpp"

namespace raystep::tangency {

// 2^e times [1, 2), e uniform over float's exponents, subnormal to largest: log-uniform.
inline double anywhere(Random& random)
{
    return std::ldexp(random.uniform(1.0, 2.0), random.below(277) - 149);
}

// A ray aimed within 1.5 r of the centre, with radius, distance, direction length and the
// scene's place drawn independently. In any direction, or along a coordinate axis with centre,
// origin and aim a few radii apart off it: only such a ray can pass within much less than
// 2^-24 |f| of a float centre.
inline Case wide_case(Random& random, bool along_axis)
{
    const double r = anywhere(random), distance = anywhere(random), length = anywhere(random);
    const double place = anywhere(random);
    if (!along_axis) {
        const dvec3 centre = random.in_ball(place);
        const dvec3 origin = centre + random.unit_vector() * distance;
        const dvec3 aim = centre + random.in_ball(1.5 * r);
        return make_case(origin, glm::normalize(aim - origin) * length, centre, r);
    }
    const int axis = random.below(3);
    dvec3 centre = random.in_ball(2.0 * r);
    centre[axis] = random.uniform(-1.0, 1.0) * place;
    dvec3 origin = centre + random.in_ball(2.0 * r);
    origin[axis] = centre[axis] + (random.below(2) ? distance : -distance);
    dvec3 aim = centre + random.in_ball(1.5 * r);
    aim[axis] = centre[axis];
    return make_case(origin, glm::normalize(aim - origin) * length, centre, r);
}

inline bool finite_in_float(Case k)
{
    for (int i = 0; i < 10; ++i)
        if (!std::isfinite(static_cast<float>(*input_slot(k, i)))) return false;
    return true;
}

// One float ulp of v (of 0, the smallest subnormal), in binary128.
inline quad float_ulp(double v)
{
    const float x = std::fabs(static_cast<float>(v));
    const float up = std::nextafter(x, INFINITY);
    return std::isfinite(up) ? quad(up) - quad(x) : quad(x) - quad(std::nextafter(x, 0.0f));
}

// Within rounding of tangency: the ray's distance from the centre, |f_perp| (from the moment
// f x d of the float inputs, exact in binary128), differs from r by at most `margin`, where
//   margin = 4 S,  S = ulp(r) + sum_i |n_i| (ulp(o_i) + ulp(c_i) + ulp(f_i) + |t_mid| ulp(d_i))
// is how far |f_perp| - r moves, to first order, when each input, and f = o - c as float
// rounds it, moves by one ulp of its own value (n = f_perp / |f_perp|). For a sphere nearer than
// 2^28 radii (r >= 2^-28 max |f_i|) robust_scaled may take robust's steps, whose
// f_perp = f - (b'/a) d also carries the rounding of b'/a along the ray, at most
// e = 8 u sum |f_i d_i| / |d| (u = 2^-24); that lengthens |f_perp| and can turn a hit within
// e^2 / r of the rim into a miss, so there margin = 4 S + e^2 / r.
struct Tangency {
    quad distance = 0, margin = 0;
    bool far = false;       // r < 2^-28 max |f_i|: surely decided from the moment
    bool maybe_far = false; // r < 2^-25 max |f_i|: perhaps decided from the moment
};

inline Tangency tangency_of(const Case& k)
{
    quad f[3], d[3], f_float[3], a = 0, fd = 0, along = 0, f_max = 0;
    for (int i = 0; i < 3; ++i) {
        f[i] = quad(k.origin[i]) - quad(k.centre[i]);
        f_float[i] = static_cast<float>(k.origin[i]) - static_cast<float>(k.centre[i]);
        d[i] = k.direction[i];
        a += d[i] * d[i];
        fd += f[i] * d[i];
        along += quad_abs(f[i] * d[i]);
        f_max = std::max(f_max, quad_abs(f[i]));
    }
    const quad g[3] = {f[1] * d[2] - f[2] * d[1], f[2] * d[0] - f[0] * d[2],
                       f[0] * d[1] - f[1] * d[0]};  // the moment f x d
    const quad perp[3] = {(d[1] * g[2] - d[2] * g[1]) / a, (d[2] * g[0] - d[0] * g[2]) / a,
                          (d[0] * g[1] - d[1] * g[0]) / a};  // d x (f x d) / a = f_perp
    Tangency out;
    out.distance = sqrtq((g[0] * g[0] + g[1] * g[1] + g[2] * g[2]) / a);
    const quad t_mid = quad_abs(fd / a);
    quad s = float_ulp(k.radius);
    for (int i = 0; i < 3; ++i) {
        const quad n = out.distance > 0 ? quad_abs(perp[i]) / out.distance : 1;
        s += n * (float_ulp(k.origin[i]) + float_ulp(k.centre[i]) + float_ulp(double(f_float[i])) +
                  t_mid * float_ulp(k.direction[i]));
    }
    const quad r = k.radius;
    out.margin = 4 * s;
    out.far = r < f_max * quad(0x1p-28);
    out.maybe_far = r < f_max * quad(0x1p-25);
    if (!out.far) {
        const quad e = 8 * quad(0x1p-24) * along / sqrtq(a);
        out.margin += e * e / r;
    }
    return out;
}

// A hit at a t past float's range, or below its smallest number, has no float answer.
inline bool t_representable(const raystep::Reference& ref)
{
    return !ref.hit || (ref.t <= quad(std::numeric_limits<float>::max()) &&
                        ref.t >= quad(std::numeric_limits<float>::denorm_min()));
}

// Where robust has no overflow or underflow: r, |f|, |d|, every non-zero component of f and d,
// and what robust forms of them (a = |d|^2, b' ~ |f| |d|, a r^2, the roots ~ |f| / |d| and
// r / |d|) within 2^+-50, so that no product of two or four of them leaves 2^+-100.
inline bool robust_untroubled(const Case& k)
{
    const vec3 f_float = vec3(k.origin) - vec3(k.centre), d_float(k.direction);
    const double f = glm::length(dvec3(f_float)), dl = glm::length(dvec3(d_float));
    const double r = static_cast<float>(k.radius);
    const auto inside = [](double x) { return x >= 0x1p-50 && x <= 0x1p50; };
    for (int i = 0; i < 3; ++i)
        for (const float x : {f_float[i], d_float[i]})
            if (x != 0 && !inside(std::fabs(double(x)))) return false;
    for (const double x : {f, r, dl, f * dl, r * dl, f / dl, r / dl})
        if (!inside(x)) return false;
    return true;
}

}  // namespace raystep::tangency
