// Chapter 01's measurements of the direction table: the seed's index arithmetic, and how far
// the float table is from the same directions computed in double precision.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "common/camera/camera.hpp"

namespace raystep {

// The seed's index for a 640-wide screen: 640 = 512 + 128, so y * 640 = (y << 9) + (y << 7).
//! region seed_index
inline std::size_t seed_index(int x, int y)
{
    return static_cast<std::size_t>(x + (y << 9) + (y << 7));
}
//! endregion

// Distance between two floats in units in the last place: the number of representable floats
// between them. Floats of one sign are ordered like their bit patterns read as integers.
inline std::int64_t ulp_distance(float a, float b)
{
    auto ordered = [](float f) {
        const std::int32_t bits = std::bit_cast<std::int32_t>(f);
        return bits < 0 ? std::int64_t{INT32_MIN} - bits : std::int64_t{bits};
    };
    return std::llabs(ordered(a) - ordered(b));
}

struct TableError {
    double max_component_error = 0.0;  // largest |table - exact| over every component
    std::int64_t max_component_ulps = 0;  // the same, in ulps of the correctly rounded value
    double max_length_error = 0.0;      // largest | |table entry| - 1 |, lengths in double
};

// Compares every entry with the direction normalized in double, then rounded to float: the
// best any float table could store.
inline TableError table_error(const DirectionTable& table, const Camera& camera)
{
    TableError e;
    for (int y = 0; y < table.height(); ++y) {
        for (int x = 0; x < table.width(); ++x) {
            const vec3& stored = table.at(x, y);
            const dvec3 exact = glm::normalize(dvec3(camera.through_pixel(x, y)));
            for (int i = 0; i < 3; ++i) {
                const float rounded = static_cast<float>(exact[i]);
                e.max_component_error =
                    std::max(e.max_component_error, std::abs(double(stored[i]) - exact[i]));
                e.max_component_ulps =
                    std::max(e.max_component_ulps, ulp_distance(stored[i], rounded));
            }
            e.max_length_error =
                std::max(e.max_length_error, std::abs(glm::length(dvec3(stored)) - 1.0));
        }
    }
    return e;
}

}  // namespace raystep
