// Chapter 11 without a window: the camera's maths, the turned table, the scripted path, the
// keys and event scripts, progressive refinement and the frame clock. Compiled with chapter
// 10's flags (tests/CMakeLists.txt), since it draws with chapter 10's renderer.
#include <doctest/doctest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstring>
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

std::vector<LookCamera> some_cameras()
{
    std::vector<LookCamera> cameras;
    for (float yaw : {0.0f, 0.3f, -1.2f, 2.9f})
        for (float pitch : {0.0f, 0.5f, -1.0f, kMaxPitch}) {
            LookCamera c;
            c.position = {10.0f * yaw, -5.0f, 300.0f * pitch};
            c.yaw = yaw;
            c.pitch = pitch;
            cameras.push_back(c);
        }
    return cameras;
}

fast::Settings test_settings()
{
    fast::Settings s;
    s.max_depth = kBenchMaxDepth;
    s.threads = 2;
    return s;
}

}  // namespace

TEST_CASE("the look-at camera: the seed's camera at yaw 0 and pitch 0, an orthonormal right-handed basis at any angle")
{
    CHECK(turn_of(LookCamera{}) == glm::mat3(1.0f));  // exactly: chapter 10's table is not touched
    for (const LookCamera& c : some_cameras()) {
        const glm::mat3 m = turn_of(c);
        for (int i = 0; i < 3; ++i) {
            CHECK(glm::length(m[i]) == doctest::Approx(1.0f).epsilon(1e-6));
            for (int j = i + 1; j < 3; ++j) CHECK(std::abs(glm::dot(m[i], m[j])) < 1e-6f);
        }
        CHECK(glm::determinant(m) == doctest::Approx(1.0f).epsilon(1e-6));
        CHECK(m[0].y == 0.0f);  // the right axis stays level: no roll
        CHECK(m[1].y >= 0.0f);  // "down" points down the world's y (the seed's y is down)
    }
    const LookCamera at = looking_at({100.0f, -50.0f, -400.0f}, {0.0f, 0.0f, 0.0f});
    const vec3 to_target = glm::normalize(-at.position);
    CHECK(glm::length(forward_of(at) - to_target) < 1e-6f);
}

TEST_CASE("pitch stops at 89 degrees up and down, and yaw wraps")
{
    CHECK(turned(LookCamera{}, 0.0f, 10.0f).pitch == kMaxPitch);
    CHECK(turned(LookCamera{}, 0.0f, -10.0f).pitch == -kMaxPitch);
    CHECK(dragged(LookCamera{}, 0, -100000).pitch == kMaxPitch);  // dragging up looks up
    CHECK(kMaxPitch < 1.5707963f);
    const LookCamera spun = turned(LookCamera{}, 7.0f, 0.0f);
    CHECK(std::abs(spun.yaw) <= 3.1416f);
    CHECK(glm::length(forward_of(spun) - forward_of(turned(LookCamera{}, 7.0f - 6.2831853f, 0.0f))) < 1e-5f);
}

TEST_CASE("the turned table equals the table recomputed and normalised, within 4 ulp of 1")
{
    const int w = 96, h = 64;
    const fast::DirectionTableSoA seed(Camera{.width = w, .height = h});
    fast::DirectionTableSoA turned = seed, recomputed = seed;
    float worst = 0.0f;
    for (const LookCamera& c : some_cameras()) {
        fast::turn_table(seed, turn_of(c), turned);
        recompute_table(w, h, kSeedFocal, turn_of(c), recomputed);
        for (std::size_t k = 0; k < seed.x.size(); ++k) {
            if (static_cast<int>(k) % seed.stride >= w) continue;  // padding
            worst = std::max({worst, std::abs(turned.x[k] - recomputed.x[k]), std::abs(turned.y[k] - recomputed.y[k]),
                              std::abs(turned.z[k] - recomputed.z[k])});
            const float length2 = turned.x[k] * turned.x[k] + turned.y[k] * turned.y[k] + turned.z[k] * turned.z[k];
            CHECK(std::abs(length2 - 1.0f) < 8 * FLT_EPSILON);  // still unit, with no square root
        }
    }
    MESSAGE("largest difference: " << worst / FLT_EPSILON << " ulp of 1");
    CHECK(worst <= 4 * FLT_EPSILON);
}

