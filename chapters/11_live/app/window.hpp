// The window: SDL2 (Debian's libsdl2-dev), a streaming texture, and two threads. The render
// thread draws frame after frame into a back buffer with chapter 10's renderer and its own
// threads (or a later chapter's renderer: frame_renderer.hpp) and swaps it with the front
// buffer under the mutex; the main thread handles the events, shows the newest front buffer
// with the overlay drawn into its pixels, and never waits for a frame. docs/11-live.md draws
// the picture of the two threads.
#pragma once

#include <SDL.h>
#include <signal.h>

#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "chapters/11_live/app/event_loop.hpp"
#include "chapters/11_live/app/screen.hpp"
#include "chapters/11_live/app/shared.hpp"
#include "common/shell/program.hpp"

namespace raystep::live {

extern "C" inline void on_stop_signal(int signal_number) { g_stop_signal.store(signal_number); }

// SIGINT, SIGTERM and SIGHUP close the window as Esc does (a screenshot under way is finished);
// a signal the program was started with ignored (nohup) stays ignored.
inline void stop_on_signals()
{
    interrupt::install_once();  // first, so a later screenshot does not replace the handlers below
    struct sigaction stop {};
    stop.sa_handler = on_stop_signal;
    ::sigemptyset(&stop.sa_mask);
    for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction old {};
        if (::sigaction(signal_number, nullptr, &old) == 0 && old.sa_handler != SIG_IGN)
            ::sigaction(signal_number, &stop, nullptr);
    }
}

// After the window has closed: the end a signal has by default, so that the shell sees the
// program killed by it (exit status 128 + N), as for every other chapter.
inline void die_of(int signal_number)
{
    struct sigaction fallback {};
    fallback.sa_handler = SIG_DFL;
    ::sigemptyset(&fallback.sa_mask);
    ::sigaction(signal_number, &fallback, nullptr);
    ::raise(signal_number);
}

//! region render_loop
// The render thread: waits for something to draw (a new camera, or a still view that is not
// yet refined), draws it into `back`, and swaps it with the front buffer.
inline void render_loop(Shared& shared, const WindowSetup& setup)
{
    const SceneMenu& menu = setup.menu;
    const bool from_file = setup.scene == kFileScene;
    LiveView view(from_file ? setup.file->scene : menu.scene(menu.names[static_cast<std::size_t>(setup.scene)]),
                  setup.width, setup.height, from_file ? settings_for_file(setup.settings, *setup.file) : setup.settings,
                  setup.passes, menu.renderer);
    Image back(setup.width, setup.height);
    int scene = setup.scene;
    std::shared_ptr<const FileScene> file = setup.file;  // the scene file's reading drawn
    std::uint64_t drawn = ~std::uint64_t{0};
    const Stopwatch since_start;
    for (;;) {
        LiveState wanted;
        std::uint64_t version = 0;
        std::shared_ptr<const FileScene> wanted_file;
        {
            std::unique_lock<std::mutex> lock(shared.mutex);
            shared.wake.wait(lock, [&] { return shared.stop || shared.version != drawn || !view.converged(); });
            if (shared.stop) return;
            wanted = shared.wanted;
            version = shared.version;
            wanted_file = shared.file;
        }
        // Another scene, or the scene file read again (F5): its renderer prepared anew.
        if (wanted.scene == kFileScene && (scene != kFileScene || wanted_file != file)) {
            file = wanted_file;
            view.set_scene(file->scene, settings_for_file(setup.settings, *file));
        } else if (wanted.scene != scene && wanted.scene != kFileScene) {
            view.set_scene(menu.scene(menu.names[static_cast<std::size_t>(wanted.scene)]), setup.settings);
        }
        scene = wanted.scene;
        Counters counters;
        const Stopwatch watch;
        view.frame(wanted.camera, back, counters);
        const double ms = watch.elapsed_ms();
        {
            const std::lock_guard<std::mutex> lock(shared.mutex);
            std::swap(shared.front, back);
            shared.front_version = version;
            shared.front_passes = view.passes_done();
            shared.fresh = true;
            ++shared.frames_done;
            if (version != drawn) shared.first_frames.emplace_back(version, shared.frames_done);
            shared.clock.record(ms, since_start.elapsed_ms());
            shared.last = counters;
        }
        drawn = version;
    }
}
//! endregion

// Runs the window until Esc, a closed window, a scripted quit or a signal.
inline WindowResult run_window(const WindowSetup& setup)
{
    stop_on_signals();
    SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");  // ours, above
    Screen screen(setup.width, setup.height);        // throws IoError without a display
    Shared shared(setup.width, setup.height);
    shared.wanted.scene = setup.scene;
    if (setup.file) shared.wanted.camera = shared.wanted.home = setup.file->start;
    shared.file = setup.file;
    std::exception_ptr failure;
    std::thread renderer([&] {
        try {
            render_loop(shared, setup);
        } catch (...) {
            failure = std::current_exception();
            const std::lock_guard<std::mutex> lock(shared.mutex);
            shared.stop = true;
        }
    });
    EventLoop loop(setup, shared, screen);
    loop.run();
    {
        const std::lock_guard<std::mutex> lock(shared.mutex);
        shared.stop = true;
    }
    shared.wake.notify_all();
    renderer.join();
    if (failure) std::rethrow_exception(failure);
    WindowResult result = loop.result();
    result.signal = g_stop_signal.load();
    return result;
}

}  // namespace raystep::live
