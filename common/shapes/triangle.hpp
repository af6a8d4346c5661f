// Explained in chapter 12 (triangles); in the scene's list of shapes (common/scene/scene.hpp)
// from chapter 02 on, so every chapter's loops take a triangle.
// A triangle: the points a + u (b - a) + v (c - a) with u, v >= 0 and u + v <= 1. What the
// tracer knows about triangles is here, as common/shapes/sphere.hpp has it for spheres: the
// checks of its values, two ways to intersect one, and its normal.
//   - Moeller and Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection", Journal of
//     Graphics Tools 2(1), 1997: the textbook form. Fast, and exact in real numbers, but a ray
//     through the edge two triangles share can slip between them in float: each triangle
//     rounds its own sum for that edge, and the two roundings need not agree.
//   - Woop, Benthin and Wald, "Watertight Ray/Triangle Intersection", Journal of Computer
//     Graphics Techniques 2(1), 2013: the same question asked so that both triangles compute
//     the shared edge's value from the same numbers in the same order, and so get the same
//     answer, opposite in sign. No ray slips between them; with a tie rule for a ray exactly
//     on the edge (tie_break), none hits both.
// Both are tested against a binary128 reference in tests/unit/common/shapes/test_triangle.cpp.
// The scene's closest-hit loop (common/scene/scene.hpp) uses the watertight one. Seen from a
// hit point, a triangle is a piece of a plane: its normal, its surface point and its texture
// coordinates are the plane's (common/shapes/plane.hpp).
#pragma once

#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "common/maths/checks.hpp"
#include "common/maths/vec.hpp"
#include "common/shapes/plane.hpp"

namespace raystep {

struct Triangle {
    vec3 a, b, c;  // counter-clockwise seen from the side the normal points to
};

inline const char* shape_name(const Triangle&) { return "triangle"; }

// Twice the triangle's area as a vector, (b - a) x (c - a), in double. Each difference of two
// floats is exact in double (for coordinates within 2^29 of each other). For corners exactly on
// one line the two products in each component are then the same real number, so they round to
// the same double and the component is exactly zero, whatever the scale. (A triangle thinner
// than double can tell from a line, about 2^-53 of its size, also comes out zero, and is
// refused with the lines.)
inline dvec3 doubled_area_vector(const Triangle& t)
{
    const dvec3 a(t.a);
    return glm::cross(dvec3(t.b) - a, dvec3(t.c) - a);
}

// A triangle whose corners lie on one line (or coincide) has no plane and no normal.
inline bool has_zero_area(const Triangle& t)
{
    return doubled_area_vector(t) == dvec3(0.0);
}

inline void validate(const Triangle& t, const std::string& name)
{
    require_finite(t.a, name + ": a");
    require_finite(t.b, name + ": b");
    require_finite(t.c, name + ": c");
    if (has_zero_area(t))
        throw SceneError(name + ": corners must not lie on one line, got " + describe(t.a) + ", " +
                         describe(t.b) + ", " + describe(t.c));
}

// The unit normal of the triangle's plane, by the right-hand rule on a, b, c (toward the side
// from which they run counter-clockwise). The cross product is taken in double so that a tiny
// triangle's (1e-20 across: a float cross product of 1e-40, below float's normal range) still
// has a direction; rounding to float comes last.
inline vec3 geometric_normal(const Triangle& t)
{
    return vec3(glm::normalize(doubled_area_vector(t)));
}

// A hit on a triangle: the ray parameter, and the point's barycentric coordinates, the weights
// of a, b and c (they sum to 1, up to rounding): the point is w.x a + w.y b + w.z c.
template <typename T>
struct TriangleHitT {
    T t;
    vec3_t<T> barycentric;
};
using TriangleHit = TriangleHitT<float>;

// The hit's parameters are real numbers only if nothing overflowed; a NaN would otherwise pass
// every comparison that follows (they are all false) and reach the image.
template <typename T>
bool all_finite(T t, const vec3_t<T>& w)
{
    return std::isfinite(t) && std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z);
}

