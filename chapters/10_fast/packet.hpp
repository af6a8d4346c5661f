// Sixteen rays in one value each (a packet), and the tests that intersect all sixteen with one
// object at once: a sphere (common/shapes/sphere.hpp's robust test), a plane
// (common/shapes/plane.hpp) and a BVH node's box (the slab test).
#pragma once

#include <cmath>

#include "chapters/10_fast/bvh.hpp"
#include "chapters/10_fast/lanes3.hpp"
#include "common/shapes/plane.hpp"

namespace raystep::fast {

struct Packet {
    floatv ox, oy, oz, dx, dy, dz;
    floatv a;           // d.d, per ray
    floatv inv_a;       // 1 / a: one division per ray, where the exact test divides per sphere
    maskv valid;        // the ray has a usable direction (the robust test's first check)
    floatv ix, iy, iz;  // 1/d, with zero components nudged (box tests only)

    // d.d and the validity test always; the inverse directions only for a BVH's boxes.
    template <bool kBoxes>
    void finish()
    {
        a = (dx * dx + dy * dy) + dz * dz;  // glm::dot's order, so the bits match
        valid = simd::gt(a, 0.0f) & simd::is_finite(a);
        inv_a = 1.0f / a;
        if constexpr (kBoxes) {
            const floatv tiny = simd::splat(1e-30f);
            ix = 1.0f / simd::select(simd::eq(dx, 0.0f), tiny, dx);
            iy = 1.0f / simd::select(simd::eq(dy, 0.0f), tiny, dy);
            iz = 1.0f / simd::select(simd::eq(dz, 0.0f), tiny, dz);
        }
    }
};

// The packet of rays from `origin` along `direction`, finished (a shadow packet, for one).
template <bool kBoxes>
RAYSTEP_HOT Packet packet_along(const V3& origin, const V3& direction)
{
    Packet p;
    p.ox = origin.x, p.oy = origin.y, p.oz = origin.z;
    p.dx = direction.x, p.dy = direction.y, p.dz = direction.z;
    p.template finish<kBoxes>();
    // finish() sets a, inv_a and valid (cppcheck does not follow it), and the inverse directions
    // only for boxes: without them no box test reads them.
    // cppcheck-suppress uninitStructMember
    return p;
}

struct LaneHits {
    maskv hit;
    floatv t;
};

// A ray origin minus a sphere's centre, per lane, and its squared length: the part of the
// sphere test that depends only on where the rays start. Primary rays all start at the eye,
// so for them it is computed once per sphere and frame (SphereSoA::from_eye).
struct Offset {
    floatv x, y, z, ff;
};

inline Offset offset_from(const Packet& p, float cx, float cy, float cz)
{
    const floatv x = p.ox - cx, y = p.oy - cy, z = p.oz - cz;
    return {x, y, z, (x * x + y * y) + z * z};
}

// A cheap look before the robust discriminant (and before the exact test's division): whether
// every live lane surely misses, for one of two reasons.
// - From outside (c > 0), a ray not moving toward the centre (b' >= 0) has both roots at or
//   behind its origin: a reflection or shadow ray leaving its own sphere, for one. Exact: the
//   robust rules would find no hit from these same c and b'.
// - Chapter 03's algebraic discriminant b'^2 - ac is negative, with c lowered by a margin of
//   1e-5 (|f|^2 + r^2). That discriminant is too inexact to decide a hit near the rim, but it
//   is wrong by a few float steps of that size at most, and the margin is far wider: a lane it
//   counts out is one the robust form misses too. That holds while the products are ordinary
//   floats, so at the ends of float's range the look counts nothing out: |f|^2 = inf makes
//   the lowered c inf - inf, a NaN (which every comparison rejects), and the 1e-30 on each
//   side keeps out products too small to carry their digits.
// So what the look decides is only whether to run the robust test. (The fused multiply-adds
// here are one instruction each where two were; the look needs no particular rounding.)
//! region surely_missed
RAYSTEP_HOT bool surely_missed(const Packet& p, const Offset& f, float r2, floatv b_half, maskv live)
{
    const maskv moving_away = simd::gt(f.ff - r2, 0.0f) & simd::ge(b_half, 0.0f);
    const floatv lowered_c = simd::fma(f.ff, simd::splat(-1e-5f), f.ff) - (r2 * (1.0f + 1e-5f) + 1e-30f);
    const maskv passes_wide = simd::lt(simd::fma(b_half, b_half, simd::splat(1e-30f)), p.a * lowered_c);
    return !simd::any(live & ~(moving_away | passes_wide));
}
//! endregion

// The robust intersection (common/shapes/sphere.hpp) for 16 rays and one sphere of squared
// radius r2. Exact (kDivideOnce false): the same operations in the same order, so each lane's
// t has the scalar function's bits. kDivideOnce multiplies by the packet's 1/a instead of
// dividing by a twice per sphere: t within a rounding or two of the exact one.
// kSkip: when no lane can hit, stop before the square root and the divisions. Given `beyond`,
// the far root where the hit is the near one (the root a second test from t would find: a
// shadow ray's exit from glass), in the lanes of *has_beyond.
//! region intersect_lanes
template <bool kSkip, bool kDivideOnce>
RAYSTEP_HOT LaneHits intersect_lanes(const Packet& p, const Offset& f, float r2, maskv live,
                                     floatv* beyond = nullptr, maskv* has_beyond = nullptr)
{
    const floatv b_half = (f.x * p.dx + f.y * p.dy) + f.z * p.dz;
    if constexpr (kSkip)
        if (surely_missed(p, f, r2, b_half, live)) return {simd::no_lanes(), simd::splat(0.0f)};
    const floatv s = kDivideOnce ? b_half * p.inv_a : b_half / p.a;
    const floatv px = f.x - s * p.dx, py = f.y - s * p.dy, pz = f.z - s * p.dz;
    const floatv half_chord2 = r2 - ((px * px + py * py) + pz * pz);
    const floatv discriminant = p.a * half_chord2;
    const floatv c = f.ff - r2;
    const maskv can_hit = live & p.valid & simd::ge(discriminant, 0.0f);
    if (kSkip && !simd::any(can_hit)) return {can_hit, discriminant};  // no lane: no sqrt

    floatv root = simd::sqrt(discriminant);
    const maskv overflow = can_hit & ~simd::is_finite(discriminant);
    if (simd::any(overflow))  // a times the half chord^2 beyond float: factor by factor
        root = simd::select(overflow, simd::sqrt(p.a) * simd::sqrt(half_chord2), root);
    const floatv q = -(b_half + simd::copysign(root, b_half));
    const floatv t0 = c / q;
    const floatv t1 = kDivideOnce ? q * p.inv_a : q / p.a;
    // first_root_after's rules: roots in order, a NaN root a miss, the first finite one past 0.
    const maskv ordered = simd::lt(t0, t1);
    const floatv t_near = simd::select(ordered, t0, t1), t_far = simd::select(ordered, t1, t0);
    const maskv near_ok = simd::gt(t_near, 0.0f) & simd::is_finite(t_near);
    const maskv far_ok = simd::gt(t_far, 0.0f) & simd::is_finite(t_far);
    const maskv no_nan = ~(simd::is_nan(t0) | simd::is_nan(t1));
    const maskv hit = can_hit & simd::ne(q, 0.0f) & no_nan & (near_ok | far_ok);
    if (beyond != nullptr)
        *beyond = t_far, *has_beyond = hit & near_ok & simd::gt(t_far, t_near) & simd::is_finite(t_far);
    return {hit, simd::select(near_ok, t_near, t_far)};
}
//! endregion

// Whether the sphere holds a hit between 0 and the lane's `distance` (a shadow ray's question),
// without computing t: no division and, when a lane's nearer root is clearly short of the
// distance, no square root either. With s = sqrt(discriminant), the roots are (-b' -+ s) / a;
// from outside (c > 0) they share a sign, and a hit is short of D when -b' - s < aD, that is
// when m = -b' - aD < 0 or m^2 < s^2; from inside (c <= 0) the far root is the one, short of
// D when s < aD + b' = n, that is n > 0 and s^2 < n^2. Decided within a rounding or two of
// the exact test's t < D.
//! region blocks_lanes
template <bool kSkip>
RAYSTEP_HOT maskv blocks_lanes(const Packet& p, const Offset& f, float r2, floatv a_distance, maskv live)
{
    const floatv b_half = (f.x * p.dx + f.y * p.dy) + f.z * p.dz;
    if constexpr (kSkip)
        if (surely_missed(p, f, r2, b_half, live)) return simd::no_lanes();
    const floatv s = b_half * p.inv_a;
    const floatv px = f.x - s * p.dx, py = f.y - s * p.dy, pz = f.z - s * p.dz;
    const floatv discriminant = p.a * (r2 - ((px * px + py * py) + pz * pz));
    const maskv can_hit = live & p.valid & simd::ge(discriminant, 0.0f);
    if (kSkip && !simd::any(can_hit)) return can_hit;
    const floatv c = f.ff - r2;
    const floatv m = -b_half - a_distance, n = a_distance + b_half;
    const maskv from_outside =
        simd::gt(c, 0.0f) & simd::lt(b_half, 0.0f) & (simd::lt(m, 0.0f) | simd::lt(m * m, discriminant));
    const maskv from_inside = simd::le(c, 0.0f) & simd::gt(n, 0.0f) & simd::lt(discriminant, n * n);
    return can_hit & (from_outside | from_inside);
}
//! endregion

// common/shapes/plane.hpp's intersect_plane for 16 rays and one plane, in its order.
inline LaneHits intersect_plane_lanes(const Packet& p, const Plane& plane, maskv live)
{
    const floatv denominator = (p.dx * plane.normal.x + p.dy * plane.normal.y) + p.dz * plane.normal.z;
    const floatv qx = plane.point.x - p.ox, qy = plane.point.y - p.oy, qz = plane.point.z - p.oz;
    const floatv t = ((qx * plane.normal.x + qy * plane.normal.y) + qz * plane.normal.z) / denominator;
    return {live & simd::ne(denominator, 0.0f) & simd::gt(t, 0.0f) & simd::is_finite(t), t};
}

// The slab test for a node's box: which live lanes enter it before `t_max`.
inline maskv enters_box(const Packet& p, const BvhNode& n, floatv t_max, maskv live)
{
    const floatv x0 = (n.lo.x - p.ox) * p.ix, x1 = (n.hi.x - p.ox) * p.ix;
    const floatv y0 = (n.lo.y - p.oy) * p.iy, y1 = (n.hi.y - p.oy) * p.iy;
    const floatv z0 = (n.lo.z - p.oz) * p.iz, z1 = (n.hi.z - p.oz) * p.iz;
    using simd::std_max, simd::std_min;
    const floatv t_in = std_max(std_max(std_min(x0, x1), std_min(y0, y1)), std_min(z0, z1));
    const floatv t_out = std_min(std_min(std_max(x0, x1), std_max(y0, y1)), std_max(z0, z1));
    return live & simd::le(t_in, t_out) & simd::ge(t_out, 0.0f) & simd::le(t_in, t_max);
}

}  // namespace raystep::fast
