// Chapter 08: the error metric on images with known answers, the sample patterns, and the
// same image from any number of threads.
#include <doctest/doctest.h>

#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include <filesystem>
#include <fstream>
#include <string>

#include "chapters/08_antialiasing/adaptive.hpp"
#include "chapters/08_antialiasing/checker_filter.hpp"
#include "chapters/08_antialiasing/image_error.hpp"
#include "chapters/08_antialiasing/methods_lab.hpp"
#include "chapters/08_antialiasing/patterns.hpp"
#include "chapters/08_antialiasing/reference_lab.hpp"
#include "chapters/08_antialiasing/table_lab.hpp"
#include "chapters/08_antialiasing/uniform.hpp"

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
        Counters tally;
        render_uniform(view, Pattern::stratified, 4, threads, film, tally);
        CHECK(tally.primary_rays == 37u * 23u * 4u);
        images.push_back(film.developed());
    }
    CHECK(images[0].bytes() == images[1].bytes());
    CHECK(images[0].bytes() == images[2].bytes());
}

TEST_CASE("adaptive sampling never refines a flat region: an empty scene gets one ray a pixel")
{
    Scene scene;
    scene.background = vec3(0.3f, 0.5f, 0.7f);
    const View view{scene, Camera{.width = 40, .height = 30}, TraceSettings{}};
    for (int threshold : {1, 4, 50}) {
        Film film(40, 30);
        Counters tally;
        AdaptiveStats stats;
        render_adaptive(view, AdaptiveSettings{threshold, 3}, 2, film, tally, stats);
        CHECK(tally.primary_rays == 40u * 30u);
        CHECK(stats.pixels_refined == 0);
        CHECK(stats.histogram[0] == 40u * 30u);
    }
}

TEST_CASE("adaptive sampling refines where a sphere's edge crosses, and only near it")
{
    Scene scene;
    scene.background = vec3(0.0f);
    Material white;
    white.colour = vec3(1.0f);
    white.ambient = 1.0f;  // flat white: no shading gradient, only the silhouette
    white.diffuse = 0.0f;
    white.specular = 0.0f;
    scene.add(Sphere{{0.0f, 0.0f, 600.0f}, 300.0f}, white);
    const View view{scene, Camera{.width = 64, .height = 48}, TraceSettings{}};
    Film film(64, 48);
    Counters tally;
    AdaptiveStats stats;
    render_adaptive(view, AdaptiveSettings{}, 1, film, tally, stats);
    CHECK(stats.pixels_refined > 0);
    // The centre of the sphere's disc and the corners of the image are flat: one ray each.
    CHECK(stats.rays[static_cast<std::size_t>(24 * 64 + 32)] == 1);
    CHECK(stats.rays[0] == 1);
    CHECK(stats.rays[static_cast<std::size_t>(47 * 64 + 63)] == 1);
    std::uint64_t total = 0;
    for (int r : stats.rays) total += static_cast<std::uint64_t>(r);
    CHECK(total == tally.primary_rays);
}

TEST_CASE("adaptive sampling at its defaults matches stratified-16's error on the gallery with under half its rays")
{
    const Scene scene = gallery_scene();
    const View view{scene, Camera{.width = 160, .height = 120}, TraceSettings{}};
    Film reference_film(160, 120);
    Counters reference_tally;
    render_uniform(view, Pattern::stratified, 256, 2, reference_film, reference_tally, kReferencePass);
    const Image reference = reference_film.developed();
    const Rendered uniform16 = render_method(view, {"stratified", 16}, AdaptiveSettings{}, 2);
    const Rendered adaptive = render_method(view, {"adaptive", 1, true}, AdaptiveSettings{}, 2);
    const double uniform_error = image_error(uniform16.image, reference).all.rmse;
    const double adaptive_error = image_error(adaptive.image, reference).all.rmse;
    MESSAGE("RMSE: stratified-16 " << uniform_error << ", adaptive " << adaptive_error << "; rays "
            << uniform16.tally.primary_rays << " and " << adaptive.tally.primary_rays);
    CHECK(adaptive_error <= uniform_error);
    CHECK(2 * adaptive.tally.primary_rays < uniform16.tally.primary_rays);
}

TEST_CASE("adaptive sampling draws the same image on 1 and 3 threads")
{
    const Scene scene = gallery_scene();
    const View view{scene, Camera{.width = 41, .height = 29}, TraceSettings{}, true};
    std::vector<std::vector<std::uint8_t>> bytes;
    for (int threads : {1, 3}) {
        Film film(41, 29);
        Counters tally;
        AdaptiveStats stats;
        render_adaptive(view, AdaptiveSettings{}, threads, film, tally, stats);
        bytes.push_back(film.developed().bytes());
    }
    CHECK(bytes[0] == bytes[1]);
}