// Moeller and Trumbore 1997 (the paper's code without its back-face culling branch). Solve
//   o + t d = a + u e1 + v e2,   e1 = b - a, e2 = c - a
// for (t, u, v) by Cramer's rule: three determinants, each a triple product, sharing the two
// cross products p and q. The hit is inside when u >= 0, v >= 0 and u + v <= 1.
//! region intersect_moller_trumbore
template <typename T>
std::optional<TriangleHitT<T>> intersect_moller_trumbore(const Triangle& tri,
                                                          const vec3_t<T>& origin,
                                                          const vec3_t<T>& direction,
                                                          T tmin = T(0))
{
    const vec3_t<T> a(tri.a);
    const vec3_t<T> e1 = vec3_t<T>(tri.b) - a;
    const vec3_t<T> e2 = vec3_t<T>(tri.c) - a;

    // The system's determinant, det = e1 . (d x e2): zero when the ray runs parallel to the
    // plane. The paper refuses |det| < EPSILON = 1e-6, an absolute size: for a unit direction
    // det is about the triangle's size squared, so that would refuse every triangle a thousandth
    // across or smaller. Only an exact zero is refused here (a tiny det that is pure rounding
    // gives u or v far outside [0, 1], or a NaN, refused below).
    const vec3_t<T> p = glm::cross(direction, e2);
    const T det = glm::dot(e1, p);
    if (det == T(0)) return std::nullopt;
    const T inv_det = T(1) / det;

    // u, the weight of b, from the origin's offset s. Written as !(inside) so that a NaN (an
    // overflow in det or in s . p) is a miss: every comparison with NaN is false.
    const vec3_t<T> s = origin - a;
    const T u = glm::dot(s, p) * inv_det;
    if (!(u >= T(0) && u <= T(1))) return std::nullopt;

    // v, the weight of c; the second cross product q serves both v and t.
    const vec3_t<T> q = glm::cross(s, e1);
    const T v = glm::dot(direction, q) * inv_det;
    if (!(v >= T(0) && u + v <= T(1))) return std::nullopt;

    const T t = glm::dot(e2, q) * inv_det;
    const vec3_t<T> w(T(1) - u - v, u, v);
    if (!(t > tmin) || !all_finite(t, w)) return std::nullopt;
    // A triangle validate() refuses has no plane, but rounding in p and det can make it look
    // like a very thin one; checked here, on the way out, where few tests arrive.
    if (has_zero_area(tri)) return std::nullopt;
    return TriangleHitT<T>{t, w};
}
//! endregion

// Woop, Benthin and Wald 2013, in two parts: what depends on the ray only (computed once per
// ray, and shared by every triangle it is tested against), and the test of one triangle (the
// paper's code, accepting both sides).
//
// The idea: move the ray's origin to 0 and shear space so that the ray becomes the +z axis.
// Then "does the ray hit the triangle" is "is the point (0, 0) inside the triangle's 2D
// shadow on the xy plane", answered by the signs of three 2D edge functions. Each corner's
// sheared coordinates depend only on that corner and the ray, and each edge function only on
// its two corners, so two triangles sharing an edge compute the very same numbers for it: a
// ray passing exactly over it is inside one or the other, never neither, and the tie rule
// below makes it exactly one.
//! region watertight_ray
struct WatertightRay {
    vec3 origin;
    int kx = 0, ky = 1, kz = 2;  // the axes, permuted so that kz is the direction's largest
    float sx = 0, sy = 0, sz = 1;  // the shear: d_x/d_z, d_y/d_z and 1/d_z in permuted axes
    bool valid = false;            // false for a zero or non-finite direction: no ray
};

struct ShearAxes {
    int kx = 0, ky = 1, kz = 2;
};

inline ShearAxes shear_axes(const vec3& direction)
{
    ShearAxes k;
    // The largest component becomes z, so the divisions by d_z below are by the largest
    // number available: the shear stays small (|sx|, |sy| <= 1) and never divides by zero.
    const vec3 m = glm::abs(direction);
    k.kz = m.x >= m.y ? (m.x >= m.z ? 0 : 2) : (m.y >= m.z ? 1 : 2);
    k.kx = (k.kz + 1) % 3;
    k.ky = (k.kx + 1) % 3;
    // Looking down -z instead of +z mirrors the 2D picture; swapping x and y mirrors it back,
    // so a triangle's edge functions have the same sign for both directions of travel (the
    // paper uses that sign for back-face culling; here it keeps the winding meaningful).
    if (direction[k.kz] < 0.0f) std::swap(k.kx, k.ky);
    return k;
}

