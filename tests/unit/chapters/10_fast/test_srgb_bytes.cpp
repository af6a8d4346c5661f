// Chapter 10's sRGB bytes (chapters/10_fast/pixels.hpp) against the scalar code they stand
// for: the byte table, and the packet's bytes worked out without it.
// Built with chapter 10's own flags (-march=native), so it tests the code 10_fast runs.
#include <doctest/doctest.h>

#include <cmath>

#include "chapters/10_fast/pixels.hpp"
#include "common/image/image.hpp"

using namespace raystep;
using simd::floatv;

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
