// The seed's pinhole camera, and its direction table. The eye is at (0,0,-600), looking along
// +z through a screen of width x height pixels. Pixel (x, y) is seen along
// (x - width/2, y - height/2, focal); x grows to the right, y down the screen (as in the seed)
// and z into it: with y down, this is a right-handed frame. The direction table holds every
// primary ray's unit direction, computed once so the render loop fetches it instead of paying
// a square root per pixel (docs/01-direction-table.md).
// A camera that looks elsewhere (a scene file's eye, look-at, up and field of view) keeps
// those camera-space directions and turns them into the world once, as the table is built:
// `turn`'s columns are its right, down and forward axes, and for the seed's camera it is the
// identity, which leaves every direction as it is, bit for bit.
// Introduced in chapter 01.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "common/maths/vec.hpp"

namespace raystep {

struct Camera {
    int width = 640;
    int height = 480;
    vec3 eye{0.0f, 0.0f, -600.0f};
    glm::mat3 turn{1.0f};      // camera space to the world: columns right, down, forward
    float focal_640 = 255.0f;  // the distance to the screen of a 640-pixel-wide image

    // The seed's 255 for a 640-pixel screen. Scaling it with the width keeps the horizontal
    // field of view, 2 atan(320/255) = 102.9 degrees, at any --size.
    float focal() const { return focal_640 * static_cast<float>(width) / 640.0f; }

    // The direction through pixel (x, y), before normalizing. Its components are whole
    // numbers (and focal), so they are exact in float.
    vec3 through_pixel(int x, int y) const
    {
        return {static_cast<float>(x - width / 2), static_cast<float>(y - height / 2), focal()};
    }

    // What the direction table stores, computed on the spot (in camera space: the table turns
    // it into the world, for a camera that looks elsewhere).
    vec3 direction(int x, int y) const { return glm::normalize(through_pixel(x, y)); }

    // A camera-space vector in the world (the seed's camera: the vector itself, untouched).
    vec3 to_world(const vec3& v) const { return turn == glm::mat3(1.0f) ? v : turn * v; }
};

// What is wrong with a camera at `eye` looking at `target` with `up` up the screen, or "".
inline std::string camera_problem(const vec3& eye, const vec3& target, const vec3& up)
{
    const dvec3 forward = dvec3(target) - dvec3(eye);
    const double ahead = glm::length(forward);
    if (!(ahead > 0.0) || !std::isfinite(ahead)) return "look_at must be another point than eye";
    const double side = glm::length(glm::cross(forward / ahead, dvec3(up)));
    if (!(side > 1e-6 * glm::length(dvec3(up))) || !std::isfinite(side))
        return "up must not be zero nor point along the view (from eye to look_at)";
    return "";
}

// The camera at `eye` looking at `target`, with `up` pointing up the screen, and a horizontal
// field of view of `fov_degrees` (none: the seed's, 102.9 degrees, with its focal 255 exactly).
// The axes are worked out in double and rounded once; for the seed's own eye, target and up
// they are exactly the world's axes, so the seed's camera draws the same bytes.
inline Camera looking_at(const vec3& eye, const vec3& target, const vec3& up, std::optional<float> fov_degrees)
{
    const dvec3 forward = glm::normalize(dvec3(target) - dvec3(eye));
    const dvec3 right = glm::normalize(glm::cross(forward, dvec3(up)));  // y down: up is -y
    const dvec3 down = glm::cross(forward, right);
    Camera c;
    c.eye = eye;
    c.turn = glm::mat3(vec3(right), vec3(down), vec3(forward));
    if (fov_degrees) {
        const double half = *fov_degrees * 3.14159265358979323846 / 360.0;
        c.focal_640 = static_cast<float>(320.0 / std::tan(half));
    }
    return c;
}

class DirectionTable {
public:
    //! region build_table
    explicit DirectionTable(const Camera& camera)
        : width_(camera.width), height_(camera.height),
          directions_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_))
    {
        for (int y = 0; y < height_; ++y)
            for (int x = 0; x < width_; ++x) directions_[index(x, y)] = camera.direction(x, y);
        turn_into_world(camera);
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
    // A camera that looks elsewhere: each direction turned by its axes (a turn keeps lengths,
    // so no normalize). The seed's camera has no turn, and its table is left as computed.
    void turn_into_world(const Camera& camera)
    {
        if (camera.turn == glm::mat3(1.0f)) return;
        for (vec3& d : directions_) d = camera.to_world(d);
    }

    int width_;
    int height_;
    std::vector<vec3> directions_;
};

}  // namespace raystep
