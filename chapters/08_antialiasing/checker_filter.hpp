// The floor's checker, filtered over what a sample covers. A point sample of the checker
// picks one square's colour; far away, where squares shrink below a pixel, neighbouring
// samples pick colours at random and the floor turns to moiré, however many samples a pixel
// gets. Instead, the sample here returns the checker's average over its footprint: the patch
// of floor that its share of the pixel sees.
//
// The footprint comes from how the hit point moves as the sample moves across the screen
// (a ray differential, as in pbrt: Pharr, Jakob and Humphreys, chapter 09): for a camera
// ray s * D through the screen point D, hitting the plane (p - q) . n = 0,
//     s = (q - eye) . n / (D . n),    dp/dx = s * (e_x - (e_x . n) / (D . n) * D)
// (and the same for y). In checker squares along the plane's two axes, the patch is
// approximated by the box that holds both derivatives; the checker averaged over a box is
// separable, its two factors the averages of a square wave, whose integral is a triangle
// wave (the closed form pbrt gives for its box-filtered checkerboard texture, same chapter).
#pragma once

#include <algorithm>
#include <cmath>

#include "common/camera/camera.hpp"
#include "common/scene/scene.hpp"
#include "common/shapes/plane.hpp"

namespace raystep {

inline constexpr int kMostProbes = 16;  // pieces a long footprint is cut into, at most

//! region box_filtered_checker
// The average of the square wave +1 on [2k, 2k+1), -1 on [2k+1, 2k+2), over [t - w/2, t + w/2].
inline double square_wave_average(double t, double w)
{
    const auto integral = [](double s) {  // a triangle wave: 0 at even s, 1 at odd s
        const double m = s - 2.0 * std::floor(s / 2.0);
        return m < 1.0 ? m : 2.0 - m;
    };
    if (w < 1e-9) return std::fmod(std::floor(t), 2.0) == 0.0 ? 1.0 : -1.0;
    return (integral(t + w / 2) - integral(t - w / 2)) / w;
}

// How much of a box of w_a x w_b squares centred at (a, b) (in squares) is of the first
// colour: squares with a + b even are, and an even square is where the two waves agree.
inline double first_colour_share(double a, double b, double w_a, double w_b)
{
    return 0.5 * (1.0 + square_wave_average(a, w_a) * square_wave_average(b, w_b));
}
//! endregion

//! region anisotropic
// The first colour's share of a parallelogram footprint (centre c, edges e_x and e_y, in
// squares). Seen at a grazing angle the footprint is long and thin, and the box around it
// would be far larger than it, blurring away stripes that run along it; so it is cut along
// its long edge into pieces about as long as they are wide, and each piece's box is averaged
// (what a GPU's anisotropic filtering does with its texture probes).
inline double footprint_share(const glm::dvec2& c, const glm::dvec2& e_x, const glm::dvec2& e_y)
{
    const bool x_longer = glm::length(e_x) >= glm::length(e_y);
    const glm::dvec2 along = x_longer ? e_x : e_y, across = x_longer ? e_y : e_x;
    const double ratio = glm::length(along) / std::max(glm::length(across), 1e-12);
    const int pieces = static_cast<int>(std::clamp(std::ceil(ratio), 1.0, double(kMostProbes)));
    const glm::dvec2 piece = along / double(pieces);
    const double w_a = std::abs(piece.x) + std::abs(across.x);
    const double w_b = std::abs(piece.y) + std::abs(across.y);
    double sum = 0.0;
    for (int i = 0; i < pieces; ++i) {
        const glm::dvec2 centre = c + along * ((i + 0.5) / pieces - 0.5);
        sum += first_colour_share(centre.x, centre.y, w_a, w_b);
    }
    return sum / pieces;
}
//! endregion

//! region footprint
// The checker's colour averaged over the footprint of a ray of `camera` through the screen
// point `through` (in camera space, not normalized), the sample's share of the pixel being
// `spacing` screen units wide, hitting the plane at `p`. The screen's x and y axes are the
// camera's right and down (the world's x and y for the seed's camera).
inline vec3 filtered_checker(const Plane& plane, const Checker& checker, const vec3& colour,
                             const Camera& camera, const vec3& through, float spacing, const vec3& p)
{
    if (!(checker.size > 0.0f)) return colour;
    const dvec3 n(plane.normal), d(camera.to_world(through));
    const dvec3 e_right(camera.turn[0]), e_down(camera.turn[1]);
    const double dn = glm::dot(d, n);
    const double s = glm::dot(dvec3(plane.point) - dvec3(camera.eye), n) / dn;
    const dvec3 dp_dx = s * (e_right - (glm::dot(e_right, n) / dn) * d) * double(spacing);
    const dvec3 dp_dy = s * (e_down - (glm::dot(e_down, n) / dn) * d) * double(spacing);
    vec3 u, v;
    plane_axes(plane.normal, u, v);
    const double size = checker.size;
    const dvec3 du(u), dv(v), local = dvec3(p) - dvec3(plane.point);
    // The footprint in squares: a parallelogram with centre c and edges e_x, e_y.
    const glm::dvec2 c(glm::dot(local, du) / size, glm::dot(local, dv) / size);
    const glm::dvec2 e_x(glm::dot(dp_dx, du) / size, glm::dot(dp_dx, dv) / size);
    const glm::dvec2 e_y(glm::dot(dp_dy, du) / size, glm::dot(dp_dy, dv) / size);
    const double share = footprint_share(c, e_x, e_y);
    const float f = static_cast<float>(share);
    return f * colour + (1.0f - f) * checker.other_colour;
}
//! endregion

}  // namespace raystep
