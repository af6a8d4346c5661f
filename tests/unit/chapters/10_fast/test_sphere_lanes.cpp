// Chapter 10's sphere test in lanes against the scalar robust test it stands for: exact, and
// with one division per ray; where a times the half chord overflows; rays leaving or passing a
// sphere; and the float step off a surface.
// Built with chapter 10's own flags (-march=native), so it tests the code 10_fast runs.
#include <doctest/doctest.h>

#include <array>
#include <bit>
#include <cfloat>
#include <cmath>
#include <iterator>
#include <optional>
#include <random>

#include "chapters/10_fast/packet.hpp"
#include "common/shapes/sphere.hpp"
#include "tests/unit/chapters/10_fast/rim_rays.hpp"

using namespace raystep;
using namespace raystep::lanes_test;
using simd::floatv;
using simd::maskv;

TEST_CASE("the exact SIMD intersection gives the scalar robust intersection's bits; one division per ray stays within a few float steps")
{
    std::mt19937 gen(8);
    int compared = 0, hits = 0, close = 0;
    for (int round = 0; round < kRounds; ++round) {
        const RimRays r(gen);
        const maskv all = simd::all_lanes();
        const fast::LaneHits exact = fast::intersect_lanes<true, false>(r.p, r.offset(), r.radius * r.radius, all);
        const fast::LaneHits once = fast::intersect_lanes<true, true>(r.p, r.offset(), r.radius * r.radius, all);
        for (int l = 0; l < simd::kLanes; ++l) {
            const std::optional<float> t = intersect_robust(r.o[l], r.d[l], r.centre, r.radius);
            ++compared;
            REQUIRE(bool(t) == simd::lane_set(exact.hit, l));
            if (!t) continue;
            ++hits;
            CHECK(std::bit_cast<std::uint32_t>(*t) == std::bit_cast<std::uint32_t>(exact.t[l]));
            close += simd::lane_set(once.hit, l) && std::abs(once.t[l] - *t) <= 8e-7f * *t;
        }
    }
    CHECK(compared == 6400);
    CHECK(hits > 1000);
    CHECK(hits < 6000);
    CHECK(close >= hits - hits / 200);  // the grazing few may tip either way
}

TEST_CASE("a float step away along an offset, a packet at once, matches next_float_up and next_float_down bit for bit")
{
    const float values[] = {0.0f, -0.0f, 1.0f, -1.0f, 5150.0f, -3.5e-3f, 1e-42f, -1e-42f,
                            FLT_MAX, -FLT_MAX, INFINITY, -INFINITY, 0x1p-126f, -0x1p-126f, 300.5f, -7.0f};
    static_assert(std::size(values) % simd::kLanes == 0);
    for (float offset : {1e-3f, -1e-3f, 0.0f, -0.0f}) {
        for (std::size_t first = 0; first < std::size(values); first += simd::kLanes) {
            floatv v;
            for (int l = 0; l < simd::kLanes; ++l) v[l] = values[first + static_cast<std::size_t>(l)];
            const floatv got = fast::step_away(v, simd::splat(offset));
            for (int l = 0; l < simd::kLanes; ++l) {
                const float value = v[l];
                const float expected = offset > 0.0f ? next_float_up(value)
                                                     : (offset < 0.0f ? next_float_down(value) : value);
                INFO("value " << value << ", offset " << offset);
                CHECK(std::bit_cast<std::uint32_t>(got[l]) == std::bit_cast<std::uint32_t>(expected));
            }
        }
    }
}

