// Encoding linear light for the screen. The renderer adds light linearly; a PNG's 8 bits
// are meant to be read through the sRGB curve (IEC 61966-2-1:1999), which spends more codes
// on dark tones, where the eye tells them apart. docs/05-shading.md shows the difference.
#pragma once

#include <cmath>

#include "common/maths/vec.hpp"

namespace raystep {

//! region encode_srgb
inline float encode_srgb(float linear)
{
    const float c = linear < 0.0f ? 0.0f : (linear > 1.0f ? 1.0f : linear);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}
//! endregion

inline vec3 encode_srgb(const vec3& linear)
{
    return {encode_srgb(linear.r), encode_srgb(linear.g), encode_srgb(linear.b)};
}

}  // namespace raystep
