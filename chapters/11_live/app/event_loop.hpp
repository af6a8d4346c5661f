// The window's main thread: events in (the user's, and a script's pushed into SDL's queue),
// the newest frame out, with the frame rate and the help line drawn into its pixels.
#pragma once

#include <SDL.h>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "chapters/11_live/app/screen.hpp"
#include "chapters/11_live/app/screenshots.hpp"
#include "chapters/11_live/app/shared.hpp"
#include "common/image/label.hpp"
#include "common/shell/program.hpp"
#include "common/shell/publish.hpp"

namespace raystep::live {

// A script's event into SDL's queue, as the keyboard or the mouse would have sent it.
inline void push_event(const ScriptEvent& e)
{
    SDL_Event event{};
    if (e.kind == ScriptEvent::Kind::key) {
        event.type = SDL_KEYDOWN;
        event.key.state = SDL_PRESSED;
        event.key.keysym.sym = key_code(e.key);
    } else if (e.kind == ScriptEvent::Kind::drag) {
        event.type = SDL_MOUSEMOTION;
        event.motion.state = SDL_BUTTON_LMASK;
        event.motion.xrel = e.dx;
        event.motion.yrel = e.dy;
    } else {
        event.type = SDL_QUIT;
    }
    SDL_PushEvent(&event);
}

// The overlay's first line: the last second's frame rate, from the clock the report reads.
inline std::string rate_text(const FrameClock& clock, int passes, const std::string& scene)
{
    char text[160];
    std::snprintf(text, sizeof text, "%.0f fps  %.2f ms  %s  pass %d", clock.recent_fps(), clock.recent_ms(),
                  scene.c_str(), passes);
    return text;
}

// The frame rate at the top; the help line (empty: hidden) at the bottom.
inline void draw_overlay(Image& image, const std::string& rate, const std::string& help)
{
    const vec3 ink{1.0f, 1.0f, 0.85f}, backing{0.0f, 0.0f, 0.0f};
    fill_rect(image, 0, 0, label_width(rate, 1) + 8, kLabelLineHeight + 4, backing);
    draw_label(image, 4, 3, rate, 1, ink);
    if (help.empty()) return;
    const int lines = 3, top = image.height() - lines * kLabelLineHeight - 6;
    fill_rect(image, 0, top, label_width(help, 1) + 8, image.height(), backing);
    draw_label(image, 4, top + 3, help, 1, ink);
}

class EventLoop {
public:
    EventLoop(const WindowSetup& setup, Shared& shared, Screen& screen)
        : setup_(setup), shared_(shared), screen_(screen), shots_(setup.shots), file_(setup.file),
          picture_(setup.width, setup.height), shown_(setup.width, setup.height)
    {
        state_.scene = setup.scene;
        if (file_) state_.camera = state_.home = file_->start;
    }

    void run()
    {
        Uint32 last_title = 0;
        while (!state_.quit && g_stop_signal.load() == 0) {
            for (; next_event_ < setup_.events.size() && setup_.events[next_event_].frame <= presented_; ++next_event_)
                push_event(setup_.events[next_event_]);
            SDL_Event event;
            while (SDL_PollEvent(&event)) handle(event);
            const bool fresh = take_frame();
            write_screenshots();
            // A refined still view brings no new frames: the old one is shown again at 60 Hz,
            // so the overlay stays current and a script's frames go on being counted.
            if (fresh || redraw_ || SDL_GetTicks() - last_present_ >= 16) {
                present();
                if (SDL_GetTicks() - last_title >= 250) {
                    last_title = SDL_GetTicks();
                    screen_.set_title(std::string(RAYSTEP_CHAPTER) + ": " + rate_);
                }
            } else {
                SDL_Delay(1);  // nothing new: let the render thread have the core
            }
            if (stopped()) break;
        }
        finish_screenshots();
    }

    WindowResult result()
    {
        const std::lock_guard<std::mutex> lock(shared_.mutex);
        result_.timing = shared_.clock.timing();
        result_.frames = shared_.frames_done;
        result_.last = shared_.last;
        return result_;
    }

private:
    bool stopped()
    {
        const std::lock_guard<std::mutex> lock(shared_.mutex);
        return shared_.stop;  // the render thread failed
    }

    void handle(const SDL_Event& event)
    {
        const LiveState before = state_;
        if (event.type == SDL_QUIT ||
            (event.type == SDL_WINDOWEVENT && event.window.event == SDL_WINDOWEVENT_CLOSE)) {
            state_.quit = true;
        } else if (event.type == SDL_KEYDOWN) {
            if (const auto control = control_for_key(key_name(event.key.keysym.sym))) press(state_, *control);
            if (state_.scene >= static_cast<int>(setup_.menu.names.size())) state_.scene = before.scene;  // no such scene
            if (!setup_.scene_files) state_.reloads = before.reloads;  // F5 does nothing here
        } else if (event.type == SDL_MOUSEMOTION && (event.motion.state & SDL_BUTTON_LMASK) != 0) {
            state_.camera = dragged(state_.camera, event.motion.xrel, event.motion.yrel);
        }
        const bool reloaded = state_.reloads != before.reloads && reload();
        if (state_.help != before.help) redraw_ = true;
        if (reloaded || !(state_.camera == before.camera) || state_.scene != before.scene) publish();
        if (state_.screenshots != before.screenshots) shots_wanted_.push_back(version_);
    }

