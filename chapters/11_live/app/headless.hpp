// The headless run: the camera flies a scripted path (chapters/11_live/paths.hpp, or an event
// script from the seed's camera or a scene file's) for --frames frames with no window and no
// display, and the report says how fast: the benchmark. Each live frame is followed by one
// frame of the same renderer (chapter 10's, unless a later chapter gives its own) on that
// starting camera, so the two are timed under the same load and their ratio survives a change
// of machine. The scene stays --scene (or
// --scene-file): keys 1-6, like P, H, F5 and Esc, are the window's, and a script for the
// headless run may not use them.
#pragma once

#include <string>
#include <vector>

#include "chapters/11_live/app/events.hpp"
#include "chapters/11_live/app/frame_clock.hpp"
#include "chapters/11_live/live_view.hpp"
#include "chapters/11_live/paths.hpp"
#include "common/shell/progress.hpp"
#include "common/shell/report.hpp"

namespace raystep::live {

struct Flight {
    std::string path = "still";
    std::vector<ScriptEvent> events;  // applied from the start camera (path still only)
    Camera start;  // where the still path stands, and chapter 10's frame's camera: the seed's, or a scene file's
    int passes = 64;
    bool compare = true;  // time chapter 10's frames too
    MakeRenderer renderer = chapter10_frames;  // what draws the frames
};

struct FlightResult {
    FrameClock live;
    Timing chapter08;
    Counters last;          // the last frame's counts
    std::uint64_t rays = 0;  // every ray of every live frame
    int passes = 0;          // frames averaged into the last picture
    int worst_input_frames = 0;  // the most frames from an event to a frame drawn with it
};

// What a key does that only the window has, or "" for a key the headless run obeys too.
inline std::string window_only(Action action)
{
    if (action == Action::scene) return "switches the scene";
    if (action == Action::screenshot) return "takes a screenshot";
    if (action == Action::help) return "shows or hides the help line";
    if (action == Action::reload) return "reads the scene file again";
    if (action == Action::quit) return "closes the window";
    return "";
}

// The events a headless run of `frames` frames would ignore, refused: one after its last
// frame, and a key that only the window has. A quit too: the headless run draws --frames
// frames, no fewer (a quit at frame 0 drew none).
inline void refuse_unused_events(const std::vector<ScriptEvent>& events, const std::string& name, int frames)
{
    for (const ScriptEvent& e : events) {
        const std::string where = event_place(name, e.line);
        if (e.frame >= frames)
            throw UsageError(where + "frame " + std::to_string(e.frame) +
                             " comes after the last frame drawn (--frames " + std::to_string(frames) + ")");
        if (e.kind == ScriptEvent::Kind::quit)
            throw UsageError(where + "quit closes the window: needs --window (the headless run draws --frames frames)");
        if (e.kind != ScriptEvent::Kind::key) continue;
        const std::string only = window_only(control_for_key(e.key)->action);
        if (!only.empty())
            throw UsageError(std::string(where).append("key ").append(e.key).append(" ").append(only).append(": needs --window"));
    }
}

inline std::uint64_t rays_of(const Counters& c) { return c.primary_rays + c.shadow_rays + c.reflection_rays; }

//! region fly
inline FlightResult fly(const Scene& scene, const Flight& flight, int frames, fast::Settings settings,
                        Image& out, Progress& progress)
{
    const int width = out.width(), height = out.height();
    LiveView view(scene, width, height, settings, flight.passes, flight.renderer);
    Camera start = flight.start;
    start.width = width;
    start.height = height;
    const std::unique_ptr<FrameRenderer> chapter08 = flight.renderer(scene, start, settings);
    Image scratch(width, height);
    FlightResult result;
    std::vector<double> chapter08_ms;
    LiveState state;
    state.camera = state.home = look_camera_of(flight.start);
    std::size_t next_event = 0;
    const Stopwatch since_start;
    for (int f = 0; f < frames; ++f) {
        // The events that came after f frames: here they are seen at once, so the frame
        // drawn next is the first with their camera (one frame, where the window measures).
        const LookCamera before = state.camera;
        for (; next_event < flight.events.size() && flight.events[next_event].frame <= f; ++next_event)
            apply_event(state, flight.events[next_event]);
        if (state.quit) break;
        if (!(state.camera == before)) result.worst_input_frames = 1;
        const LookCamera camera = flight.path == "still" ? state.camera : path_camera(flight.path, f);

        Counters counters;
        const Stopwatch watch;
        view.frame(camera, out, counters);
        result.live.record(watch.elapsed_ms(), since_start.elapsed_ms());
        result.last = counters;
        result.rays += rays_of(counters);
        if (flight.compare) {
            Counters ignored;
            const Stopwatch watch08;
            chapter08->render(scratch, ignored);
            chapter08_ms.push_back(watch08.elapsed_ms());
        }
        progress.advance();
    }
    result.chapter08 = summarize(chapter08_ms);
    result.passes = view.passes_done();
    return result;
}
//! endregion

}  // namespace raystep::live
