// What the window's two threads share (chapters/11_live/app/window.hpp), and what each is given.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "chapters/10_fast/scenes.hpp"
#include "chapters/11_live/app/events.hpp"
#include "chapters/11_live/app/file_scene.hpp"
#include "chapters/11_live/app/frame_clock.hpp"
#include "chapters/11_live/controls.hpp"
#include "chapters/11_live/frame_renderer.hpp"
#include "chapters/11_live/live_view.hpp"

namespace raystep::live {

// SIGINT, SIGTERM or SIGHUP: the signal's number. The event loop ends as on Esc, and the
// program then dies of that signal (chapters/11_live/app/window.hpp).
inline std::atomic<int> g_stop_signal{0};

struct WindowSetup {
    int width = 640, height = 480;
    SceneMenu menu = chapter10_menu();
    int scene = 0;  // in menu.names, or kFileScene
    std::string scene_file;                // --scene-file's path ("": none), read again on F5
    bool scene_files = true;               // the program takes --scene-file (chapter 12's does not): F5 is a key
    std::shared_ptr<const FileScene> file;  // what it held when the window opened
    fast::Settings settings;
    int passes = 64;
    std::vector<ScriptEvent> events;
    std::string shots = ".";  // the screenshots' folder
    bool quiet = false;       // no line for each screenshot
};

struct WindowResult {
    Timing timing;              // every frame the render thread drew
    int frames = 0;
    Counters last;              // the last frame's counts
    int worst_input_frames = 0; // the most frames from an event to the first frame drawn with it
    int screenshots = 0;        // written
    int failed_screenshots = 0; // asked for and not written (each told on stderr)
    int reloads = 0;            // F5: the scene file read again and drawn
    int failed_reloads = 0;     // F5: the file refused (each told on stderr), the old scene kept
    int signal = 0;             // the signal that ended the window, or 0
};

// Everything below is read and written under `mutex`.
struct Shared {
    Shared(int width, int height) : front(width, height) {}

    std::mutex mutex;
    std::condition_variable wake;  // the render thread waits here for something to draw
    bool stop = false;
    // From the event loop: the live state wanted, and its version (one more each change).
    LiveState wanted;
    std::uint64_t version = 0;
    std::shared_ptr<const FileScene> file;  // the scene file as last read
    // From the render thread: the newest frame, which version it shows, how refined it is.
    Image front;
    std::uint64_t front_version = 0;
    int front_passes = 0;
    bool fresh = false;  // not yet shown
    int frames_done = 0;
    FrameClock clock;
    Counters last;
    // The frames that were the first drawn with a new version: (version, frame number).
    std::deque<std::pair<std::uint64_t, int>> first_frames;
};

}  // namespace raystep::live
