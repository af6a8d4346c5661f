// Chapter 10's pieces against the scalar code they stand for: the sRGB byte table and the
// packet's sRGB bytes, the SIMD sphere tests (exact and with one division per ray), the shadow
// test without t, the float step off a surface, the checker pattern, the whole-power test and
// the whole powers themselves.
// Built with chapter 10's own flags (-march=native), so it tests the code 10_fast runs.
#include <doctest/doctest.h>

#include <array>
#include <bit>
#include <cfloat>
#include <cmath>
#include <iterator>
#include <optional>
#include <random>

#include "chapters/10_fast/cones.hpp"
#include "chapters/10_fast/packet.hpp"
#include "chapters/10_fast/pixels.hpp"
#include "chapters/10_fast/shade.hpp"
#include "common/shading/surface.hpp"
#include "common/shapes/sphere.hpp"
#include "common/image/srgb.hpp"
#include "tests/unit/support/extreme_rays.hpp"

using namespace raystep;
using simd::floatv;
using simd::maskv;

TEST_CASE("the sRGB byte table gives encode_srgb's byte at every step and across [0, 1]")
{
    const SrgbTable table;
    CHECK(table.max_span() == 1);  // one comparison after the bucket suffices
    for (int k = 1; k < 256; ++k) {
        const float step = table.step(k);
        CHECK(SrgbTable::byte_of(step) == k);
        CHECK(SrgbTable::byte_of(std::nextafter(step, -1.0f)) == k - 1);
        CHECK(table.byte(step) == k);
        CHECK(table.byte(std::nextafter(step, -1.0f)) == k - 1);
        CHECK(static_cast<int>(to_byte(SrgbTable::display_of(k))) == k);
    }
    // Every 1000th float in [0, 1], and values outside it.
    const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
    int wrong = 0;
    for (std::uint32_t b = 0; b <= one; b += 997)
        wrong += table.byte(std::bit_cast<float>(b)) != SrgbTable::byte_of(std::bit_cast<float>(b));
    CHECK(wrong == 0);
    CHECK(table.byte(-3.0f) == 0);
    CHECK(table.byte(7.0f) == 255);
    CHECK(std::isnan(table.display(vec3(NAN, 0.5f, 0.5f)).r));
}

TEST_CASE("the packet's sRGB bytes, worked out without the table, are the table's: every 31st float of [0, 1], every step, and outside")
{
    const fast::PixelWriter writer(true);
    const SrgbTable table;
    std::size_t wrong = 0, checked = 0;
    floatv v{};
    int filled = 0;
    auto check = [&](float value) {  // packets of kLanes values, each byte against the table's
        v[filled++] = value;
        if (filled < simd::kLanes) return;
        const simd::intv k = writer.bytes(v);
        for (int l = 0; l < simd::kLanes; ++l) wrong += k[l] != table.byte(v[l]);
        checked += static_cast<std::size_t>(simd::kLanes);
        filled = 0;
    };
    for (std::uint32_t b = 0; b <= std::bit_cast<std::uint32_t>(1.0f); b += 31) check(std::bit_cast<float>(b));
    for (int k = 1; k < 256; ++k) {  // every step, and eight floats either side of it
        float below = table.step(k), above = table.step(k);
        check(above);
        for (int i = 0; i < 8; ++i) {
            check(below = std::nextafter(below, -1.0f));
            check(above = std::nextafter(above, 2.0f));
        }
    }
    for (float value : {-0.0f, -1e-30f, -5.0f, 0.0031308f, 0.00313081f, 1.0f, 1.0000001f, 3e38f, INFINITY, -INFINITY})
        check(value);
    while (filled != 0) check(1.0f);
    INFO(checked << " values");
    CHECK(wrong == 0);
    CHECK(checked > 34000000);
}

