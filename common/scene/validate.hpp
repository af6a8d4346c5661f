// Checking scene values before any rendering: a NaN position or a negative radius would
// otherwise surface, much later, as a black pixel or a wrong number. Each check throws a
// SceneError that names the object and the value. Every scene in the book is built by the
// program itself, so a failed check is the program's bug, not the user's (common/shell/program.hpp
// reports it as an internal error, exit code 3).
// Introduced in chapter 04.
#pragma once

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "common/shapes/sphere.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

// A scene value that cannot be drawn (a NaN centre, a negative radius, ...).
struct SceneError : std::logic_error {
    using std::logic_error::logic_error;
};

// A number in a message, with six significant digits, as the reports print them.
inline std::string describe(double value)
{
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

inline std::string describe(const vec3& v)
{
    // Appended piece by piece: g++ 12 at -O3 warns (-Wrestrict, a false positive: GCC bug
    // 105651) on "(" + std::string, which -Werror turns into a failed build.
    std::string s = "(";
    s += describe(v.x);
    s += ", ";
    s += describe(v.y);
    s += ", ";
    s += describe(v.z);
    s += ")";
    return s;
}

inline void require_finite(const vec3& v, const std::string& what)
{
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw SceneError(what + " must be finite, got " + describe(v));
}

inline void require_non_negative(const vec3& v, const std::string& what)
{
    require_finite(v, what);
    if (v.x < 0.0f || v.y < 0.0f || v.z < 0.0f)
        throw SceneError(what + " must not be negative, got " + describe(v));
}

inline void require_positive(float value, const std::string& what)
{
    if (!std::isfinite(value) || !(value > 0.0f))
        throw SceneError(what + " must be a positive finite number, got " +
                         describe(value));
}

inline void require_in_range(float value, float lo, float hi, const std::string& what)
{
    if (!(value >= lo && value <= hi))  // also rejects NaN
        throw SceneError(what + " must be in [" + describe(lo) + ", " +
                         describe(hi) + "], got " + describe(value));
}

inline void validate(const Sphere& sphere, const std::string& name)
{
    require_finite(sphere.centre, name + ": centre");
    require_positive(sphere.radius, name + ": radius");
}

}  // namespace raystep
