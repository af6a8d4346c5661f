// Chapter 11's controls without a window: what each key does to the camera, and event scripts
// read by frame, a bad line named by its file and number.
#include <doctest/doctest.h>

#include <cmath>
#include <set>
#include <sstream>

#include "chapters/10_fast/scenes.hpp"
#include "chapters/11_live/app/events.hpp"
#include "chapters/11_live/live_lab.hpp"

using namespace raystep;
using namespace raystep::live;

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

TEST_CASE("keys: the help line lists the scene keys and F5 only where they do something")
{
    const std::string all = key_help(static_cast<int>(scene_names().size()), true);  // chapter 11's
    CHECK(all.find("1-6 scene") != std::string::npos);
    CHECK(all.find("F5") != std::string::npos);
    const std::string one = key_help(1, false);  // chapter 12's: one scene, no scene file
    CHECK(one.find("scene") == std::string::npos);
    CHECK(one.find("F5") == std::string::npos);
    CHECK(one.find("P screenshot, H help line on/off, Esc quit") != std::string::npos);
    CHECK(key_help(3, false).find("1-3 scene, H") != std::string::npos);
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

TEST_CASE("a scene file's camera: R goes back to it, F5 is counted, the seed's camera is LookCamera{}")
{
    CHECK(look_camera_of(Camera{}) == LookCamera{});
    const LookCamera start = look_camera_of(looking_at(vec3(-250.0f, -150.0f, -450.0f), vec3(0.0f, 0.0f, 100.0f),
                                                       vec3(0.0f, -1.0f, 0.0f), 80.0f));
    const vec3 ahead = glm::normalize(vec3(250.0f, 150.0f, 550.0f));
    CHECK(glm::length(forward_of(start) - ahead) < 1e-6f);
    CHECK(start.focal == doctest::Approx(320.0 / std::tan(40.0 * 3.14159265358979 / 180.0)));
    LiveState s;
    s.camera = s.home = start;
    press(s, *control_for_key("w"));
    press(s, *control_for_key("r"));
    CHECK(s.camera == start);
    press(s, *control_for_key("f5"));
    CHECK(s.reloads == 1);
    CHECK(s.camera == start);
}
