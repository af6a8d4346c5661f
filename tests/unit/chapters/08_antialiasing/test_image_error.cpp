// Chapter 08's error against the reference: the metric on images with known answers, the
// reference cached on disk and read back, and the equal-error reading of the table.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "chapters/08_antialiasing/image_error.hpp"
#include "chapters/08_antialiasing/reference_lab.hpp"
#include "chapters/08_antialiasing/table_lab.hpp"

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
