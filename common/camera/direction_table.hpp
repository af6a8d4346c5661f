// The direction table: every primary ray's unit direction, computed once so the render loop
// fetches it instead of paying a square root per pixel. docs/01-direction-table.md.
#pragma once

#include <cstddef>
#include <vector>

#include "common/camera/camera.hpp"

namespace raystep {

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
    const vec3* data() const { return directions_.data(); }

private:
    int width_;
    int height_;
    std::vector<vec3> directions_;
};

}  // namespace raystep
