// Chapter 08's supersampling, uniform and adaptive: the same image from any number of threads,
// and adaptive sampling refining only where the picture changes.
#include <doctest/doctest.h>

#include <vector>

#include "chapters/08_antialiasing/adaptive.hpp"
#include "chapters/08_antialiasing/image_error.hpp"
#include "chapters/08_antialiasing/methods_lab.hpp"
#include "chapters/08_antialiasing/reference_lab.hpp"
#include "chapters/08_antialiasing/uniform.hpp"

using namespace raystep;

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
