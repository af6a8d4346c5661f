// The camera a learner flies: a position and two angles. Yaw turns it about the world's
// vertical (y, down the screen as in the seed), pitch tilts it up or down; camera space is the
// seed's (x right, y down, z forward), so yaw 0 and pitch 0 at (0,0,-600) is the seed's camera.
#pragma once

#include <algorithm>
#include <cmath>

#include "common/camera/camera.hpp"
#include "common/maths/vec.hpp"

namespace raystep::live {

// Pitch stops short of straight up or down: there "forward" and the vertical meet, and the
// right axis (the cross product of the two) would vanish.
inline constexpr float kMaxPitch = 1.5533430f;  // 89 degrees
inline constexpr float kSeedFocal = 255.0f;     // the seed's distance to the screen, 640 pixels wide

struct LookCamera {
    vec3 position{0.0f, 0.0f, -600.0f};
    float yaw = 0.0f;    // radians, positive turns right (towards +x)
    float pitch = 0.0f;  // radians, positive looks up (towards -y)
    float focal = kSeedFocal;

    bool operator==(const LookCamera&) const = default;
};

//! region basis
// The camera's axes in the world: the columns of the turn from camera space to the world.
inline vec3 forward_of(const LookCamera& c)
{
    return {std::cos(c.pitch) * std::sin(c.yaw), -std::sin(c.pitch), std::cos(c.pitch) * std::cos(c.yaw)};
}
inline vec3 right_of(const LookCamera& c) { return {std::cos(c.yaw), 0.0f, -std::sin(c.yaw)}; }

inline glm::mat3 turn_of(const LookCamera& c)
{
    const vec3 forward = forward_of(c), right = right_of(c);
    const vec3 down = glm::cross(forward, right);  // right-handed with y down: x cross y = z
    return glm::mat3(right, down, forward);
}
//! endregion

inline float clamp_pitch(float pitch) { return std::clamp(pitch, -kMaxPitch, kMaxPitch); }

// A step in camera terms: `ahead` along the view, `across` to the right, `up` against y.
inline LookCamera moved(LookCamera c, float ahead, float across, float up)
{
    c.position += ahead * forward_of(c) + across * right_of(c) + up * vec3(0.0f, -1.0f, 0.0f);
    return c;
}

inline LookCamera turned(LookCamera c, float yaw, float pitch)
{
    c.yaw = std::remainder(c.yaw + yaw, 2.0f * 3.14159265f);
    c.pitch = clamp_pitch(c.pitch + pitch);
    return c;
}

// The camera looking from `position` at `target`.
inline LookCamera looking_at(const vec3& position, const vec3& target)
{
    const vec3 d = glm::normalize(target - position);
    LookCamera c;
    c.position = position;
    c.yaw = std::atan2(d.x, d.z);
    c.pitch = clamp_pitch(std::asin(std::clamp(-d.y, -1.0f, 1.0f)));
    return c;
}

// The live camera where a still one (a scene file's) stands, looking along its forward axis
// with its field of view. The live camera keeps the horizon level, so a still camera rolled
// about its view (an `up` that leans sideways) starts level; the seed's camera is LookCamera{}.
inline LookCamera look_camera_of(const Camera& still)
{
    const vec3 forward = still.turn[2];
    LookCamera c;
    c.position = still.eye;
    c.yaw = std::atan2(forward.x, forward.z);
    c.pitch = clamp_pitch(std::asin(std::clamp(-forward.y, -1.0f, 1.0f)));
    c.focal = still.focal_640;
    return c;
}

}  // namespace raystep::live