namespace {

// A packet of rays aimed near the rim of a sphere: some graze, some miss by a hair; the last
// lane has no direction at all. Centres from 1 to 1e6 away, radii from 1e-3 to 1e4: chapter 03's
// stiff cases.
struct RimRays {
    vec3 centre;
    float radius;
    vec3 o[simd::kLanes], d[simd::kLanes];
    fast::Packet p;

    explicit RimRays(std::mt19937& gen)
    {
        std::uniform_real_distribution<float> u(-1.0f, 1.0f);
        const float distance = std::pow(10.0f, 3.0f * (u(gen) + 1.0f));
        centre = distance * glm::normalize(vec3(u(gen), u(gen), u(gen)) + vec3(0, 0, 1.5f));
        radius = std::pow(10.0f, 3.5f * u(gen) + 0.5f);
        for (int l = 0; l < simd::kLanes; ++l) {
            o[l] = vec3(u(gen), u(gen), u(gen)) * (l % 4 == 0 ? radius * 2.0f : 1.0f);
            const vec3 aim = centre + radius * (1.0f + 1e-3f * u(gen)) * glm::normalize(vec3(u(gen), u(gen), u(gen)));
            d[l] = l == simd::kLanes - 1 ? vec3(0.0f) : glm::normalize(aim - o[l]);
            p.ox[l] = o[l].x, p.oy[l] = o[l].y, p.oz[l] = o[l].z;
            p.dx[l] = d[l].x, p.dy[l] = d[l].y, p.dz[l] = d[l].z;
        }
        p.finish<false>();
    }
    fast::Offset offset() const { return fast::offset_from(p, centre.x, centre.y, centre.z); }

    // A light's distance for each lane: up to twice the distance to the centre, so that the
    // sphere is before the light for some lanes and beyond it for others.
    floatv light_distances(std::mt19937& gen) const
    {
        std::uniform_real_distribution<float> share(0.0f, 2.0f);
        floatv distance;
        for (int l = 0; l < simd::kLanes; ++l) distance[l] = share(gen) * glm::length(centre - o[l]);
        return distance;
    }
};

// 6400 rays in all, whatever the packet width.
constexpr int kRounds = 6400 / simd::kLanes;

}  // namespace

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

