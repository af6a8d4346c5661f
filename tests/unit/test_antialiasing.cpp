// Chapter 09: the error metric on images with known answers, the sample patterns, and the
// same image from any number of threads.
#include <doctest/doctest.h>

#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "chapters/09_antialiasing/image_error.hpp"
#include "chapters/09_antialiasing/patterns.hpp"
#include "chapters/09_antialiasing/uniform.hpp"

using namespace raystep;

namespace {

Image flat(int w, int h, int level)
{
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) image.set(x, y, vec3(static_cast<float>(level) / 255.0f));
    return image;
}

void set_level(Image& image, int x, int y, int r, int g, int b)
{
    image.set(x, y, vec3(static_cast<float>(r), static_cast<float>(g), static_cast<float>(b)) / 255.0f);
}

}  // namespace

TEST_CASE("image_error: identical images have no error")
{
    const Image a = flat(8, 6, 100);
    const ImageError e = image_error(a, a);
    CHECK(e.all.rmse == 0.0);
    CHECK(e.all.max == 0);
    CHECK(e.all.share_off == 0.0);
    CHECK(e.all.pixels == 48);
    CHECK(e.edges.pixels == 0);  // a flat reference has no edges
}

TEST_CASE("image_error: known differences give known figures")
{
    const Image reference = flat(10, 10, 100);
    Image image = flat(10, 10, 100);
    // One pixel 30 levels off in red only: squares sum 900 over 300 channels.
    set_level(image, 3, 4, 130, 100, 100);
    // One pixel one level off in every channel: not "off by more than one".
    set_level(image, 7, 7, 101, 101, 101);
    const ImageError e = image_error(image, reference);
    CHECK(e.all.rmse == doctest::Approx(std::sqrt((900.0 + 3.0) / 300.0)));
    CHECK(e.all.max == 30);
    CHECK(e.all.share_off == doctest::Approx(0.01));
}

TEST_CASE("image_error: edge pixels are those beside a jump in the reference")
{
    Image reference = flat(6, 4, 10);
    for (int y = 0; y < 4; ++y)
        for (int x = 3; x < 6; ++x) set_level(reference, x, y, 200, 200, 200);
    const std::vector<bool> edges = edge_mask(reference);
    int count = 0;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 6; ++x) {
            const bool edge = edges[static_cast<std::size_t>(y * 6 + x)];
            CHECK(edge == (x == 2 || x == 3));
            count += edge ? 1 : 0;
        }
    CHECK(count == 8);
    // An image wrong only away from the edge: the edge figures stay zero.
    Image image = reference;
    set_level(image, 0, 0, 20, 10, 10);
    const ImageError e = image_error(image, reference, edges);
    CHECK(e.all.max == 10);
    CHECK(e.edges.max == 0);
    CHECK(e.edges.pixels == 8);
}

TEST_CASE("image_error: images of different sizes are refused")
{
    CHECK_THROWS_AS(image_error(flat(4, 4, 0), flat(4, 5, 0)), std::logic_error);
}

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

TEST_CASE("uniform supersampling draws the same image on 1, 2 and 3 threads")
{
    const Scene scene = gallery_scene();
    const View view{scene, Camera{.width = 37, .height = 23}, TraceSettings{}};
    std::vector<Image> images;
    for (int threads : {1, 2, 3}) {
        Film film(37, 23);
        RayTally tally;
        render_uniform(view, Pattern::stratified, 4, threads, film, tally);
        CHECK(tally.counters.primary_rays == 37u * 23u * 4u);
        images.push_back(film.developed());
    }
    CHECK(images[0].bytes() == images[1].bytes());
    CHECK(images[0].bytes() == images[2].bytes());
}
