// Chapter 08's sample patterns (chapters/08_antialiasing/patterns.hpp): stratified, grid and
// Halton offsets inside the pixel.
#include <doctest/doctest.h>

#include <set>
#include <utility>
#include <vector>

#include "chapters/08_antialiasing/patterns.hpp"

using namespace raystep;

TEST_CASE("a stratified pattern has exactly one sample in each stratum")
{
    for (int k : {1, 2, 3, 4, 8, 16}) {
        for (int pixel = 0; pixel < 20; ++pixel) {
            Random random = pixel_random(pixel, 3 * pixel, 0);
            std::vector<Offset> offsets;
            pixel_offsets(Pattern::stratified, k * k, random, offsets);
            REQUIRE(offsets.size() == static_cast<std::size_t>(k * k));
            std::set<std::pair<int, int>> strata;
            for (const Offset& o : offsets) {
                REQUIRE(o.u >= 0.0f);
                REQUIRE(o.u < 1.0f);
                REQUIRE(o.v >= 0.0f);
                REQUIRE(o.v < 1.0f);
                strata.insert({static_cast<int>(o.u * static_cast<float>(k)),
                               static_cast<int>(o.v * static_cast<float>(k))});
            }
            CHECK(strata.size() == static_cast<std::size_t>(k * k));
        }
    }
}

TEST_CASE("the grid pattern is the same in every pixel, and one sample is the centre")
{
    Random a = pixel_random(0, 0, 0), b = pixel_random(5, 9, 0);
    std::vector<Offset> first, second;
    pixel_offsets(Pattern::grid, 9, a, first);
    pixel_offsets(Pattern::grid, 9, b, second);
    for (std::size_t i = 0; i < 9; ++i) {
        CHECK(first[i].u == second[i].u);
        CHECK(first[i].v == second[i].v);
    }
    pixel_offsets(Pattern::grid, 1, a, first);
    CHECK(first[0].u == 0.5f);
    CHECK(first[0].v == 0.5f);
}

TEST_CASE("halton offsets stay inside the pixel, and differ from pixel to pixel")
{
    Random a = pixel_random(1, 2, 0), b = pixel_random(2, 1, 0);
    std::vector<Offset> first, second;
    pixel_offsets(Pattern::halton, 7, a, first);
    pixel_offsets(Pattern::halton, 7, b, second);
    for (const Offset& o : first) {
        CHECK(o.u >= 0.0f);
        CHECK(o.u < 1.0f);
        CHECK(o.v >= 0.0f);
        CHECK(o.v < 1.0f);
    }
    CHECK(first[0].u != second[0].u);
}
