// The reference answer for one case, computed in binary128 (__float128: 113-bit significand)
// from the very same inputs the methods get. docs/03-algebraic-vs-geometric.md explains why it
// can be trusted: most of its steps are exact, and the rest round at 2^-113.
#pragma once

#include <cmath>
#include <initializer_list>
#include <utility>

#include "chapters/03_algebraic_vs_geometric/cases.hpp"

// libquadmath's correctly rounded square root. Declared here rather than by <quadmath.h>,
// which lives in GCC's private include folder where clang++ does not look.
extern "C" __float128 sqrtq(__float128);

namespace raystep {

using quad = __float128;

struct Reference {
    bool hit = false;
    quad t = 0;    // the hit's ray parameter; 0 on a miss
    int root = 0;  // which root it is: 0 the near one, 1 the far one (origin inside or on)
};

inline quad quad_abs(quad x) { return x < 0 ? -x : x; }

//! region reference
inline Reference reference_intersect(const Case& k)
{
    for (double v : {k.origin.x, k.origin.y, k.origin.z, k.direction.x, k.direction.y,
                     k.direction.z, k.centre.x, k.centre.y, k.centre.z, k.radius})
        if (!std::isfinite(v)) return {};  // the semantics: a non-finite input is a miss

    // A double has 53 bits, so a difference of two doubles within 2^60 of each other and a
    // product of two doubles (106 bits) are exact in 113 bits: f, every d_i d_j, f_i d_j
    // (for float inputs: 24 + 24 bits) and r^2 carry no rounding at all.
    const quad dx = k.direction.x, dy = k.direction.y, dz = k.direction.z;
    const quad fx = quad(k.origin.x) - quad(k.centre.x);
    const quad fy = quad(k.origin.y) - quad(k.centre.y);
    const quad fz = quad(k.origin.z) - quad(k.centre.z);
    const quad r2 = quad(k.radius) * quad(k.radius);

    const quad a = dx * dx + dy * dy + dz * dz;
    if (!(a > 0)) return {};  // no direction: no ray
    const quad b = fx * dx + fy * dy + fz * dz;  // b' = b / 2 = f.d
    // b'^2 - a c = a r^2 - |f x d|^2 (Lagrange's identity): no huge nearly equal terms.
    const quad gx = fy * dz - fz * dy;
    const quad gy = fz * dx - fx * dz;
    const quad gz = fx * dy - fy * dx;
    const quad discriminant = a * r2 - (gx * gx + gy * gy + gz * gz);
    if (discriminant < 0) return {};

    const quad c = fx * fx + fy * fy + fz * fz - r2;
    const quad root = sqrtq(discriminant);
    const quad q = b > 0 ? -(b + root) : -(b - root);  // |q| = |b'| + root: no cancellation
    quad t0 = 0, t1 = 0;                               // q = 0: both roots are 0
    if (q != 0) {
        t0 = c / q;
        t1 = q / a;
    }
    if (t1 < t0) std::swap(t0, t1);
    const quad tmin = k.tmin;
    if (t0 > tmin) return {true, t0, 0};
    if (t1 > tmin) return {true, t1, 1};
    return {};
}
//! endregion

}  // namespace raystep