TEST_CASE("the checker pattern and the whole-power test, a packet at once, give the scalar answers")
{
    // Rounding down: std::floor's bits, at halves, negatives, -0, huge values and infinities.
    const float values[] = {0.0f, -0.0f, 0.5f, -0.5f, 1.0f, -1.0f, 2.5f, -2.5f, 1e-30f, -1e-30f,
                            16777217.0f, -16777216.0f, 3e38f, -3e38f, INFINITY, -INFINITY};
    for (std::size_t i = 0; i < std::size(values); i += simd::kLanes) {
        floatv v{};
        for (int l = 0; l < simd::kLanes; ++l) v[l] = values[(i + static_cast<std::size_t>(l)) % std::size(values)];
        const floatv f = simd::floor(v);
        for (int l = 0; l < simd::kLanes; ++l) CHECK(std::bit_cast<std::uint32_t>(f[l]) == std::bit_cast<std::uint32_t>(std::floor(v[l])));
    }
    CHECK(std::isnan(simd::floor(simd::splat(NAN))[0]));

    // Whole shininess below 256 squares; everything else goes to std::pow.
    const float shininess[] = {0.0f, 1.0f, 32.0f, 255.0f, 255.5f, 256.0f, 300.0f, -1.0f, 0.25f, 1e10f, NAN, INFINITY};
    for (float n : shininess) CHECK(simd::lane_set(fast::squares_to(simd::splat(n)), 0) == raystep::squares_to(n));

    // The checker on a tilted plane and on the floor, with points on square edges, at -0, far
    // out (where every whole float is even) and at infinity.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> spread(-3000.0f, 3000.0f);
    const Plane planes[] = {{vec3(0.0f, 150.0f, 0.0f), vec3(0.0f, -1.0f, 0.0f)},
                            {vec3(10.0f, -20.0f, 30.0f), glm::normalize(vec3(0.3f, -1.0f, 0.2f))}};
    const Checker checker{vec3(0.1f, 0.2f, 0.3f), 50.0f};
    const vec3 colour(0.9f, 0.8f, 0.7f);
    int wrong = 0, odd = 0, checked = 0;
    for (const Plane& plane : planes)
        for (int round = 0; round < 400; ++round) {
            fast::V3 p;
            for (int l = 0; l < simd::kLanes; ++l) {
                const int kind = (round * simd::kLanes + l) % 8;
                vec3 q(spread(rng), spread(rng), spread(rng));
                if (kind == 1) q = vec3(std::round(q.x / 50.0f) * 50.0f, plane.point.y, std::round(q.z / 50.0f) * 50.0f);
                if (kind == 2) q = vec3(-0.0f, plane.point.y, -0.0f);
                if (kind == 3) q *= 1e5f;
                if (kind == 4) q = vec3(INFINITY, plane.point.y, -INFINITY);
                p.x[l] = q.x, p.y[l] = q.y, p.z[l] = q.z;
            }
            fast::V3 lanes = fast::splat(colour);
            fast::checker_lanes(plane, checker, p, simd::from_bitmask(simd::kAllLanes), lanes);
            for (int l = 0; l < simd::kLanes; ++l) {
                const vec3 want = checker_colour(checker, colour, surface_coordinates(plane, {p.x[l], p.y[l], p.z[l]}));
                wrong += vec3(lanes.x[l], lanes.y[l], lanes.z[l]) != want;
                odd += want == checker.other_colour;
                ++checked;
            }
        }
    INFO(checked << " points, " << odd << " on odd squares");
    CHECK(wrong == 0);
    CHECK(odd > checked / 4);  // both colours were tested
}

TEST_CASE("a packet's cone skips a sphere only when no ray of the packet hits it")
{
    // Packets of 16 directions close together, aimed all round spheres from 1e-3 to 1e4 in
    // radius, from 1.01 to 1e5 radii away: many graze the rim. Wherever the robust test hits
    // with any direction, the cone must keep the sphere.
    std::mt19937 gen(11);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const vec3 eye(0.0f, 0.0f, -600.0f);
    int skipped = 0, kept_hit = 0, wrong = 0;
    for (int round = 0; round < 4000; ++round) {
        const float radius = std::pow(10.0f, 3.5f * u(gen) + 0.5f);
        const float distance = radius * (round % 7 == 0 ? 1.0f + 0.01f * (u(gen) + 1.0f) : std::pow(10.0f, 2.5f * (u(gen) + 1.0f)));
        const vec3 centre = eye + distance * glm::normalize(vec3(u(gen), u(gen), u(gen)));
        // Aim near the silhouette: the centre's direction turned by about the angular radius.
        const vec3 to_centre = glm::normalize(centre - eye);
        const vec3 side = glm::normalize(glm::cross(to_centre, vec3(0.3f, 1.0f, 0.1f)));
        const float angle = std::asin(std::min(1.0f, radius / distance)) * (1.0f + 0.05f * u(gen));
        const vec3 aim = std::cos(angle) * to_centre + std::sin(angle) * side;
        float x[16], y[16], z[16];
        bool any_hit = false;
        const float spread = std::pow(10.0f, 2.0f * u(gen) - 3.0f);  // a packet 1e-5 to 1e-1 wide
        for (int l = 0; l < 16; ++l) {
            const vec3 d = glm::normalize(aim + spread * vec3(u(gen), u(gen), u(gen)));
            x[l] = d.x, y[l] = d.y, z[l] = d.z;
            any_hit |= intersect_robust(eye, d, centre, radius).has_value();
        }
        const bool keep = fast::may_hit(fast::cone_round(x, y, z, 16), fast::seen_from(eye, centre, radius));
        wrong += any_hit && !keep;
        skipped += !keep;
        kept_hit += any_hit;
    }
    INFO(skipped << " packets skipped, " << kept_hit << " with a hit");
    CHECK(wrong == 0);
    CHECK(skipped > 400);   // it does skip
    CHECK(kept_hit > 400);  // and hits near the rim were tried
    // No cone (directions wider than a right angle) and an eye inside: nothing is skipped.
    const float x[2] = {1.0f, -1.0f}, y[2] = {0.0f, 0.0f}, z[2] = {0.0f, 0.0f};
    CHECK(fast::may_hit(fast::cone_round(x, y, z, 2), fast::seen_from(eye, vec3(0.0f, 0.0f, 5000.0f), 1.0f)));
    CHECK(fast::seen_from(eye, eye + vec3(0.0f, 0.0f, 1.0f), 2.0f).surrounds);
}

