// A sphere: every point at distance `radius` from `centre`. Everything the tracer knows about
// spheres is here: the ways to intersect one (chapter 02's geometric steps, chapter 03's
// textbook quadratic and its robust form), the cheap first test that a ray misses (chapter 04),
// the normal (chapter 05), the point moved back onto the surface with its error bound (chapter
// 06), the surface coordinates a texture reads, and the checks of its values. A scene's object
// is a sphere or a plane (common/scene/scene.hpp), and these functions are what the closest-hit
// loop and the surface record ask of either.
// Introduced in chapter 02.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "common/maths/checks.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

struct Sphere {
    vec3 centre;
    float radius;
};

inline const char* shape_name(const Sphere&) { return "sphere"; }

inline void validate(const Sphere& sphere, const std::string& name)
{
    require_finite(sphere.centre, name + ": centre");
    require_positive(sphere.radius, name + ": radius");
}

// Choosing the hit from the two roots of a ray-sphere quadratic. The hit is the smaller root
// beyond tmin; if the near root is at or before tmin (the origin is inside, or on the surface)
// the far root is the hit. A root that is NaN or infinite is never a hit. A NaN root means the
// arithmetic broke down (an overflow, or a NaN input): then we cannot tell which root comes
// first, so it is a miss, not "the other root".
//! region first_root_after
template <typename T>
std::optional<T> first_root_after(T t_near, T t_far, T tmin)
{
    if (std::isnan(t_near) || std::isnan(t_far)) return std::nullopt;
    if (t_near > tmin) return std::isfinite(t_near) ? std::optional<T>(t_near) : std::nullopt;
    if (t_far > tmin && std::isfinite(t_far)) return t_far;
    return std::nullopt;
}
//! endregion

// The geometric way (the seed's method), completed for an origin inside the sphere: the ray
// parameter t of the first hit beyond tmin, or nothing. `direction` need not be unit length:
// with |direction| = 1, dd = 1 and these are the seed's steps exactly. docs/02-closest-hit.md
// explains the steps; docs/03 measures them.
//! region intersect_geometric
template <typename T>
std::optional<T> intersect_geometric(const vec3_t<T>& origin, const vec3_t<T>& direction,
                                     const vec3_t<T>& centre, T radius, T tmin = T(0))
{
    const T dd = glm::dot(direction, direction);
    if (!(dd > T(0)) || !std::isfinite(dd)) return std::nullopt;  // no direction: no ray

    const vec3_t<T> oc = centre - origin;     // from the ray's origin to the centre
    const T tca = glm::dot(oc, direction) / dd;  // closest approach along the ray
    const T loc2 = glm::dot(oc, oc);          // squared distance origin-centre
    const T r2 = radius * radius;
    if (tca < T(0) && loc2 > r2) return std::nullopt;  // outside, moving away: behind us

    const T d2 = loc2 - tca * tca * dd;  // squared distance centre-ray (Pythagoras)
    const T thc2 = (r2 - d2) / dd;       // squared half chord, as a ray parameter
    if (thc2 < T(0)) return std::nullopt;  // the ray passes outside the sphere

    const T thc = std::sqrt(thc2);
    // Outside the sphere the near point tca - thc is the hit; inside (loc2 < r2) it lies
    // behind the origin, so the far point tca + thc is.
    return first_root_after(tca - thc, tca + thc, tmin);
}
//! endregion

// The algebraic way: substitute the ray into the sphere's equation and solve the quadratic
// A t^2 + B t + C = 0 with the textbook formula. docs/03-algebraic-vs-geometric.md derives it
// and shows where it loses digits.
//! region intersect_algebraic
template <typename T>
std::optional<T> intersect_algebraic(const vec3_t<T>& origin, const vec3_t<T>& direction,
                                     const vec3_t<T>& centre, T radius, T tmin = T(0))
{
    const vec3_t<T> co = origin - centre;
    const T A = glm::dot(direction, direction);
    const T B = T(2) * glm::dot(direction, co);
    const T C = glm::dot(co, co) - radius * radius;
    if (!(A > T(0)) || !std::isfinite(A)) return std::nullopt;  // no direction: no ray

    const T discriminant = B * B - T(4) * A * C;
    if (discriminant < T(0)) return std::nullopt;  // complex roots: the ray misses

    const T root = std::sqrt(discriminant);
    return first_root_after((-B - root) / (T(2) * A), (-B + root) / (T(2) * A), tmin);
}
//! endregion