inline WatertightRay make_watertight_ray(const vec3& origin, const vec3& direction)
{
    WatertightRay r;
    r.origin = origin;
    const ShearAxes k = shear_axes(direction);
    r.kx = k.kx, r.ky = k.ky, r.kz = k.kz;
    const float dz = direction[r.kz];
    if (!(std::abs(dz) > 0.0f) || !std::isfinite(dz)) return r;
    r.sx = direction[r.kx] / dz;
    r.sy = direction[r.ky] / dz;
    r.sz = 1.0f / dz;
    r.valid = std::isfinite(r.sx) && std::isfinite(r.sy) && std::isfinite(r.sz);
    return r;
}
//! endregion

// A corner relative to the ray's origin, sheared so the ray is the z axis: (x, y) is where it
// casts its shadow on the plane z = 0, z (already scaled by sz) its distance along the ray.
struct ShearedCorner {
    float x, y, z;
};

inline ShearedCorner shear(const WatertightRay& r, const vec3& corner)
{
    const vec3 p = corner - r.origin;
    const float pz = p[r.kz];
    return {p[r.kx] - r.sx * pz, p[r.ky] - r.sy * pz, r.sz * pz};
}

// The 2D edge function of the edge from q to p, seen from (0, 0): twice the signed area of the
// triangle (0, p, q). Swapping p and q gives exactly the negative (float multiplication commutes
// and x - y = -(y - x) exactly), which is what makes the test watertight. The compiler must not
// fuse a multiply and a subtract into one FMA here, which rounds once instead of twice and
// breaks that symmetry: build with -ffp-contract=off wherever FMA instructions are enabled.
inline float edge_function(const ShearedCorner& p, const ShearedCorner& q)
{
    return p.x * q.y - p.y * q.x;
}

// The same value in double, for when float rounded it to exactly 0 (the paper's fallback): the
// products of two floats are exact in double, so the sign is the true one for these (already
// rounded) sheared corners, and 0 means the ray is exactly on the edge's line. A value too
// small for a float keeps its sign as float's smallest subnormal (2^-149).
inline float edge_function_in_double(const ShearedCorner& p, const ShearedCorner& q)
{
    const double e = static_cast<double>(p.x) * q.y - static_cast<double>(p.y) * q.x;
    const float f = static_cast<float>(e);
    if (f != 0.0f || e == 0.0) return f;
    return e < 0.0 ? -std::numeric_limits<float>::denorm_min() : std::numeric_limits<float>::denorm_min();
}

// The tie rule, for an edge function that is exactly 0 (the ray is on the edge's line): the
// sign it would have if the ray moved off the line by a vanishing step, first along x, then
// along y (the point (eps, eps^2) as eps goes to 0). The edge function of the edge from q to p
// at that point is its value plus eps (p.y - q.y) plus eps^2 (q.x - p.x). The neighbour across
// the edge computes it with p and q swapped, the opposite sign, so exactly one of the two takes
// the ray; around a shared corner, exactly one of the triangles does. This is the idea of
// rasterisers' top-left rule (each pixel centre on an edge is drawn once), and of "simulation
// of simplicity" (Edelsbrunner and Muecke, ACM Transactions on Graphics 9(1), 1990). 0: p and q
// coincide in the shadow, where no step leads inside.
inline float tie_break(const ShearedCorner& p, const ShearedCorner& q)
{
    if (p.y != q.y) return p.y > q.y ? 1.0f : -1.0f;
    if (p.x != q.x) return q.x > p.x ? 1.0f : -1.0f;
    return 0.0f;
}

