// common/image/compare.hpp: how many pixels of two images differ, and by how many levels.
#include <doctest/doctest.h>

#include <stdexcept>

#include "common/image/compare.hpp"
#include "common/image/image.hpp"

using namespace raystep;

TEST_CASE("image_compare.a_pixel_differs_by_its_largest_channel")
{
    const std::uint8_t a[3] = {10, 200, 0}, b[3] = {12, 195, 255};
    CHECK(pixel_difference(a, b) == 255);
    CHECK(pixel_difference(b, a) == 255);  // the order does not matter
    CHECK(pixel_difference(a, a) == 0);
}

TEST_CASE("image_compare.counts_the_pixels_that_differ_and_the_largest_difference")
{
    Image a(4, 3), b(4, 3);
    CHECK(compare_pixels(a, b).differing == 0);
    CHECK(compare_pixels(a, b).largest == 0);
    b.set_bytes(1, 0, 0, 0, 1);  // one level in blue
    b.set_bytes(3, 2, 7, 2, 0);  // seven in red, in the last pixel
    const PixelDifferences d = compare_pixels(a, b);
    CHECK(d.differing == 2);
    CHECK(d.largest == 7);
}

TEST_CASE("image_compare.images_of_different_sizes_are_refused")
{
    const Image a(4, 3), b(3, 4);  // as many pixels, another shape
    CHECK_THROWS_AS(compare_pixels(a, b), std::logic_error);
}