// The form that keeps its digits, and the one every chapter after 03 uses: Haines, Guenther
// and Akenine-Moeller, "Precision Improvements for Ray/Sphere Intersection", Ray Tracing Gems,
// ch. 7 (2019). Two fixes to the textbook quadratic:
//   1. the discriminant from the perpendicular vector, r^2 - |f - (f.d/d.d) d|^2, which
//      does not subtract two huge nearly equal numbers when the sphere is far away;
//   2. the roots as C/q and q/A with q = -(b' + sign(b') sqrt(...)): the two terms of q have
//      the same sign, so the sum never cancels.
//! region intersect_robust
template <typename T>
std::optional<T> intersect_robust(const vec3_t<T>& origin, const vec3_t<T>& direction,
                                  const vec3_t<T>& centre, T radius, T tmin = T(0))
{
    const T a = glm::dot(direction, direction);
    if (!(a > T(0)) || !std::isfinite(a)) return std::nullopt;  // no direction: no ray

    const vec3_t<T> f = origin - centre;
    const T b_half = glm::dot(f, direction);          // b' = b / 2
    const vec3_t<T> f_perp = f - (b_half / a) * direction;  // f minus its part along d
    const T r2 = radius * radius;
    const T half_chord2 = r2 - glm::dot(f_perp, f_perp);  // (half the chord's length)^2
    const T discriminant = a * half_chord2;  // = b'^2 - a c, kept exact-ish
    if (discriminant < T(0)) return std::nullopt;
    // The product overflows where neither factor does (|d| r > 2^64 in float): then take the
    // square root factor by factor, or q would be infinite and c / q a false hit at t = 0.
    const T root = std::isfinite(discriminant) ? std::sqrt(discriminant)
                                               : std::sqrt(a) * std::sqrt(half_chord2);

    // sign(b'): copysign gives b' = +0 the sign +1 and b' = -0 the sign -1; either is right,
    // since then q = -(0 +- sqrt(...)) and the two roots are +-root/a, sorted below.
    const T q = -(b_half + std::copysign(root, b_half));
    // q = 0 only when b' = 0 and the discriminant is 0: the origin on the surface, the ray
    // tangent there; both roots are 0 (c / q would be 0 / 0).
    if (q == T(0)) return first_root_after(T(0), T(0), tmin);
    const T c = glm::dot(f, f) - r2;
    const T t0 = c / q;
    const T t1 = q / a;
    // first_root_after turns a NaN root (an overflow upstream) into a miss.
    return t0 < t1 ? first_root_after(t0, t1, tmin) : first_root_after(t1, t0, tmin);
}
//! endregion

// A cheap first test that a ray misses, so that the robust intersection, with its divisions
// and square root, runs only where a hit is possible. Most tests in a scene are misses:
// spheres behind a secondary ray's origin, or well to one side of the ray. It answers "miss"
// only where intersect_robust would (tmin >= 0), so the image is the same with or without it.
//! region surely_misses
// `a` is the ray's direction squared, dot(direction, direction), the same for every sphere.
inline bool surely_misses(const vec3& origin, const vec3& direction, float a, const vec3& centre,
                          float radius)
{
    const vec3 f = origin - centre;
    const float b_half = glm::dot(f, direction);
    const float f2 = glm::dot(f, f);
    const float r2 = radius * radius;
    // Behind: the origin outside (f.f > r^2) and the centre behind it (f.d > 0). These are the
    // very values intersect_robust computes, and with them both its roots come out negative.
    if (f2 > r2 && b_half > 0.0f) return true;
    // To one side: b'^2 - a c < 0, with c = f.f - r^2, by a margin of 1e-4 of the terms, far
    // above the few roundings by which either way of computing it can be off. The 1e-26 keeps
    // products too small to carry their digits (scenes 1e-15 across and less) from saying
    // anything, for directions from 1e-5 to 1e5 long (every chapter's are unit). A NaN or an
    // infinity compares false: then intersect_robust decides.
    return a * (f2 - r2) - b_half * b_half > 1e-4f * a * (f2 + r2 + 1e-26f);
}
//! endregion

// What a scene's closest-hit loop asks of a sphere: the first hit beyond tmin, by the robust
// form, after the cheap look (valid for tmin >= 0 only). `a` is dot(direction, direction).
//! region intersect_sphere
inline std::optional<float> intersect(const Sphere& s, const Ray& ray, float a, float tmin)
{
    if (tmin >= 0.0f && surely_misses(ray.origin, ray.direction, a, s.centre, s.radius))
        return std::nullopt;
    return intersect_robust(ray.origin, ray.direction, s.centre, s.radius, tmin);
}
//! endregion

//! region sphere_normal
// Outward: from the centre through the point. Dividing by the radius would be cheaper but is
// only unit length for a point exactly on the sphere; normalizing is exact enough anywhere.
inline vec3 outward_normal(const Sphere& s, const vec3& p)
{
    return glm::normalize(p - s.centre);
}
//! endregion

// Does a ray in direction d at the surface point p go into the sphere? Toward the centre.
inline bool enters(const Sphere& s, const vec3& p, const vec3& d)
{
    return glm::dot(p - s.centre, d) < 0.0f;
}

// A rough hit point moved back onto the sphere: scale its offset from the centre to exactly
// the radius. Scaling costs about five roundings relative to that offset (pbrt's gamma(5)),
// and adding the centre back one more relative to the result (docs/06-shadows.md).
//! region reproject_sphere
inline SurfacePoint surface_point(const Sphere& s, const vec3& rough)
{
    vec3 local = rough - s.centre;
    local *= s.radius / glm::length(local);
    const vec3 p = s.centre + local;
    return {p, gamma(5) * glm::abs(local) + gamma(1) * glm::abs(p)};
}
//! endregion

// Where on the sphere p is, in units of length along the surface, for a texture: the arc
// along the equator from -z toward +x (longitude times radius), and the arc up from the
// equator toward -y (latitude times radius; y points down).
inline glm::vec2 surface_coordinates(const Sphere& s, const vec3& p)
{
    const vec3 n = outward_normal(s, p);
    const float longitude = std::atan2(n.x, -n.z);
    const float latitude = std::asin(std::clamp(-n.y, -1.0f, 1.0f));
    return {s.radius * longitude, s.radius * latitude};
}

}  // namespace raystep
