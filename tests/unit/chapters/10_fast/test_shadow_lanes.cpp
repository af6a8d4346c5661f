// Chapter 10's shadow test in lanes: without t it agrees with t < distance but for rays
// grazing the rim, and the cheap look before the robust discriminant never counts out a ray the
// robust test hits, up to the ends of float's range.
// Built with chapter 10's own flags (-march=native), so it tests the code 10_fast runs.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "chapters/10_fast/packet.hpp"
#include "common/shapes/sphere.hpp"
#include "tests/unit/chapters/10_fast/rim_rays.hpp"
#include "tests/unit/support/extreme_rays.hpp"

using namespace raystep;
using namespace raystep::lanes_test;
using simd::floatv;
using simd::maskv;

TEST_CASE("the shadow test without t agrees with t < distance but for a few rays grazing the rim")
{
    std::mt19937 gen(9);
    int compared = 0, blocked = 0, disagree = 0;
    for (int round = 0; round < kRounds; ++round) {
        const RimRays r(gen);
        const floatv distance = r.light_distances(gen);
        const maskv b = fast::blocks_lanes<true>(r.p, r.offset(), r.radius * r.radius, r.p.a * distance,
                                                 simd::all_lanes());
        for (int l = 0; l < simd::kLanes; ++l) {
            const std::optional<float> t = intersect_robust(r.o[l], r.d[l], r.centre, r.radius);
            const bool expected = t && *t < distance[l];
            ++compared;
            blocked += expected;
            disagree += expected != simd::lane_set(b, l);
        }
    }
    CHECK(compared == 6400);
    CHECK(blocked > 500);
    CHECK(disagree <= compared / 200);
}

namespace {

// With the look (kSkip) and without it, one lane at a time: the same hits, the same bits of t,
// the same shadow answers. Returns how many of the packet's lanes disagree.
int look_disagreements(const fast::Packet& p, const fast::Offset& f, float r2, floatv distance, int& hits, int& blocked)
{
    int wrong = 0;
    for (int l = 0; l < simd::kLanes; ++l) {
        const maskv one = simd::from_bitmask(1u << l);
        const fast::LaneHits exact = fast::intersect_lanes<true, false>(p, f, r2, one);
        const fast::LaneHits exact_all = fast::intersect_lanes<false, false>(p, f, r2, one);
        const fast::LaneHits once = fast::intersect_lanes<true, true>(p, f, r2, one);
        const fast::LaneHits once_all = fast::intersect_lanes<false, true>(p, f, r2, one);
        const bool hit = simd::lane_set(exact_all.hit, l), hit_once = simd::lane_set(once_all.hit, l);
        hits += hit;
        wrong += simd::lane_set(exact.hit, l) != hit || simd::lane_set(once.hit, l) != hit_once ||
                 (hit && std::bit_cast<std::uint32_t>(exact.t[l]) != std::bit_cast<std::uint32_t>(exact_all.t[l])) ||
                 (hit_once && std::bit_cast<std::uint32_t>(once.t[l]) != std::bit_cast<std::uint32_t>(once_all.t[l]));
        const bool b = simd::lane_set(fast::blocks_lanes<true>(p, f, r2, p.a * distance, one), l);
        const bool b_all = simd::lane_set(fast::blocks_lanes<false>(p, f, r2, p.a * distance, one), l);
        blocked += b_all;
        wrong += b != b_all;
    }
    return wrong;
}

}  // namespace

TEST_CASE("the cheap look before the robust discriminant never counts out a ray the robust test hits")
{
    // The look (surely_missed) decides for a whole packet; given one lane at a time, it decides
    // for that ray alone. First chapter 03's stiff rim cases, where the algebraic discriminant
    // it uses is far from the robust one.
    std::mt19937 gen(23);
    int wrong = 0, hits = 0, blocked = 0;
    for (int round = 0; round < kRounds; ++round) {
        const RimRays r(gen);
        wrong += look_disagreements(r.p, r.offset(), r.radius * r.radius, r.light_distances(gen), hits, blocked);
    }
    CHECK(wrong == 0);
    CHECK(hits > 1000);
    CHECK(blocked > 500);

    // Then the ends of float's range (tests/unit/support/extreme_rays.hpp), with directions from
    // 1e-18 to 1e18 long: the look must then count nothing out rather than trust its products.
    // 1,280,000 rays, whatever the packet width.
    extreme::Rays rays(29);
    wrong = hits = blocked = 0;
    for (int round = 0; round < 1280000 / simd::kLanes; ++round) {
        const extreme::Sphere s = rays.sphere();
        fast::Packet p;
        floatv distance;
        for (int l = 0; l < simd::kLanes; ++l) {
            const extreme::Ray r = rays.ray(s, round * simd::kLanes + l, 18.0f);
            p.ox[l] = r.origin.x, p.oy[l] = r.origin.y, p.oz[l] = r.origin.z;
            p.dx[l] = r.direction.x, p.dy[l] = r.direction.y, p.dz[l] = r.direction.z;
            distance[l] = 60.0f * s.scale * std::abs(rays.uniform() * rays.uniform());
        }
        p.finish<false>();
        wrong += look_disagreements(p, fast::offset_from(p, s.centre.x, s.centre.y, s.centre.z), s.radius * s.radius,
                                    distance, hits, blocked);
    }
    CHECK(wrong == 0);
    CHECK(hits > 500000);
    CHECK(blocked > 200000);
}
