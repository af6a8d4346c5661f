// The headless run: the camera flies a scripted path (chapters/11_live/paths.hpp, or an event
// script from the seed's camera) for --frames frames with no window and no display, and the
// report says how fast: the benchmark. Each live frame is followed by one frame of chapter
// 10's renderer on the seed's camera, so the two are timed under the same load and their
// ratio survives a change of machine. The scene stays --scene (keys 1-6 change the window's).
#pragma once

#include <string>
#include <vector>

#include "chapters/10_fast/renderer.hpp"
#include "chapters/11_live/events.hpp"
#include "chapters/11_live/frame_clock.hpp"
#include "chapters/11_live/live_view.hpp"
#include "chapters/11_live/paths.hpp"
#include "common/shell/progress.hpp"
#include "common/shell/timing.hpp"

namespace raystep::live {

struct Flight {
    std::string path = "still";
    std::vector<ScriptEvent> events;  // applied from the seed's camera (path still only)
    int passes = 64;
    bool compare = true;  // time chapter 10's frames too
};

struct FlightResult {
    FrameClock live;
    Timing chapter08;
    Counters last;          // the last frame's counts
    std::uint64_t rays = 0;  // every ray of every live frame
    int passes = 0;          // frames averaged into the last picture
    int worst_input_frames = 0;  // the most frames from an event to a frame drawn with it
};

inline std::uint64_t rays_of(const Counters& c) { return c.primary_rays + c.shadow_rays + c.reflection_rays; }

//! region fly
inline FlightResult fly(const Scene& scene, const Flight& flight, int frames, fast::Settings settings,
                        Image& out, Progress& progress)
{
    const int width = out.width(), height = out.height();
    LiveView view(scene, width, height, settings, flight.passes);
    const fast::Renderer chapter08(scene, Camera{.width = width, .height = height}, settings);
    Image scratch(width, height);
    FlightResult result;
    std::vector<double> chapter08_ms;
    LiveState state;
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
            chapter08.render(scratch, ignored);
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