//! region intersect_watertight
inline std::optional<TriangleHit> intersect_watertight(const Triangle& tri, const WatertightRay& r,
                                                       float tmin = 0.0f)
{
    if (!r.valid) return std::nullopt;
    const ShearedCorner A = shear(r, tri.a);
    const ShearedCorner B = shear(r, tri.b);
    const ShearedCorner C = shear(r, tri.c);

    // U, V, W: the edge functions of the edges opposite a, b and c. They are the barycentric
    // weights of a, b and c times twice the shadow's signed area.
    float U = edge_function(C, B);
    float V = edge_function(A, C);
    float W = edge_function(B, A);
    // The signs that decide. For an exact 0 (the ray over an edge or a corner, as far as float
    // can tell): the weights in double, and for a weight still 0, the tie rule's sign.
    float su = U, sv = V, sw = W;
    if (U == 0.0f || V == 0.0f || W == 0.0f) {
        U = edge_function_in_double(C, B);
        V = edge_function_in_double(A, C);
        W = edge_function_in_double(B, A);
        su = U != 0.0f ? U : tie_break(C, B);
        sv = V != 0.0f ? V : tie_break(A, C);
        sw = W != 0.0f ? W : tie_break(B, A);
        if (su == 0.0f || sv == 0.0f || sw == 0.0f) return std::nullopt;
    }
    // Inside: no two signs opposite.
    if ((su < 0.0f || sv < 0.0f || sw < 0.0f) && (su > 0.0f || sv > 0.0f || sw > 0.0f)) return std::nullopt;
    const float det = U + V + W;  // twice the shadow's signed area; 0: seen edge-on
    if (det == 0.0f) return std::nullopt;

    // t is the z of the hit point: the weights' average of the corners' z. The paper compares
    // T with det * t before dividing, to save the division on a miss; here the division comes
    // first so that tmin is compared as a t, the same way as every other shape's.
    const float T = U * A.z + V * B.z + W * C.z;
    const float inv_det = 1.0f / det;
    const float t = T * inv_det;
    const vec3 w(U * inv_det, V * inv_det, W * inv_det);
    if (!(t > tmin) || !all_finite(t, w)) return std::nullopt;
    if (has_zero_area(tri)) return std::nullopt;  // as in intersect_moller_trumbore
    return TriangleHit{t, w};
}
//! endregion

// One ray against one triangle, when the per-ray part is not shared across triangles.
inline std::optional<TriangleHit> intersect_watertight(const Triangle& tri, const vec3& origin,
                                                       const vec3& direction, float tmin = 0.0f)
{
    return intersect_watertight(tri, make_watertight_ray(origin, direction), tmin);
}

// What a scene's closest-hit loop asks of a triangle: the watertight test, its per-ray part made
// here for the one triangle (a loop over a mesh makes it once and calls the form above). `a`
// is a sphere's business.
//! region intersect_triangle
inline std::optional<float> intersect(const Triangle& tri, const Ray& ray, float /*a*/, float tmin)
{
    const std::optional<TriangleHit> hit = intersect_watertight(tri, ray.origin, ray.direction, tmin);
    if (!hit) return std::nullopt;
    return hit->t;
}
//! endregion

// A triangle's outward side is the one its corners run counter-clockwise on (a mesh made or
// read here is wound so that this is outside).
inline vec3 outward_normal(const Triangle& tri, const vec3& /*point*/) { return geometric_normal(tri); }

inline bool enters(const Triangle& tri, const vec3& /*point*/, const vec3& d)
{
    return glm::dot(geometric_normal(tri), d) < 0.0f;
}

// The triangle's plane, through its first corner: the rough hit point goes back onto it as onto
// a plane, with the plane's error bound, and its texture is laid out in the plane's axes.
//! region plane_of
inline Plane plane_of(const Triangle& tri) { return {tri.a, geometric_normal(tri)}; }
//! endregion

inline SurfacePoint surface_point(const Triangle& tri, const vec3& rough)
{
    return surface_point(plane_of(tri), rough);
}

inline glm::vec2 surface_coordinates(const Triangle& tri, const vec3& p)
{
    return surface_coordinates(plane_of(tri), p);
}

}  // namespace raystep
