// Chapter 10: the SIMD renderer against chapter 07's renderer (images and counts), each exact
// trick, the shortcuts' tolerance, threads, the BVH and the kernel a scene selects
// (the other test_*.cpp here test the pieces). Built with chapter 10's own flags
// (-march=native), so it tests the code 10_fast runs.
#include <doctest/doctest.h>

#include <atomic>
#include <cstdlib>
#include <vector>

#include "chapters/07_reflections/reflections.hpp"
#include "chapters/10_fast/renderer.hpp"
#include "chapters/10_fast/scenes.hpp"
#include "tests/unit/chapters/10_fast/image_contract.hpp"

using namespace raystep;
using namespace raystep::fast_test;

namespace {

Image render_fast(const Scene& scene, const Camera& camera, fast::Settings settings, Counters& counters)
{
    Image image(camera.width, camera.height);
    const fast::Renderer renderer(scene, camera, settings);
    renderer.render(image, counters);
    return image;
}

Image render_07(const Scene& scene, const Camera& camera, Counters& counters)
{
    Image image(camera.width, camera.height);
    render_frame(scene, camera, DirectionTable(camera), TraceSettings{}, image, counters);
    return image;
}

void check_same_counts(const Counters& a, const Counters& b)
{
    CHECK(a.primary_rays == b.primary_rays);
    CHECK(a.shadow_rays == b.shadow_rays);
    CHECK(a.reflection_rays == b.reflection_rays);
    CHECK(a.intersection_tests == b.intersection_tests);
    CHECK(a.hits == b.hits);
}

}  // namespace

TEST_CASE("10_fast draws chapter 07's image of the bench scene: exactly without shortcuts, within the contract with them")
{
    const Scene scene = bench_scene();
    const Camera camera = camera_of(640, 480);
    Counters expected, exact_c, fast_c;
    const Image reference = render_07(scene, camera, expected);
    CHECK(render_fast(scene, camera, fast::Settings::exact(), exact_c).bytes() == reference.bytes());
    check_within_contract(reference, render_fast(scene, camera, {}, fast_c));
    // The same rays, tests and hits, counted as chapter 07 counts them.
    check_same_counts(exact_c, expected);
    CHECK(fast_c.primary_rays + fast_c.shadow_rays + fast_c.reflection_rays > 800000);  // ~830k
}

TEST_CASE("10_fast draws chapter 07's gallery (spheres and a checkered floor plane), with and without a BVH")
{
    const Scene scene = scene_by_name("chapter07");
    REQUIRE(count_of<Plane>(scene) == 1);
    const Camera camera = camera_of(320, 240);
    Counters expected;
    const Image reference = render_07(scene, camera, expected);
    for (fast::Accel accel : {fast::Accel::brute, fast::Accel::bvh}) {
        for (bool exact : {true, false}) {
            fast::Settings s = exact ? fast::Settings::exact() : fast::Settings{};
            s.accel = accel;
            Counters got;
            const Image image = render_fast(scene, camera, s, got);
            INFO("BVH " << (accel == fast::Accel::bvh) << ", exact " << exact);
            if (exact) CHECK(image.bytes() == reference.bytes());
            check_within_contract(reference, image);
            CHECK(got.primary_rays == expected.primary_rays);
            if (accel == fast::Accel::brute && exact) check_same_counts(got, expected);
        }
    }
}

TEST_CASE("each exact trick leaves the image as it was, bit for bit")
{
    const Scene scene = bench_scene();
    const Camera camera = camera_of(203, 150);  // not a multiple of 16 wide: a partial packet
    Counters c;
    const Image base = render_fast(scene, camera, {}, c);
    fast::Settings s;
    s.skip_sqrt = false;
    CHECK(base.bytes() == render_fast(scene, camera, s, c).bytes());
    s = {};
    s.direction_table = false;
    CHECK(base.bytes() == render_fast(scene, camera, s, c).bytes());
    s = {};
    s.eye_terms = false;
    CHECK(base.bytes() == render_fast(scene, camera, s, c).bytes());
    s = {};
    s.packed_pixels = false;
    CHECK(base.bytes() == render_fast(scene, camera, s, c).bytes());
    s = {};
    s.sky_bytes = false;
    CHECK(base.bytes() == render_fast(scene, camera, s, c).bytes());
    s = {};
    s.cones = false;
    CHECK(base.bytes() == render_fast(scene, camera, s, c).bytes());
}

TEST_CASE("10_fast's image and counters do not depend on the number of threads")
{
    const Scene scene = random_scene(50);
    const Camera camera = camera_of(203, 97);
    Counters one, two, three;
    fast::Settings s;
    s.threads = 1;
    const Image a = render_fast(scene, camera, s, one);
    s.threads = 2;
    const Image b = render_fast(scene, camera, s, two);
    s.threads = 3;
    const Image c = render_fast(scene, camera, s, three);
    CHECK(a.bytes() == b.bytes());
    CHECK(a.bytes() == c.bytes());
    check_same_counts(one, two);
    check_same_counts(one, three);
}