TEST_CASE("the exact SIMD intersection follows the scalar one where a times the half chord overflows")
{
    fast::Packet p;
    const vec3 o(-1e12f, 0.0f, 0.0f), centre(0.0f);
    for (int l = 0; l < simd::kLanes; ++l) {
        const vec3 d(1e19f, 1e5f * static_cast<float>(l), 0.0f);  // |d| r beyond 2^64
        p.ox[l] = o.x, p.oy[l] = o.y, p.oz[l] = o.z;
        p.dx[l] = d.x, p.dy[l] = d.y, p.dz[l] = d.z;
    }
    p.finish<false>();
    const float radius = 1e10f;
    const fast::LaneHits h = fast::intersect_lanes<true, false>(p, fast::offset_from(p, 0.0f, 0.0f, 0.0f),
                                                                radius * radius, simd::all_lanes());
    for (int l = 0; l < simd::kLanes; ++l) {
        const std::optional<float> t = intersect_robust(o, vec3(p.dx[l], p.dy[l], p.dz[l]), centre, radius);
        REQUIRE(t);
        CHECK(simd::lane_set(h.hit, l));
        CHECK(std::bit_cast<std::uint32_t>(*t) == std::bit_cast<std::uint32_t>(h.t[l]));
    }
}

TEST_CASE("rays leaving a sphere, moving away from it or passing it side on get the scalar robust test's answer")
{
    // The SIMD test's cheap look counts out, before any square root, every ray from outside
    // that is not moving toward the centre (surely_missed). These rays are the ones that rule
    // touches, in packets that it stops and in packets that go on: reflection rays
    // leaving the surface (just outside it or, rounded, just inside), rays from outside
    // pointing away, rays from inside pointing out, and rays at right angles to the
    // centre's direction (b' = 0 exactly).
    std::mt19937 gen(21);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int compared = 0, hits = 0, misses = 0;
    for (int round = 0; round < kRounds; ++round) {
        const vec3 centre = std::pow(10.0f, 3.0f * u(gen)) * vec3(u(gen), u(gen), u(gen));
        const float radius = std::pow(10.0f, 3.0f * u(gen));
        vec3 o[simd::kLanes], d[simd::kLanes];
        fast::Packet p;
        for (int l = 0; l < simd::kLanes; ++l) {
            const vec3 n = glm::normalize(vec3(u(gen), u(gen), u(gen)));
            const float at = std::array<float, 4>{1.0f + 1e-6f * u(gen), 2.0f, 0.5f, 1.0f}[static_cast<std::size_t>(l % 4)];
            o[l] = centre + radius * at * n;
            const vec3 out = glm::normalize(n + 0.9f * vec3(u(gen), u(gen), u(gen)));
            d[l] = l % 8 == 3 ? glm::normalize(glm::cross(n, vec3(u(gen), u(gen), u(gen))))  // side on
                              : (glm::dot(out, n) > 0.0f ? out : -out);                        // outward
            if (l % 8 == 3) {  // b' = 0 exactly: the origin on an axis through the centre
                o[l] = centre + vec3(radius * at, 0.0f, 0.0f);
                d[l] = vec3(0.0f, 1.0f, 0.0f);
            }
            p.ox[l] = o[l].x, p.oy[l] = o[l].y, p.oz[l] = o[l].z;
            p.dx[l] = d[l].x, p.dy[l] = d[l].y, p.dz[l] = d[l].z;
        }
        p.finish<false>();
        const fast::Offset f = fast::offset_from(p, centre.x, centre.y, centre.z);
        const fast::LaneHits exact = fast::intersect_lanes<true, false>(p, f, radius * radius, simd::all_lanes());
        const fast::LaneHits once = fast::intersect_lanes<true, true>(p, f, radius * radius, simd::all_lanes());
        for (int l = 0; l < simd::kLanes; ++l) {
            const std::optional<float> t = intersect_robust(o[l], d[l], centre, radius);
            ++compared;
            REQUIRE(bool(t) == simd::lane_set(exact.hit, l));
            if (t) {
                ++hits;
                CHECK(std::bit_cast<std::uint32_t>(*t) == std::bit_cast<std::uint32_t>(exact.t[l]));
            } else {
                ++misses;
                CHECK(!simd::lane_set(once.hit, l));
            }
        }
    }
    CHECK(compared == 6400);
    CHECK(hits > 1000);    // from inside, every ray hits the far side
    CHECK(misses > 2000);  // from outside, moving away
}