TEST_CASE("a packet's directions turned in registers have glm's bits, the whole table's")
{
    const int w = 96, h = 64;
    const fast::DirectionTableSoA seed(Camera{.width = w, .height = h});
    fast::DirectionTableSoA turned = seed;
    int wrong = 0;
    for (const LookCamera& c : some_cameras()) {
        fast::turn_table(seed, turn_of(c), turned);
        for (std::size_t at = 0; at + simd::kLanes <= seed.x.size(); at += simd::kLanes) {
            simd::floatv x, y, z;
            std::memcpy(&x, &seed.x[at], sizeof x);
            std::memcpy(&y, &seed.y[at], sizeof y);
            std::memcpy(&z, &seed.z[at], sizeof z);
            fast::turn_lanes(turn_of(c), x, y, z);
            for (int l = 0; l < simd::kLanes; ++l) {
                const std::size_t k = at + static_cast<std::size_t>(l);
                wrong += std::bit_cast<std::uint32_t>(x[l]) != std::bit_cast<std::uint32_t>(turned.x[k]) ||
                         std::bit_cast<std::uint32_t>(y[l]) != std::bit_cast<std::uint32_t>(turned.y[k]) ||
                         std::bit_cast<std::uint32_t>(z[l]) != std::bit_cast<std::uint32_t>(turned.z[k]);
            }
        }
    }
    CHECK(wrong == 0);
}

TEST_CASE("the camera-space table through the corners is chapter 10's table, bit for bit")
{
    const fast::DirectionTableSoA seed(Camera{.width = 50, .height = 30});
    const fast::DirectionTableSoA ours = camera_table(50, 30, kSeedFocal, Offset{0.0f, 0.0f});
    CHECK(ours.stride == seed.stride);
    CHECK(ours.x == seed.x);
    CHECK(ours.y == seed.y);
    CHECK(ours.z == seed.z);
}

TEST_CASE("the orbit moves and turns every frame, at the seed's distance from the point it looks at")
{
    for (int f = 0; f < kOrbitFrames; ++f) {
        const LookCamera a = orbit_camera(f), b = orbit_camera(f + 1);
        CHECK(a.position != b.position);
        CHECK(a.yaw != b.yaw);
        CHECK(glm::length(a.position) == doctest::Approx(kOrbitRadius).epsilon(1e-5));
        CHECK(glm::length(forward_of(a) + glm::normalize(a.position)) < 1e-5f);
    }
    CHECK(path_camera("still", 17) == LookCamera{});
    CHECK_THROWS_AS(path_camera("spiral", 0), SettingError);
}

TEST_CASE("keys: each moves the camera its way, R resets, the field of view stays in its limits")
{
    LiveState s;
    press(s, *control_for_key("w"));
    CHECK(s.camera.position == vec3(0.0f, 0.0f, -600.0f + kStep));
    press(s, *control_for_key("d"));
    CHECK(s.camera.position.x == kStep);
    press(s, *control_for_key("e"));
    CHECK(s.camera.position.y == -kStep);  // up is -y
    for (int i = 0; i < 100; ++i) press(s, *control_for_key("plus"));
    CHECK(s.camera.focal == kMinFocal);
    for (int i = 0; i < 100; ++i) press(s, *control_for_key("minus"));
    CHECK(s.camera.focal == kMaxFocal);
    press(s, *control_for_key("r"));
    CHECK(s.camera == LookCamera{});
    press(s, *control_for_key("4"));
    CHECK(s.scene == 3);
    press(s, *control_for_key("6"));  // the last scene: chapter 09's glass
    CHECK(s.scene == 5);
    CHECK(scene_names().size() == 6);
    press(s, *control_for_key("h"));
    CHECK_FALSE(s.help);
    press(s, *control_for_key("p"));
    CHECK(s.screenshots == 1);
    press(s, *control_for_key("escape"));
    CHECK(s.quit);
    CHECK_FALSE(control_for_key("x"));
    CHECK_FALSE(control_for_key("7"));
}

TEST_CASE("event scripts: keys, drags and quit by frame, and a bad line names the file and the line")
{
    std::istringstream good("# a comment\n\n2 key w\n2 drag 5 -3  # turn\n9 quit\n");
    const std::vector<ScriptEvent> events = parse_events(good, "s.txt");
    REQUIRE(events.size() == 3);
    CHECK(events[0].frame == 2);
    CHECK(events[0].key == "w");
    CHECK(events[1].kind == ScriptEvent::Kind::drag);
    CHECK(events[1].dx == 5);
    CHECK(events[1].dy == -3);
    CHECK(events[2].kind == ScriptEvent::Kind::quit);
    const std::vector<std::pair<std::string, std::string>> bad{
        {"3 key x\n", "--events s.txt line 1: expected 'key NAME', 'drag DX DY' or 'quit', got '3 key x'"},
        {"1 key w\n0 key w\n", "--events s.txt line 2: frame 0 comes before frame 1"},
        {"-1 quit\n", "--events s.txt line 1: frame: -1 is out of range (0 to 100000)"},
        {"1 drag 2\n", "--events s.txt line 1: expected 'key NAME', 'drag DX DY' or 'quit', got '1 drag 2'"},
        {"1 drag 2 y\n", "--events s.txt line 1: dy: expected a whole number, got 'y'"},
        {"1 quit now\n", "--events s.txt line 1: expected 'key NAME', 'drag DX DY' or 'quit', got '1 quit now'"},
    };
    for (const auto& [text, message] : bad) {
        std::istringstream in(text);
        CHECK_THROWS_WITH_AS(parse_events(in, "s.txt"), message.c_str(), UsageError);
    }
}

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