    //! region reload
    // F5: the scene file read again, with every check of the command line. Read, it replaces
    // the scene drawn (the render thread prepares it anew and starts refining again) and R's
    // view, while the camera stays where it is; refused, its one line goes to stderr and the
    // old scene stays on screen.
    bool reload()
    {
        if (setup_.scene_file.empty()) {
            std::cerr << RAYSTEP_CHAPTER << ": F5: no scene file to read again (--scene-file PATH names one)\n";
            return false;
        }
        try {
            file_ = std::make_shared<const FileScene>(read_file_scene(setup_.scene_file, RAYSTEP_CHAPTER));
        } catch (const std::exception&) {
            report_failure(RAYSTEP_CHAPTER);  // the line the command line prints for this file
            ++result_.failed_reloads;
            return false;
        }
        state_.scene = kFileScene;
        state_.home = file_->start;
        ++result_.reloads;
        return true;
    }
    //! endregion

    // The new state to the render thread, and a note of how many frames it had drawn.
    void publish()
    {
        {
            const std::lock_guard<std::mutex> lock(shared_.mutex);
            shared_.wanted = state_;
            shared_.file = file_;
            version_ = ++shared_.version;
            probes_.push_back({version_, shared_.frames_done});
        }
        shared_.wake.notify_one();
    }

    // The newest frame, if there is one not shown yet.
    bool take_frame()
    {
        {
            const std::lock_guard<std::mutex> lock(shared_.mutex);
            if (!shared_.fresh) return false;
            shared_.fresh = false;
            picture_ = shared_.front;
            picture_version_ = shared_.front_version;
            have_picture_ = true;
            rate_ = rate_text(shared_.clock, shared_.front_passes,
                              shared_.wanted.scene == kFileScene
                                  ? shared_.file->name
                                  : setup_.menu.names[static_cast<std::size_t>(shared_.wanted.scene)]);
            measure_inputs();
        }
        return true;
    }

    //! region input_frames
    // Each input's delay: the frames drawn from the moment it came to the first frame that
    // shows it (1: the next frame; 2: the frame under way still had the old camera).
    void measure_inputs()
    {
        while (!probes_.empty()) {
            auto first = shared_.first_frames.begin();
            while (first != shared_.first_frames.end() && first->first < probes_.front().version) ++first;
            if (first == shared_.first_frames.end()) return;  // not drawn yet
            result_.worst_input_frames = std::max(result_.worst_input_frames, first->second - probes_.front().frames_done);
            probes_.erase(probes_.begin());
        }
        shared_.first_frames.clear();
    }
    //! endregion

    // Screenshots asked for, once a frame drawn with everything asked before them is here
    // (not before the first frame: the picture is still black then): the picture without the
    // overlay, under a name of its own (chapters/11_live/app/screenshots.hpp). A failure is one
    // line on stderr, the window goes on, and the run ends with exit code 1.
    void write_screenshots()
    {
        while (have_picture_ && !shots_wanted_.empty() && shots_wanted_.front() <= picture_version_) {
            shots_wanted_.erase(shots_wanted_.begin());
            try {
                const std::string path = shots_.write(encode_png(picture_));
                ++result_.screenshots;
                if (!setup_.quiet) std::cout << RAYSTEP_CHAPTER << ": screenshot written " << path << '\n' << std::flush;
            } catch (const IoError& e) {
                ++result_.failed_screenshots;
                std::cerr << RAYSTEP_CHAPTER << ": error: " << e.what() << '\n';
            }
        }
    }

    // A quit or a signal right after P: the screenshot still waits for its frame.
    void finish_screenshots()
    {
        while (!shots_wanted_.empty() && !stopped()) {
            take_frame();
            write_screenshots();
            SDL_Delay(1);
        }
    }

    void present()
    {
        shown_ = picture_;
        draw_overlay(shown_, rate_, state_.help ? help_ : std::string());
        screen_.show(shown_);
        ++presented_;
        redraw_ = false;
        last_present_ = SDL_GetTicks();
    }

    struct Probe {
        std::uint64_t version;
        int frames_done;
    };

    const WindowSetup& setup_;
    Shared& shared_;
    Screen& screen_;
    ShotWriter shots_;
    LiveState state_;
    std::shared_ptr<const FileScene> file_;  // the scene file as last read, or none
    std::uint64_t version_ = 0;
    std::vector<Probe> probes_;
    std::vector<std::uint64_t> shots_wanted_;
    Image picture_, shown_;
    std::uint64_t picture_version_ = 0;
    bool have_picture_ = false;  // a frame has come
    std::string rate_;
    std::string help_ = key_help(static_cast<int>(setup_.menu.names.size()), setup_.scene_files);
    int presented_ = 0;
    std::size_t next_event_ = 0;
    bool redraw_ = false;
    Uint32 last_present_ = 0;
    WindowResult result_;
};

}  // namespace raystep::live
