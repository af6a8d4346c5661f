// The scripted camera paths of the headless run (--path): the benchmark flies one of them.
//   still  the seed's camera, never moving: the picture refines frame by frame.
//   orbit  the camera swings on an arc about the point (0,0,0) the seed's camera looks at,
//          turning to keep it in view: it moves and turns every frame, so the direction
//          table is turned every frame too.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "chapters/11_live/look_camera.hpp"
#include "common/maths/checks.hpp"

namespace raystep::live {

inline const std::vector<std::string>& path_names()
{
    static const std::vector<std::string> names{"still", "orbit"};
    return names;
}

inline constexpr int kOrbitFrames = 240;       // one swing there and back
inline constexpr float kOrbitSwing = 0.5f;     // radians either side of the seed's view
inline constexpr float kOrbitRadius = 600.0f;  // the seed's distance from the eye to (0,0,0)

//! region orbit
// Frame f of the orbit: at angle a on the circle of radius 600 about (0,0,0), looking at it.
// Frame 0 is the seed's view; no two frames in a row share a view.
inline LookCamera orbit_camera(int frame)
{
    const float a = kOrbitSwing * std::sin(6.2831853f * static_cast<float>(frame) / kOrbitFrames);
    return looking_at(kOrbitRadius * vec3(-std::sin(a), 0.0f, -std::cos(a)), vec3(0.0f));
}
//! endregion

inline LookCamera path_camera(const std::string& path, int frame)
{
    if (path == "still") return LookCamera{};
    if (path == "orbit") return orbit_camera(frame);
    throw SettingError("--path: unknown path '" + path + "'");
}

}  // namespace raystep::live
