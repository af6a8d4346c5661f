// One live frame: chapter 10's renderer (or a later chapter's, frame_renderer.hpp) pointed
// along the camera, and while the camera rests, the frames averaged
// (chapters/11_live/refine.hpp). The window's render thread and the headless run both draw
// through this class.
#pragma once

#include <algorithm>
#include <memory>
#include <utility>

#include "chapters/11_live/frame_renderer.hpp"
#include "chapters/11_live/look_camera.hpp"
#include "chapters/11_live/refine.hpp"

namespace raystep::live {

class LiveView {
public:
    // `passes`: how many frames a still view averages (1: no refinement); `make`: the renderer.
    LiveView(const Scene& scene, int width, int height, const fast::Settings& settings, int passes,
             MakeRenderer make = chapter10_frames)
        : width_(width), height_(height), settings_(settings), passes_(passes), make_(std::move(make)),
          frame_(width, height), sum_(width, height)
    {
        set_scene(scene);
    }

    // A new scene, drawn from the next frame on with `settings` (a scene file's own depth),
    // its refinement started again.
    void set_scene(const Scene& scene, const fast::Settings& settings)
    {
        settings_ = settings;
        set_scene(scene);
    }

    void set_scene(const Scene& scene)
    {
        renderer_ = make_(scene, Camera{.width = width_, .height = height_}, settings_);
        table_focal_ = kSeedFocal;  // the renderer's own table: the seed's, through the corners
        table_pass_ = 0;
        first_ = true;
    }

    //! region frame
    // Draws camera `c` into `out`: one new frame, averaged with the frames before it while
    // the camera has not moved since them.
    void frame(const LookCamera& c, Image& out, Counters& counters)
    {
        if (first_ || !(c == last_)) {  // moved, turned or zoomed: start again from one sample
            sum_.clear();
            pass_ = 0;
        }
        first_ = false;
        last_ = c;
        if (converged() && sum_.frames() > 0) {  // nothing left to add
            sum_.develop(out);
            return;
        }
        const int pass = std::min(pass_, passes_ - 1);  // without refinement: pass 0 again
        renderer_->set_view(c.position, turn_of(c));
        if (c.focal != table_focal_ || pass != table_pass_) {
            renderer_->set_camera_table(camera_table(width_, height_, c.focal, pass_offset(pass)));
            table_focal_ = c.focal;
            table_pass_ = pass;
        }
        renderer_->render(pass == 0 ? out : frame_, counters);
        if (passes_ > 1) sum_.add(pass == 0 ? out : frame_);
        if (pass > 0) sum_.develop(out);
        ++pass_;
    }
    //! endregion

    // The still view has all its passes: a new frame would add nothing.
    bool converged() const { return pass_ >= passes_; }
    int passes_done() const { return std::min(pass_, passes_); }

private:
    int width_, height_;
    fast::Settings settings_;
    int passes_;
    MakeRenderer make_;
    std::unique_ptr<FrameRenderer> renderer_;
    Image frame_;  // a refinement frame, before it is averaged in
    Accumulator sum_;
    LookCamera last_;
    bool first_ = true;
    int pass_ = 0;  // frames averaged so far for last_
    float table_focal_ = kSeedFocal;
    int table_pass_ = 0;
};

}  // namespace raystep::live
