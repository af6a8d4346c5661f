// Checking values before anything is drawn: a NaN position or a negative radius would
// otherwise surface, much later, as a black pixel or a wrong number. Each check throws a
// SceneError that names the object and the value; a render setting out of its range throws a
// SettingError. The tracer only throws them: the program around it (common/shell/program.hpp)
// says whose mistake it is. A built-in scene that fails is the program's bug (an internal
// error, exit code 3); a setting from the command line is the user's (a usage error, exit 2).
// Introduced in chapter 01, whose program reports these errors (common/shell/program.hpp);
// chapter 02 is the first to check a scene.
#pragma once

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "common/maths/vec.hpp"

namespace raystep {

// A scene value that cannot be drawn (a NaN centre, a negative radius, ...).
struct SceneError : std::logic_error {
    using std::logic_error::logic_error;
};

// A render setting outside what the tracer can do (a depth beyond its tables, an unknown
// scene name, ...).
struct SettingError : std::runtime_error {
    using std::runtime_error::runtime_error;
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

}  // namespace raystep
