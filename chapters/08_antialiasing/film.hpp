// What the samples of every pixel add up to: the sum of their linear colours and how many
// there are. A pixel's value is their mean (a box filter: every sample inside the pixel counts
// the same, none outside it counts), encoded for the screen only at the end.
#pragma once

#include <cstdint>
#include <vector>

#include "common/image/image.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

class Film {
public:
    Film(int width, int height)
        : width_(width), height_(height),
          sum_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), vec3(0.0f)),
          count_(sum_.size(), 0)
    {
    }

    void add(int x, int y, const vec3& colour)
    {
        sum_[index(x, y)] += colour;
        ++count_[index(x, y)];
    }

    vec3 mean(int x, int y) const
    {
        const std::size_t i = index(x, y);
        return count_[i] == 0 ? vec3(0.0f) : sum_[i] / static_cast<float>(count_[i]);
    }
    int count(int x, int y) const { return count_[index(x, y)]; }
    int width() const { return width_; }
    int height() const { return height_; }

    // The 8-bit sRGB image a viewer sees.
    Image developed() const
    {
        static const SrgbTable srgb;
        Image image(width_, height_);
        for (int y = 0; y < height_; ++y)
            for (int x = 0; x < width_; ++x) image.set(x, y, srgb.display(mean(x, y)));
        return image;
    }

private:
    std::size_t index(int x, int y) const
    {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
               static_cast<std::size_t>(x);
    }

    int width_;
    int height_;
    std::vector<vec3> sum_;
    std::vector<int> count_;
};

}  // namespace raystep
