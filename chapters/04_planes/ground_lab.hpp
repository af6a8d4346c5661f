// Chapter 04's measurement: a huge sphere as the ground, against a plane. The same ray meets
// the ground plane y = h and the top of a sphere of radius R centred at (0, h + R, 0); both are
// solved in float and compared with the same equations solved in double for the same (float)
// ray, the reference, good to about 1e-13.
#pragma once

#include <cmath>
#include <optional>

#include "common/camera/camera.hpp"
#include "common/maths/vec.hpp"
#include "common/shapes/plane.hpp"
#include "common/shapes/sphere.hpp"

namespace raystep {

inline constexpr float kHugeRadius = 1e6f;

struct GroundError {
    double t = 0.0;              // reference t of the plane's hit
    double plane_ulps = 0.0;     // |t_float - t_ref| in float ulps at t
    bool plane_hit = false;      // does the ray meet the ground plane at all?
    bool sphere_hit = false;     // does the (double) ray meet the sphere at all?
    double sphere_t = 0.0;       // reference t of the sphere's hit
    double robust_ulps = 0.0;    // |t_float - t_ref| in float ulps, robust formula
    double algebraic_ulps = 0.0; // the same with the textbook formula
    double robust_units = 0.0;   // |t_float - t_ref| in scene units, robust formula
};

inline double float_ulp(double t)
{
    const float f = static_cast<float>(t);
    return double(std::nextafter(f, INFINITY)) - double(f);
}

//! region ground_error
inline GroundError ground_error(const Camera& camera, int row, float ground_y)
{
    const vec3 d = camera.direction(camera.width / 2, row);
    const vec3 o = camera.eye;
    const vec3 point{0.0f, ground_y, 0.0f}, up{0.0f, -1.0f, 0.0f};
    const vec3 centre{0.0f, ground_y + kHugeRadius, 0.0f};
    const dvec3 od(o), dd(d), pd(point), ud(up), cd(centre);

    GroundError e;
    const std::optional<double> plane_reference = intersect_plane(od, dd, pd, ud);
    const std::optional<float> plane = intersect_plane(o, d, point, up);
    if (!plane_reference || !plane) return e;  // a ray at or above the horizon: no ground
    e.plane_hit = true;
    e.t = *plane_reference;
    e.plane_ulps = std::abs(double(*plane) - e.t) / float_ulp(e.t);
    // Near the horizon the ray passes over the curved sphere: no reference, nothing to compare.
    const std::optional<double> reference = intersect_robust(od, dd, cd, double(kHugeRadius));
    if (!reference) return e;
    e.sphere_hit = true;
    e.sphere_t = *reference;
    const std::optional<float> robust = intersect_robust(o, d, centre, kHugeRadius);
    const std::optional<float> algebraic = intersect_algebraic(o, d, centre, kHugeRadius);
    // A miss (the float ray slipping past the sphere) counts as an error of the whole t.
    const double robust_error = robust ? std::abs(double(*robust) - e.sphere_t) : e.sphere_t;
    const double algebraic_error =
        algebraic ? std::abs(double(*algebraic) - e.sphere_t) : e.sphere_t;
    e.robust_ulps = robust_error / float_ulp(e.sphere_t);
    e.algebraic_ulps = algebraic_error / float_ulp(e.sphere_t);
    e.robust_units = robust_error;
    return e;
}
//! endregion

}  // namespace raystep
