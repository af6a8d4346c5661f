// Checking scene values before any rendering: a NaN position or a negative radius would
// otherwise surface, much later, as a black pixel or a wrong number. Each check throws a
// UsageError that names the object and the value (common/shell/program.hpp: exit code 2).
#pragma once

#include <cmath>
#include <string>

#include "common/shell/errors.hpp"
#include "common/shell/report.hpp"
#include "common/shapes/sphere.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

inline std::string describe(const vec3& v)
{
    // Appended piece by piece: g++ 12 at -O3 warns (-Wrestrict, a false positive: GCC bug
    // 105651) on "(" + std::string, which -Werror turns into a failed build.
    std::string s = "(";
    s += Report::format(v.x, 6);
    s += ", ";
    s += Report::format(v.y, 6);
    s += ", ";
    s += Report::format(v.z, 6);
    s += ")";
    return s;
}

inline void require_finite(const vec3& v, const std::string& what)
{
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw UsageError(what + " must be finite, got " + describe(v));
}

inline void require_non_negative(const vec3& v, const std::string& what)
{
    require_finite(v, what);
    if (v.x < 0.0f || v.y < 0.0f || v.z < 0.0f)
        throw UsageError(what + " must not be negative, got " + describe(v));
}

inline void require_positive(float value, const std::string& what)
{
    if (!std::isfinite(value) || !(value > 0.0f))
        throw UsageError(what + " must be a positive finite number, got " +
                         Report::format(value, 6));
}

inline void require_in_range(float value, float lo, float hi, const std::string& what)
{
    if (!(value >= lo && value <= hi))  // also rejects NaN
        throw UsageError(what + " must be in [" + Report::format(lo, 6) + ", " +
                         Report::format(hi, 6) + "], got " + Report::format(value, 6));
}

inline void validate(const Sphere& sphere, const std::string& name)
{
    require_finite(sphere.center, name + ": centre");
    require_positive(sphere.radius, name + ": radius");
}

}  // namespace raystep