TEST_CASE("the box-filtered checker: a point where the box is tiny, the even share where it is huge")
{
    CHECK(square_wave_average(0.5, 0.0) == 1.0);
    CHECK(square_wave_average(1.5, 0.0) == -1.0);
    CHECK(square_wave_average(-0.5, 0.0) == -1.0);  // floor(-0.5) = -1: odd
    CHECK(square_wave_average(0.5, 1.0) == doctest::Approx(1.0));   // [0, 1]: all of square 0
    CHECK(square_wave_average(0.25, 0.5) == doctest::Approx(1.0));
    CHECK(square_wave_average(1.0, 1.0) == doctest::Approx(0.0));   // half +1, half -1
    CHECK(square_wave_average(7.3, 200.0) == doctest::Approx(0.0).epsilon(0.01));
    CHECK(first_colour_share(0.5, 0.5, 0.0, 0.0) == 1.0);           // square (0, 0): even
    CHECK(first_colour_share(1.5, 0.5, 0.0, 0.0) == 0.0);           // square (1, 0): odd
    CHECK(first_colour_share(3.1, 8.7, 40.0, 40.0) == doctest::Approx(0.5).epsilon(0.02));
}

TEST_CASE("the filtered checker agrees with the point checker close up and averages far away")
{
    const Plane floor = make_plane({0.0f, 100.0f, 0.0f}, {0.0f, -1.0f, 0.0f});
    const Checker checker{vec3(0.0f), 120.0f};
    const vec3 colour(1.0f), eye(0.0f, 0.0f, -600.0f);
    const Camera camera{.eye = eye};
    Random random(7);
    int agree = 0, tries = 0;
    for (int i = 0; i < 200; ++i) {
        // Steeply down, near the eye (at height 0, the floor at y = 100): a pixel spans a
        // small part of a square.
        const vec3 through(random.uniform_float(-300.0f, 300.0f), 240.0f, 255.0f);
        const vec3 p = eye + (100.0f / through.y) * through;
        const vec3 point = checker_colour(checker, colour, surface_coordinates(floor, p));
        const vec3 filtered = filtered_checker(floor, checker, colour, camera, through, 1.0f, p);
        ++tries;
        agree += glm::length(point - filtered) < 0.05f ? 1 : 0;
    }
    CHECK(agree > tries * 9 / 10);  // all but the pixels a square's side crosses
    // Towards the horizon a pixel covers many squares: the average of the two colours.
    const vec3 through(40.0f, 0.3f, 255.0f);
    const vec3 p = eye + (100.0f / through.y) * through;
    const vec3 far = filtered_checker(floor, checker, colour, camera, through, 1.0f, p);
    CHECK(far.r == doctest::Approx(0.5f).epsilon(0.1));
}

TEST_CASE("the reference cache: read back exactly, refused when stale or broken")
{
    const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                         ("raystep-reference-test-" + std::to_string(::getpid()));
    std::filesystem::remove_all(folder);
    Image image(5, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) set_level(image, x, y, 10 * x, 20 * y, 7);
    const ReferenceKey key{"gallery", 5, 3, 16};
    const std::string said = cache_reference(folder.string(), key, image);
    CHECK(said.rfind("cached in ", 0) == 0);
    const std::string path = (folder / key.file_name()).string();
    const std::optional<Image> back = read_reference(path, key);
    REQUIRE(back);
    CHECK(back->bytes() == image.bytes());
    // Another key (samples, size, scene) does not take this file.
    CHECK_FALSE(read_reference(path, ReferenceKey{"gallery", 5, 3, 64}));
    CHECK_FALSE(read_reference(path, ReferenceKey{"gallery", 3, 5, 16}));
    CHECK_FALSE(read_reference(path, ReferenceKey{"specks", 5, 3, 16}));
    // A truncated file is broken: refused.
    std::filesystem::resize_file(path, std::filesystem::file_size(path) - 1);
    CHECK_FALSE(read_reference(path, key));
    CHECK_FALSE(read_reference((folder / "missing.ref").string(), key));
    // A folder that cannot be made is reported, not thrown.
    const std::string blocked = cache_reference(path + "/inside", key, image);
    CHECK(blocked.rfind("not cached", 0) == 0);
    std::filesystem::remove_all(folder);
}

TEST_CASE("the equal-error reading interpolates between the table's stratified rows")
{
    std::vector<TableRow> rows;
    const auto row = [](const Method& m, double rays, double rmse) {
        TableRow r;
        r.method = m;
        r.rays_per_pixel = rays;
        r.error.all.rmse = rmse;
        return r;
    };
    rows.push_back(row({"grid", 1}, 1.0, 8.0));
    rows.push_back(row({"stratified", 4}, 4.0, 4.0));
    rows.push_back(row({"stratified", 16}, 16.0, 2.0));
    const auto middle = uniform_rays_for(rows, std::sqrt(8.0));  // halfway on log scales
    REQUIRE(middle);
    CHECK(middle->rays_per_pixel == doctest::Approx(8.0));
    CHECK_FALSE(middle->extrapolated);
    const auto past = uniform_rays_for(rows, 1.0);
    REQUIRE(past);
    CHECK(past->rays_per_pixel == doctest::Approx(64.0));
    CHECK(past->extrapolated);
}
