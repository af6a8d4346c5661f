// The list of every ray-sphere intersection the chapter measures. Every table, timing, picture
// and plot walks this one list, so adding a method is adding one line to it.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <tuple>

#include "chapters/03_algebraic_vs_geometric/robust_scaled.hpp"
#include "chapters/03_algebraic_vs_geometric/variants.hpp"
#include "common/maths/vec.hpp"
#include "common/shapes/sphere.hpp"

namespace raystep {

// A method: its name in every table, and the call (origin, direction, centre, radius, tmin)
// -> std::optional<T>, for T = float or double. Each call is its own type, so a timing loop
// over it is compiled for that method alone, as if it were written out by hand.
template <typename Call>
struct Method {
    std::string_view name;
    Call intersect;
};
template <typename Call>
Method(std::string_view, Call) -> Method<Call>;

//! region methods
// In the order the tables list them: from the textbook to the robust forms.
inline constexpr std::tuple kMethods{
    Method{"algebraic", [](const auto&... in) { return intersect_algebraic(in...); }},
    Method{"half_b", [](const auto&... in) { return intersect_half_b(in...); }},
    Method{"geometric", [](const auto&... in) { return intersect_geometric(in...); }},
    Method{"perp_discriminant", [](const auto&... in) { return intersect_perp_discriminant(in...); }},
    Method{"robust", [](const auto&... in) { return intersect_robust(in...); }},
    Method{"robust_scaled", [](const auto&... in) { return intersect_robust_scaled(in...); }},
};
//! endregion

inline constexpr int kMethodCount = static_cast<int>(std::tuple_size_v<decltype(kMethods)>);

inline constexpr std::array<std::string_view, kMethodCount> kMethodNames = std::apply(
    [](const auto&... method) { return std::array<std::string_view, kMethodCount>{method.name...}; },
    kMethods);

// Calls visit(method, index) for every method, in the list's order.
template <typename Visit>
void for_each_method(Visit&& visit)
{
    std::apply([&](const auto&... method) {
        int index = 0;
        (visit(method, index++), ...);
    }, kMethods);
}

// A method's place in the list, by name (-1 if it is not there).
constexpr int method_index(std::string_view name)
{
    for (std::size_t i = 0; i < kMethodNames.size(); ++i)
        if (kMethodNames[i] == name) return static_cast<int>(i);
    return -1;
}

// The methods the text and the tests name.
inline constexpr int kAlgebraic = method_index("algebraic");
inline constexpr int kGeometric = method_index("geometric");
inline constexpr int kRobust = method_index("robust");
inline constexpr int kRobustScaled = method_index("robust_scaled");

// Method number `method`, chosen at run time (the pictures and the cases mode).
template <typename T>
std::optional<T> intersect_with(int method, const vec3_t<T>& o, const vec3_t<T>& d,
                                const vec3_t<T>& c, T r, T tmin)
{
    std::optional<T> t;
    for_each_method([&](const auto& m, int index) {
        if (index == method) t = m.intersect(o, d, c, r, tmin);
    });
    return t;
}

}  // namespace raystep