TEST_CASE("10_fast's rows handed out in blocks draw every row once, whatever the block's size")
{
    // 97 rows: no block size below divides it evenly, so the last block is always short.
    const Scene scene = random_scene(50);
    const Camera camera = camera_of(203, 97);
    Counters reference_counts;
    fast::Settings s;
    s.threads = 1;
    s.rows_per_task = 1;
    const Image reference = render_fast(scene, camera, s, reference_counts);
    CHECK(reference_counts.primary_rays == 203u * 97u);
    for (int block : {0, 2, 8, 96, 200}) {  // 0: taken as 1; 200: the whole image in one block
        CAPTURE(block);
        Counters c;
        s.threads = 3;
        s.rows_per_task = block;
        CHECK(render_fast(scene, camera, s, c).bytes() == reference.bytes());
        check_same_counts(reference_counts, c);
    }
}

TEST_CASE("the kept workers run every id once per job, frame after frame, and one renderer draws many frames alike")
{
    for (int count : {1, 2, 3}) {
        fast::Workers workers(count, false);
        CHECK(workers.count() == count);
        for (int job = 0; job < 50; ++job) {
            std::vector<std::atomic<int>> runs(static_cast<std::size_t>(count));
            workers.run([&](int id) { runs[static_cast<std::size_t>(id)].fetch_add(1); });
            for (const std::atomic<int>& r : runs) REQUIRE(r.load() == 1);
        }
    }
    // The same renderer, its threads kept between frames: every frame the same bytes and counts.
    const Scene scene = random_scene(50);
    fast::Settings s;
    s.threads = 2;
    const fast::Renderer renderer(scene, camera_of(97, 41), s);
    Image first(97, 41), again(97, 41);
    Counters c1, c2;
    renderer.render(first, c1);
    for (int frame = 0; frame < 5; ++frame) {
        Counters c;
        renderer.render(again, c);
        CHECK(again.bytes() == first.bytes());
        if (frame == 0) c2 = c;
    }
    check_same_counts(c1, c2);
}

TEST_CASE("the BVH and brute force draw the same image of random500, with far fewer tests")
{
    const Scene scene = random_scene(500);
    const Camera camera = camera_of(320, 240);
    Counters brute_c, bvh_c;
    fast::Settings brute;
    brute.accel = fast::Accel::brute;
    fast::Settings bvh;
    bvh.accel = fast::Accel::bvh;
    const Image a = render_fast(scene, camera, brute, brute_c);
    const Image b = render_fast(scene, camera, bvh, bvh_c);
    const Diff d = compare(a, b);
    INFO("pixels that differ: " << d.off);
    CHECK(d.off == 0);
    CHECK(brute_c.hits == bvh_c.hits);
    CHECK(brute_c.shadow_rays == bvh_c.shadow_rays);
    CHECK(brute_c.reflection_rays == bvh_c.reflection_rays);
    CHECK(bvh_c.intersection_tests * 10 < brute_c.intersection_tests);
}

TEST_CASE("the BVH holds every sphere once, each inside its leaf's box")
{
    const std::vector<Sphere> spheres = shapes_of<Sphere>(random_scene(500));
    const Bvh bvh = build_bvh(spheres);
    std::vector<int> seen(spheres.size(), 0);
    for (const BvhNode& n : bvh.nodes) {
        if (n.count == 0) continue;
        CHECK(n.count <= Bvh::kLeafSize);
        for (int k = n.first; k < n.first + n.count; ++k) {
            const int i = bvh.order[static_cast<std::size_t>(k)];
            ++seen[static_cast<std::size_t>(i)];
            const Sphere& s = spheres[static_cast<std::size_t>(i)];
            CHECK(glm::all(glm::lessThanEqual(n.lo, s.centre - vec3(s.radius))));
            CHECK(glm::all(glm::greaterThanEqual(n.hi, s.centre + vec3(s.radius))));
        }
    }
    for (int count : seen) CHECK(count == 1);
}

TEST_CASE("the kernel follows the scene: no shadow rays without lights, no reflections without mirrors")
{
    Scene dark = bench_scene();
    dark.lights.clear();
    Scene matte = bench_scene();
    for (Object& o : matte.objects) o.material.reflectivity = 0.0f;
    const fast::Settings automatic;
    CHECK_FALSE(fast::choose_kernel(bench_scene(), automatic).bvh);
    CHECK_FALSE(fast::choose_kernel(random_scene(fast::kBvhCrossover - 1), automatic).bvh);  // + the ground
    CHECK(fast::choose_kernel(random_scene(fast::kBvhCrossover), automatic).bvh);
    CHECK(fast::choose_kernel(random_scene(500), automatic).bvh);

    const Camera camera = camera_of(160, 120);
    for (const Scene* s : {&dark, &matte}) {
        Counters expected, got;
        const Image reference = render_07(*s, camera, expected);
        check_within_contract(reference, render_fast(*s, camera, {}, got));
        CHECK(got.shadow_rays == expected.shadow_rays);
        CHECK(got.reflection_rays == expected.reflection_rays);
    }
    Counters dark_c, matte_c;
    render_fast(dark, camera, {}, dark_c);
    render_fast(matte, camera, {}, matte_c);
    CHECK(dark_c.shadow_rays == 0);
    CHECK(dark_c.reflection_rays > 0);
    CHECK(matte_c.reflection_rays == 0);
    CHECK(matte_c.shadow_rays > 0);
}
