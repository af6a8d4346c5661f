// What the keys and the mouse do to the camera, apart from the window that reports them, so
// a test can press the keys without one. --help prints kKeyHelp.
#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>

#include "chapters/11_live/look_camera.hpp"

namespace raystep::live {

enum class Action { forward, back, left, right, up, down, wider, narrower, reset, screenshot, help, scene, quit };

inline constexpr float kStep = 20.0f;          // world units a key press moves the camera
inline constexpr float kTurnPerPixel = 0.004f;  // radians a pixel of mouse drag turns it
inline constexpr float kZoom = 1.1f;            // focal length factor of a + or - press
inline constexpr float kMinFocal = 60.0f, kMaxFocal = 2000.0f;  // 158 to 18 degrees across

inline constexpr const char* kKeyHelp =
    "keys: W/S or Up/Down move ahead/back, A/D or Left/Right move sideways, E/Q up/down,\n"
    "      drag with the mouse to turn, +/- field of view, R the seed's camera again,\n"
    "      P screenshot, 1-6 scene, H help line on/off, Esc quit";

struct Control {
    Action action;
    int scene = 0;  // for Action::scene: 0 to 5
};

// The key names of the event scripts and of the window, lower case: w, up, plus, 1, escape...
inline std::optional<Control> control_for_key(std::string_view key)
{
    if (key == "w" || key == "up") return Control{Action::forward};
    if (key == "s" || key == "down") return Control{Action::back};
    if (key == "a" || key == "left") return Control{Action::left};
    if (key == "d" || key == "right") return Control{Action::right};
    if (key == "e") return Control{Action::up};
    if (key == "q") return Control{Action::down};
    if (key == "plus") return Control{Action::wider};
    if (key == "minus") return Control{Action::narrower};
    if (key == "r") return Control{Action::reset};
    if (key == "p") return Control{Action::screenshot};
    if (key == "h") return Control{Action::help};
    if (key == "escape") return Control{Action::quit};
    if (key.size() == 1 && key[0] >= '1' && key[0] <= '6') return Control{Action::scene, key[0] - '1'};
    return std::nullopt;
}

//! region apply
// The camera after a key's action (the actions that are not about the camera leave it).
inline LookCamera apply(const LookCamera& c, Action action)
{
    switch (action) {
    case Action::forward: return moved(c, kStep, 0.0f, 0.0f);
    case Action::back: return moved(c, -kStep, 0.0f, 0.0f);
    case Action::left: return moved(c, 0.0f, -kStep, 0.0f);
    case Action::right: return moved(c, 0.0f, kStep, 0.0f);
    case Action::up: return moved(c, 0.0f, 0.0f, kStep);
    case Action::down: return moved(c, 0.0f, 0.0f, -kStep);
    case Action::wider: {  // a shorter focal length sees more
        LookCamera w = c;
        w.focal = std::max(kMinFocal, c.focal / kZoom);
        return w;
    }
    case Action::narrower: {
        LookCamera n = c;
        n.focal = std::min(kMaxFocal, c.focal * kZoom);
        return n;
    }
    case Action::reset: return LookCamera{};
    default: return c;
    }
}

// A drag of (dx, dy) pixels: right turns right, up looks up.
inline LookCamera dragged(const LookCamera& c, int dx, int dy)
{
    return turned(c, kTurnPerPixel * static_cast<float>(dx), -kTurnPerPixel * static_cast<float>(dy));
}
//! endregion

// Everything the keys change.
struct LiveState {
    LookCamera camera;
    int scene = 0;
    bool help = true;  // the help line on screen
    bool quit = false;
    int screenshots = 0;  // asked for so far
};

inline void press(LiveState& s, Control control)
{
    switch (control.action) {
    case Action::scene: s.scene = control.scene; break;
    case Action::help: s.help = !s.help; break;
    case Action::quit: s.quit = true; break;
    case Action::screenshot: ++s.screenshots; break;
    default: s.camera = apply(s.camera, control.action);
    }
}

}  // namespace raystep::live
