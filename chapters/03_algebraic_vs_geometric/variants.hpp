// Two steps between the textbook quadratic and the robust form, each changing one thing, so
// the table can show which change buys what:
//   half_b:            the textbook formula with b' = b/2 (a factor 2 is exact in binary
//                      floating point, so this changes the cost, not the digits);
//   perp_discriminant: the robust form's discriminant, but the textbook root formula.
// And the list of every method the chapter measures, callable by number at compile time.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string_view>

#include "common/shapes/first_root.hpp"
#include "common/shapes/sphere_algebraic.hpp"
#include "common/shapes/sphere_geometric.hpp"
#include "common/shapes/sphere_robust.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

//! region intersect_half_b
template <typename T>
std::optional<T> intersect_half_b(const vec3_t<T>& origin, const vec3_t<T>& direction,
                                  const vec3_t<T>& center, T radius, T tmin = T(0))
{
    const T a = glm::dot(direction, direction);
    if (!(a > T(0)) || !std::isfinite(a)) return std::nullopt;
    const vec3_t<T> f = origin - center;
    const T b_half = glm::dot(f, direction);
    const T c = glm::dot(f, f) - radius * radius;
    const T discriminant = b_half * b_half - a * c;  // (B^2 - 4AC) / 4
    if (discriminant < T(0)) return std::nullopt;
    const T root = std::sqrt(discriminant);
    return first_root_after((-b_half - root) / a, (-b_half + root) / a, tmin);
}
//! endregion

//! region intersect_perp_discriminant
template <typename T>
std::optional<T> intersect_perp_discriminant(const vec3_t<T>& origin, const vec3_t<T>& direction,
                                             const vec3_t<T>& center, T radius, T tmin = T(0))
{
    const T a = glm::dot(direction, direction);
    if (!(a > T(0)) || !std::isfinite(a)) return std::nullopt;
    const vec3_t<T> f = origin - center;
    const T b_half = glm::dot(f, direction);
    const vec3_t<T> f_perp = f - (b_half / a) * direction;
    const T discriminant = a * (radius * radius - glm::dot(f_perp, f_perp));
    if (discriminant < T(0)) return std::nullopt;
    const T root = std::sqrt(discriminant);
    return first_root_after((-b_half - root) / a, (-b_half + root) / a, tmin);
}
//! endregion

// The methods in the order the table lists them: from the textbook to the robust form.
enum Method : int { kAlgebraic, kHalfB, kGeometric, kPerpDiscriminant, kRobust };
inline constexpr int kMethodCount = 5;
inline constexpr std::array<std::string_view, kMethodCount> kMethodNames = {
    "algebraic", "half_b", "geometric", "perp_discriminant", "robust"};

template <typename T, int M>
std::optional<T> intersect_with(const vec3_t<T>& o, const vec3_t<T>& d, const vec3_t<T>& c, T r,
                                T tmin)
{
    if constexpr (M == kAlgebraic) return intersect_algebraic(o, d, c, r, tmin);
    else if constexpr (M == kHalfB) return intersect_half_b(o, d, c, r, tmin);
    else if constexpr (M == kGeometric) return intersect_geometric(o, d, c, r, tmin);
    else if constexpr (M == kPerpDiscriminant) return intersect_perp_discriminant(o, d, c, r, tmin);
    else {
        // Any other M would fall off the end without a value (cppcheck: missingReturn).
        static_assert(M == kRobust, "intersect_with: not a Method");
        return intersect_robust(o, d, c, r, tmin);
    }
}

// The same, chosen at run time (for the images and the cases mode, where speed is no issue).
template <typename T>
std::optional<T> intersect_with(int method, const vec3_t<T>& o, const vec3_t<T>& d,
                                const vec3_t<T>& c, T r, T tmin)
{
    switch (method) {
    case kAlgebraic: return intersect_with<T, kAlgebraic>(o, d, c, r, tmin);
    case kHalfB: return intersect_with<T, kHalfB>(o, d, c, r, tmin);
    case kGeometric: return intersect_with<T, kGeometric>(o, d, c, r, tmin);
    case kPerpDiscriminant: return intersect_with<T, kPerpDiscriminant>(o, d, c, r, tmin);
    default: return intersect_with<T, kRobust>(o, d, c, r, tmin);
    }
}

}  // namespace raystep
