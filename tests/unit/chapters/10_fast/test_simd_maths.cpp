// Chapter 10's arithmetic in lanes against the scalar answers: floor and the checker pattern,
// the whole-power test and both whole powers, splat, and the highlights that surely underflow.
// Built with chapter 10's own flags (-march=native), so it tests the code 10_fast runs.
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <iterator>
#include <random>
#include <vector>

#include "chapters/10_fast/highlights.hpp"
#include "chapters/10_fast/shade.hpp"
#include "common/shading/surface.hpp"

using namespace raystep;
using simd::floatv;
using simd::maskv;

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

TEST_CASE("the squarings shortcut: past 255, x^n by squarings stays within about n roundings of x^n")
{
    // Where the result is a normal float, its error relative to x^n in double; each squaring
    // doubles the error it is given, so the bound grows with n: (n + 12) 2^-24, about 6e-5 at
    // the shortcut's largest n. Below the normal range (a subnormal square keeps fewer digits)
    // the same bound holds relative to the smallest normal float, 2^-126.
    CHECK(fast::squares_to(1023.0f, fast::kSquaredBelow));
    CHECK_FALSE(fast::squares_to(fast::kSquaredBelow, fast::kSquaredBelow));
    CHECK_FALSE(fast::squares_to(300.5f, fast::kSquaredBelow));
    CHECK(simd::lane_set(fast::squares_to(simd::splat(300.0f), fast::kSquaredBelow), 0));
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> near_one(0.0f, 1.0f);
    double worst = 0.0;  // relative error over the bound
    for (unsigned n = 256; n < static_cast<unsigned>(fast::kSquaredBelow); n += 7) {
        for (int round = 0; round < 8; ++round) {
            floatv x{};
            for (int l = 0; l < simd::kLanes; ++l) x[l] = 1.0f - near_one(rng) * near_one(rng) * 0.2f;
            const floatv power = simd::pow_whole(x, n);
            for (int l = 0; l < simd::kLanes; ++l) {
                const double want = std::pow(static_cast<double>(x[l]), static_cast<double>(n));
                const double bound = (n + 12.0) * std::ldexp(1.0, -24);
                if (want >= 1.17549435e-38)
                    worst = std::max(worst, std::abs(power[l] - want) / want / bound);
                else
                    CHECK(std::abs(power[l] - want) <= bound * 1.17549435e-38);
            }
        }
    }
    INFO("worst relative error, as a share of (n + 12) 2^-24: " << worst);
    CHECK(worst > 0.0);  // the squarings do round
    CHECK(worst <= 1.0);
}

