// The seed's pinhole camera, and its direction table. The eye is at (0,0,-600), looking along
// +z through a screen of width x height pixels. Pixel (x, y) is seen along
// (x - width/2, y - height/2, focal); x grows to the right, y down the screen (as in the seed)
// and z into it: with y down, this is a right-handed frame. The direction table holds every
// primary ray's unit direction, computed once so the render loop fetches it instead of paying
// a square root per pixel (docs/01-direction-table.md).
// Introduced in chapter 01.
#pragma once

#include <cstddef>
#include <vector>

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

class DirectionTable {
public:
    //! region build_table
    explicit DirectionTable(const Camera& camera)
        : width_(camera.width), height_(camera.height),
          directions_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_))
    {
        for (int y = 0; y < height_; ++y)
            for (int x = 0; x < width_; ++x) directions_[index(x, y)] = camera.direction(x, y);
    }
    //! endregion

    // Row-major: pixel (x, y) is entry x + y * width. At the seed's width of 640 this is the
    // seed's x + (y << 9) + (y << 7), since 640 = 512 + 128.
    std::size_t index(int x, int y) const
    {
        return static_cast<std::size_t>(x) +
               static_cast<std::size_t>(y) * static_cast<std::size_t>(width_);
    }

    const vec3& operator[](std::size_t i) const { return directions_[i]; }
    const vec3& at(int x, int y) const { return directions_[index(x, y)]; }

    int width() const { return width_; }
    int height() const { return height_; }
    std::size_t size() const { return directions_.size(); }
    std::size_t bytes() const { return directions_.size() * sizeof(vec3); }

private:
    int width_;
    int height_;
    std::vector<vec3> directions_;
};

}  // namespace raystep
