// The reference answer for a ray and a triangle, in binary128 (__float128: a 113-bit
// significand), from the very same float inputs the tests in common/shapes/triangle.hpp get:
// whether the ray meets the triangle (inside, on an edge, or outside) and at what t.
//
// Why it can be trusted. With the origin moved to 0 (A = a - o, B = b - o, C = c - o), the
// ray o + t d meets the triangle's plane where
//   t = [A, B, C] / (d . N),   N = (B - A) x (C - A) = B x C + C x A + A x B,
// and the barycentric weights of a, b, c are the three volumes
//   wa = d . (B x C),  wb = d . (C x A),  wc = d . (A x B)
// divided by their sum d . N. Each difference of two floats is exact in 113 bits (for
// coordinates within 2^89 of each other). A volume is a sum of six products of a float (24
// bits) and two such differences (24 + k bits each, when the coordinates span 2^k): for k up to
// 44 each product is exact, and only the five additions round, each at 2^-113 of its result.
// So a volume's sign is wrong only if the volume is below about 2^-110 of its largest term; a
// float ray aimed at an edge misses it by some 2^-24 of the scene, far above that. (An exact
// zero volume may come out a tiny non-zero one, so Where::edge is reported only where the
// additions happen to be exact, as they are for the small binary fractions of the textbook
// cases.) t and the weights carry a relative error of a few 2^-113: some 2^89 times finer than
// float's rounding.
#pragma once

#include <cmath>

#include "common/maths/vec.hpp"
#include "common/shapes/triangle.hpp"

namespace raystep::reference {

using quad = __float128;

struct QuadVec {
    quad x, y, z;
};

inline QuadVec operator-(const QuadVec& p, const QuadVec& q) { return {p.x - q.x, p.y - q.y, p.z - q.z}; }
inline QuadVec quad_vec(const vec3& v) { return {quad(v.x), quad(v.y), quad(v.z)}; }
inline quad dot(const QuadVec& p, const QuadVec& q) { return p.x * q.x + p.y * q.y + p.z * q.z; }
inline QuadVec cross(const QuadVec& p, const QuadVec& q)
{
    return {p.y * q.z - p.z * q.y, p.z * q.x - p.x * q.z, p.x * q.y - p.y * q.x};
}
inline quad quad_abs(quad x) { return x < 0 ? -x : x; }

enum class Where { outside, edge, inside };

struct TriangleReference {
    bool meets_plane = false;   // false: the ray runs parallel to the plane (or lies in it)
    Where where = Where::outside;  // where the line through the ray crosses the triangle
    quad t = 0;                 // the ray parameter of that crossing
    quad wa = 0, wb = 0, wc = 0;  // its barycentric weights (sum 1)

    // What an intersection test should answer: inside or on an edge, and beyond tmin.
    bool hit(float tmin = 0.0f) const { return meets_plane && where != Where::outside && t > quad(tmin); }
    // How far inside (positive) or outside (negative): the smallest barycentric weight.
    double margin() const
    {
        quad m = wa < wb ? wa : wb;
        m = m < wc ? m : wc;
        return static_cast<double>(m);
    }
};

inline TriangleReference reference_intersect(const Triangle& tri, const vec3& origin, const vec3& direction)
{
    const QuadVec o = quad_vec(origin), d = quad_vec(direction);
    const QuadVec A = quad_vec(tri.a) - o, B = quad_vec(tri.b) - o, C = quad_vec(tri.c) - o;
    const quad va = dot(d, cross(B, C));
    const quad vb = dot(d, cross(C, A));
    const quad vc = dot(d, cross(A, B));
    const quad det = va + vb + vc;
    TriangleReference r;
    if (det == 0) return r;
    r.meets_plane = true;
    r.t = dot(A, cross(B, C)) / det;
    r.wa = va / det;
    r.wb = vb / det;
    r.wc = vc / det;
    // Inside: the three volumes have one sign (the sign of det); zero ones lie on an edge.
    const bool any_negative = va < 0 || vb < 0 || vc < 0;
    const bool any_positive = va > 0 || vb > 0 || vc > 0;
    if (any_negative && any_positive) r.where = Where::outside;
    else if (va == 0 || vb == 0 || vc == 0) r.where = Where::edge;
    else r.where = Where::inside;
    return r;
}

// How many float steps apart `value` is from the exact `exact`: the error over the spacing of
// floats at `exact` (that spacing is 2^(e - 23) for exact in [2^e, 2^(e+1)); for subnormals it
// is 2^-149).
inline double ulps(float value, quad exact)
{
    const double e = static_cast<double>(exact);
    const float rounded = static_cast<float>(std::abs(e));
    const double spacing = rounded == 0.0f ? 0x1p-149
                                           : static_cast<double>(std::nextafter(rounded, INFINITY)) - rounded;
    return static_cast<double>(quad_abs(quad(value) - exact)) / spacing;
}

}  // namespace raystep::reference
