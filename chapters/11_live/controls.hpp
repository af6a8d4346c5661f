// What the keys and the mouse do to the camera, apart from the window that reports them, so
// a test can press the keys without one. --help prints key_help(6, true).
#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>

#include "chapters/11_live/look_camera.hpp"

namespace raystep::live {

enum class Action { forward, back, left, right, up, down, wider, narrower, reset, screenshot, help, scene, reload, quit };

inline constexpr float kStep = 20.0f;          // world units a key press moves the camera
inline constexpr float kTurnPerPixel = 0.004f;  // radians a pixel of mouse drag turns it
inline constexpr float kZoom = 1.1f;            // focal length factor of a + or - press
inline constexpr float kMinFocal = 60.0f, kMaxFocal = 2000.0f;  // 158 to 18 degrees across

// The keys a window answers, in three lines: the scene keys 1 to `scenes` where there is more
// than one scene, F5 where the window can read a scene file. (A window's help line lists no key
// that does nothing there.)
inline std::string key_help(int scenes, bool scene_file)
{
    std::string help = "keys: W/S or Up/Down move ahead/back, A/D or Left/Right move sideways, E/Q up/down,\n"
                       "      drag with the mouse to turn, +/- field of view, R the first view again,\n"
                       "      P screenshot, ";
    if (scenes > 1) help += "1-" + std::to_string(scenes) + " scene, ";
    if (scene_file) help += "F5 read the scene file again, ";
    return help + "H help line on/off, Esc quit";
}

struct Control {
    Action action;
    int scene = 0;  // for Action::scene: 0 to 5
};

// Every key by the name the event scripts and the window use, lower case. The window's table
// of SDL's keys (chapters/11_live/app/screen.hpp) has an entry for each, a test checks.
struct KeyControl {
    std::string_view key;
    Control control;
};
inline constexpr KeyControl kKeyControls[] = {
    {"w", {Action::forward}}, {"up", {Action::forward}}, {"s", {Action::back}}, {"down", {Action::back}},
    {"a", {Action::left}}, {"left", {Action::left}}, {"d", {Action::right}}, {"right", {Action::right}},
    {"e", {Action::up}}, {"q", {Action::down}}, {"plus", {Action::wider}}, {"minus", {Action::narrower}},
    {"r", {Action::reset}}, {"p", {Action::screenshot}}, {"h", {Action::help}}, {"f5", {Action::reload}},
    {"escape", {Action::quit}},
    {"1", {Action::scene, 0}}, {"2", {Action::scene, 1}}, {"3", {Action::scene, 2}},
    {"4", {Action::scene, 3}}, {"5", {Action::scene, 4}}, {"6", {Action::scene, 5}},
};

inline std::optional<Control> control_for_key(std::string_view key)
{
    for (const KeyControl& k : kKeyControls)
        if (k.key == key) return k.control;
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
    LookCamera home;  // where R goes: the seed's camera, or the scene file's
    int scene = 0;    // in the window's menu (chapter 10's scene_names()), or kFileScene
    bool help = true;  // the help line on screen
    bool quit = false;
    int screenshots = 0;  // asked for so far
    int reloads = 0;      // F5 presses so far
};

// LiveState::scene when the window draws --scene-file's scene.
inline constexpr int kFileScene = -1;

inline void press(LiveState& s, Control control)
{
    switch (control.action) {
    case Action::scene: s.scene = control.scene; break;
    case Action::help: s.help = !s.help; break;
    case Action::quit: s.quit = true; break;
    case Action::screenshot: ++s.screenshots; break;
    case Action::reload: ++s.reloads; break;
    case Action::reset: s.camera = s.home; break;
    default: s.camera = apply(s.camera, control.action);
    }
}

}  // namespace raystep::live
