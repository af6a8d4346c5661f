// Chapter 11's camera without a window: the look-at camera's maths, the table turned with it
// (in registers too), and the scripted orbit. Compiled with chapter 10's flags
// (tests/cmake/unit.cmake), since it draws with chapter 10's renderer.
#include <doctest/doctest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstring>

#include "chapters/10_fast/scenes.hpp"
#include "chapters/11_live/controls.hpp"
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
