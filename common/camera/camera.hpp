// The seed's pinhole camera: the eye at (0,0,-600) looking along +z through a screen of
// width x height pixels. Pixel (x, y) is seen along (x - width/2, y - height/2, focal);
// x grows to the right, y down the screen (as in the seed) and z into it: with y down,
// this is a right-handed frame.
#pragma once

#include "common/maths/vec.hpp"

namespace raystep {

struct Camera {
    int width = 640;
    int height = 480;
    vec3 eye{0.0f, 0.0f, -600.0f};

    // The seed's 255 for a 640-pixel screen. Scaling it with the width keeps the horizontal
    // field of view, 2 atan(320/255) = 102.9 degrees, at any --size.
    float focal() const { return 255.0f * static_cast<float>(width) / 640.0f; }

    // The direction through pixel (x, y), before normalizing. Its components are whole
    // numbers (and focal), so they are exact in float.
    vec3 through_pixel(int x, int y) const
    {
        return {static_cast<float>(x - width / 2), static_cast<float>(y - height / 2), focal()};
    }

    // What the direction table stores, computed on the spot.
    vec3 direction(int x, int y) const { return glm::normalize(through_pixel(x, y)); }
};

}  // namespace raystep
