// Chapter 11's frames without a window: progressive refinement (the offsets, the accumulator, a
// still view closing on chapter 08's reference), headless input reaching the next frame, and
// the frame clock. Compiled with chapter 10's flags (tests/cmake/unit.cmake), since it
// draws with chapter 10's renderer.
#include <doctest/doctest.h>

#include <cmath>
#include <set>
#include <sstream>

#include "chapters/10_fast/scenes.hpp"
#include "chapters/08_antialiasing/image_error.hpp"
#include "chapters/08_antialiasing/uniform.hpp"
#include "chapters/11_live/app/events.hpp"
#include "chapters/11_live/app/frame_clock.hpp"
#include "chapters/11_live/app/headless.hpp"
#include "chapters/11_live/live_lab.hpp"

using namespace raystep;
using namespace raystep::live;

namespace {

fast::Settings test_settings()
{
    fast::Settings s;
    s.max_depth = kBenchMaxDepth;
    s.threads = 2;
    return s;
}

}  // namespace

TEST_CASE("refinement offsets: frame 0 at the corner, then one cycle visits each of the 16 cells once")
{
    CHECK(pass_offset(0).u == 0.0f);
    CHECK(pass_offset(0).v == 0.0f);
    std::set<int> cells;
    for (int k = 1; k <= kCells; ++k) {
        const Offset o = pass_offset(k);
        REQUIRE(o.u >= 0.0f);
        REQUIRE(o.u < 1.0f);
        REQUIRE(o.v >= 0.0f);
        REQUIRE(o.v < 1.0f);
        cells.insert(static_cast<int>(o.v * 4.0f) * 4 + static_cast<int>(o.u * 4.0f));
    }
    CHECK(cells.size() == 16);
    // The first four fall in the four quarters of the pixel.
    std::set<int> quarters;
    for (int k = 1; k <= 4; ++k) quarters.insert((pass_offset(k).v >= 0.5f) * 2 + (pass_offset(k).u >= 0.5f));
    CHECK(quarters.size() == 4);
}

TEST_CASE("the accumulator averages light, not bytes: every byte comes back, black and white make 188")
{
    Image ramp(256, 1), out(256, 1);
    for (int b = 0; b < 256; ++b) {
        const auto v = static_cast<std::uint8_t>(b);
        ramp.set_bytes(b, 0, v, v, v);
    }
    Accumulator sum(256, 1);
    for (int k = 0; k < 3; ++k) sum.add(ramp);
    sum.develop(out);
    CHECK(out.bytes() == ramp.bytes());

    Image black(1, 1), white(1, 1), grey(1, 1);
    white.set_bytes(0, 0, 255, 255, 255);
    Accumulator half(1, 1);
    half.add(black);
    half.add(white);
    half.develop(grey);
    CHECK(grey.pixel(0, 0)[0] == 188);  // half the light is sRGB 0.735, not the bytes' 128
    half.clear();
    CHECK(half.frames() == 0);
    // After a clear (the camera moved), the sums are not zeroed but rewritten: one frame
    // develops to itself, and two to their average, with nothing left of the frames before.
    half.add(white);
    half.develop(grey);
    CHECK(grey.bytes() == white.bytes());
    half.add(black);
    half.develop(grey);
    CHECK(grey.pixel(0, 0)[0] == 188);
    half.clear();
    half.add(black);
    half.add(black);
    half.develop(grey);
    CHECK(grey.bytes() == black.bytes());
}

TEST_CASE("a still view after 16 frames is closer to chapter 08's reference than its first frame, and motion starts again")
{
    const Scene scene = scene_by_name("chapter07");
    const int w = 96, h = 72;
    const Camera camera{.width = w, .height = h};
    // Chapter 08's reference: 64 stratified samples a pixel, the checker point-sampled as here.
    const View reference_view{scene, camera, trace_settings_for(scene, kBenchMaxDepth), false};
    Film film(w, h);
    Counters tally;
    render_uniform(reference_view, Pattern::stratified, 64, 2, film, tally, 1);
    const Image reference = film.developed();

    LiveView view(scene, w, h, test_settings(), 64);
    Image out(w, h), first(w, h);
    Counters counters;
    view.frame(LookCamera{}, first, counters);
    for (int k = 1; k < 16; ++k) view.frame(LookCamera{}, out, counters);
    CHECK(view.passes_done() == 16);
    const double error_1 = image_error(first, reference).all.rmse, error_16 = image_error(out, reference).all.rmse;
    MESSAGE("rms error against the reference: frame 1 " << error_1 << ", after 16 frames " << error_16);
    CHECK(error_16 < 0.3 * error_1);

    view.frame(moved(LookCamera{}, 1.0f, 0.0f, 0.0f), out, counters);
    CHECK(view.passes_done() == 1);
}

TEST_CASE("headless input reaches the picture in the next frame")
{
    const Scene scene = scene_by_name("bench");
    Image before(64, 48), after(64, 48);
    Progress quiet("test", "frame", 3, true);
    Flight still;
    still.passes = 1;
    still.compare = false;
    fly(scene, still, 2, test_settings(), before, quiet);
    std::istringstream script("1 key w\n");
    Flight moving = still;
    moving.events = parse_events(script, "script");
    const FlightResult r = fly(scene, moving, 2, test_settings(), after, quiet);
    CHECK(r.worst_input_frames == 1);
    CHECK(before.bytes() != after.bytes());
}

TEST_CASE("the frame clock: the overlay's last second and the report's median come from the same frames")
{
    FrameClock clock;
    for (int i = 0; i < 10; ++i) clock.record(2.0, 200.0 * i);  // 10 frames over 1.8 s
    CHECK(clock.recent_fps() == 5);                         // ended at 1000 < t <= 1800
    CHECK(clock.recent_ms() == 2.0);
    clock.record(8.0, 1900.0);
    CHECK(clock.timing().runs == 11);
    CHECK(clock.timing().median_ms == 2.0);
    CHECK(clock.timing().min_ms == 2.0);
}