TEST_CASE("a table look-up reads table[i] in every lane, by permute from 16 entries and by gather past")
{
    for (const std::size_t entries : {std::size_t{16}, std::size_t{21}}) {
        std::vector<float> table(entries);
        for (std::size_t e = 0; e < entries; ++e) table[e] = 0.5f + static_cast<float>(e) * 1.25f;
        simd::intv index{};
        for (int l = 0; l < simd::kLanes; ++l)
            index[l] = static_cast<std::int32_t>((static_cast<std::size_t>(l) * 7 + 3) % entries);
        const floatv got = simd::look_up(table.data(), entries, index);
        for (int l = 0; l < simd::kLanes; ++l) {
            INFO(entries << " entries, lane " << l);
            CHECK(got[l] == table[static_cast<std::size_t>(index[l])]);
        }
    }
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

TEST_CASE("at or below underflow_cut(n), std::pow(x, n) is 0; a little above it, it is not")
{
    for (float n : {151.5f, 257.0f, 300.0f, 300.5f, 1000.0f, 4096.5f}) {
        const float cut = simd::underflow_cut(n);
        INFO("n " << n << ", cut " << cut);
        REQUIRE(cut > 0.0f);
        REQUIRE(cut < 1.0f);
        for (int i = 0; i <= 100000; ++i) {
            const float x = cut * static_cast<float>(i) / 100000.0f;  // (rounded: at most cut)
            REQUIRE(std::pow(std::min(x, cut), n) == 0.0f);
        }
        CHECK(std::pow(cut * 1.02f, n) > 0.0f);  // the cut gives away little of the tail
    }
    CHECK(simd::underflow_cut(0.0f) == 0.0f);
    CHECK(simd::underflow_cut(-300.0f) == 0.0f);
    CHECK(simd::underflow_cut(std::nanf("")) == 0.0f);
}

TEST_CASE("a highlight that surely underflows is what std::pow gives, 0, and the cut is close to where pow reaches 0")
{
    int said_zero = 0, pow_zero = 0;
    for (float n : {151.5f, 257.0f, 300.0f, 300.5f, 1000.0f, 4096.5f})
        for (int i = 1; i < 200000; ++i) {
            const float x = static_cast<float>(i) / 200000.0f;
            const bool surely = simd::surely_underflows(x, n);
            const bool zero = std::pow(x, n) == 0.0f;
            INFO("x " << x << ", n " << n);
            if (surely) REQUIRE(zero);  // never 0 where pow is not
            said_zero += surely;
            pow_zero += zero;
        }
    CHECK_FALSE(simd::surely_underflows(0.0f, 300.0f));
    CHECK_FALSE(simd::surely_underflows(1.0f, 300.0f));
    CHECK_FALSE(simd::surely_underflows(0.5f, -300.0f));
    CHECK_FALSE(simd::surely_underflows(std::nanf(""), 300.0f));
    // The bound gives away little: nearly every x that pow takes to 0 is found without the call.
    MESSAGE("said 0 without pow: " << said_zero << " of " << pow_zero);
    CHECK(said_zero > pow_zero * 99 / 100);
}

TEST_CASE("expand undoes compress for every mask of a packet's lanes, and a gather of whole numbers fetches them")
{
    using simd::intv;
    intv lanes{};
    for (int l = 0; l < simd::kLanes; ++l) lanes[l] = 100 + l;
    // Every mask for 4 and 8 lanes; for 16 a spread of them (all 65,536 would be slow in debug).
    const std::uint32_t step = simd::kLanes == 16 ? 97u : 1u;
    for (std::uint32_t bits = 0; bits <= simd::kAllLanes; bits += step) {
        const maskv m = simd::from_bitmask(bits);
        const intv packed = simd::compress(m, lanes), spread = simd::expand(m, packed);
        int k = 0;
        for (int l = 0; l < simd::kLanes; ++l) {
            if (simd::lane_set(m, l)) {
                CHECK(packed[k++] == 100 + l);
                CHECK(spread[l] == 100 + l);
            } else {
                CHECK(spread[l] == 0);
            }
        }
        for (; k < simd::kLanes; ++k) CHECK(packed[k] == 0);
    }
    const std::int32_t table[] = {7, -1, 42, 5, 9, 11, -8, 3};
    intv at{};
    for (int l = 0; l < simd::kLanes; ++l) at[l] = (5 * l + 3) % 8;
    const intv got = simd::gather(table, at);
    for (int l = 0; l < simd::kLanes; ++l) CHECK(got[l] == table[(5 * l + 3) % 8]);
}

TEST_CASE("a scatter writes the masked lanes to their entries and leaves every other entry")
{
    using simd::intv;
    std::vector<float> floats(3 * simd::kLanes, -1.0f);
    std::vector<std::int32_t> ints(3 * simd::kLanes, -1);
    intv at{}, values{};
    floatv v{};
    for (int l = 0; l < simd::kLanes; ++l) at[l] = 3 * (simd::kLanes - 1 - l) + 1, values[l] = 10 + l, v[l] = 0.5f * l;
    const maskv m = simd::from_bitmask(0x5a5au & simd::kAllLanes);
    simd::scatter(floats.data(), at, m, v);
    simd::scatter(ints.data(), at, m, values);
    for (int i = 0; i < 3 * simd::kLanes; ++i) {
        const int l = (i - 1) % 3 == 0 ? simd::kLanes - 1 - (i - 1) / 3 : -1;  // the lane aimed at entry i
        const bool written = l >= 0 && simd::lane_set(m, l);
        INFO("entry " << i);
        CHECK(floats[static_cast<std::size_t>(i)] == (written ? 0.5f * l : -1.0f));
        CHECK(ints[static_cast<std::size_t>(i)] == (written ? 10 + l : -1));
    }
}