TEST_CASE("both whole powers of a packet give chapter 07's power() bits for every whole n below 256, and agree above it")
{
    // Values of r.e a highlight meets: near 1 (the highlight's centre), small, tiny (where the
    // powers underflow through subnormals to 0), exact ones and -0.
    const float xs[] = {0.999f, 0.9999999f, 0.7071f, 0.5f, 0.1f, 1e-3f, 1e-20f, 1.0f, 0.0f, -0.0f, 0.123456f,
                        0.99f, 0.3f, 0.05f, 1e-7f, 0.875f};
    floatv x{};
    for (int l = 0; l < simd::kLanes; ++l) x[l] = xs[static_cast<std::size_t>(l) % std::size(xs)];
    int wrong_uniform = 0, wrong_per_lane = 0;
    for (unsigned n = 0; n < 256; ++n) {
        const floatv uniform = simd::pow_whole(x, n);
        simd::intv per_lane_n{};
        for (int l = 0; l < simd::kLanes; ++l) per_lane_n[l] = static_cast<std::int32_t>((n + 37u * static_cast<unsigned>(l)) % 256u);
        const floatv per_lane = simd::pow_whole(x, per_lane_n);
        for (int l = 0; l < simd::kLanes; ++l) {
            const auto bits = [](float v) { return std::bit_cast<std::uint32_t>(v); };
            wrong_uniform += bits(uniform[l]) != bits(raystep::power(x[l], static_cast<float>(n)));
            wrong_per_lane += bits(per_lane[l]) != bits(raystep::power(x[l], static_cast<float>(per_lane_n[l])));
        }
    }
    CHECK(wrong_uniform == 0);
    CHECK(wrong_per_lane == 0);

    // Above 255 power() calls std::pow, so the one-exponent form is held to the per-lane one:
    // the same squarings, whatever the exponent's width.
    int wrong_wide = 0;
    const unsigned wide[] = {256u, 300u, 511u, 1000u, 65535u, 1u << 20};
    for (unsigned n : wide) {
        const floatv uniform = simd::pow_whole(x, n);
        const floatv per_lane = simd::pow_whole(x, simd::splat_int(static_cast<std::int32_t>(n)));
        for (int l = 0; l < simd::kLanes; ++l)
            wrong_wide += std::bit_cast<std::uint32_t>(uniform[l]) != std::bit_cast<std::uint32_t>(per_lane[l]);
    }
    CHECK(wrong_wide == 0);
}

TEST_CASE("splat puts the value itself in every lane, -0 and infinities included")
{
    const float values[] = {-0.0f, 0.0f, 1.5f, -3e38f, 1e-45f, INFINITY, -INFINITY};
    for (float v : values) {
        const floatv s = simd::splat(v);
        for (int l = 0; l < simd::kLanes; ++l) CHECK(std::bit_cast<std::uint32_t>(s[l]) == std::bit_cast<std::uint32_t>(v));
    }
    CHECK(std::isnan(simd::splat(NAN)[simd::kLanes - 1]));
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
