// Chapter 08: the SIMD renderer against chapter 07's renderer, threads, the BVH, the kernels a
// scene selects, the sRGB byte table and the SIMD intersection. Built with chapter 08's own
// flags (-march=native), so it tests the code 08_fast runs.
#include <doctest/doctest.h>

#include <bit>
#include <cstdlib>
#include <random>

#include "chapters/08_fast/fast.hpp"
#include "chapters/08_fast/chapter07.hpp"

using namespace raystep;

namespace {

Camera camera_of(int width, int height)
{
    Camera c;
    c.width = width;
    c.height = height;
    return c;
}

struct Diff {
    int worst = 0;        // largest difference in any channel
    std::size_t off = 0;  // pixels with any channel different
};

Diff compare(const Image& a, const Image& b)
{
    Diff d;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            int worst = 0;
            for (int k = 0; k < 3; ++k)
                worst = std::max(worst, std::abs(int(a.pixel(x, y)[k]) - int(b.pixel(x, y)[k])));
            d.worst = std::max(d.worst, worst);
            d.off += worst > 0 ? 1 : 0;
        }
    return d;
}

Image render_fast(const SphereScene& scene, const Camera& camera, fast::Settings settings,
                  Counters& counters)
{
    Image image(camera.width, camera.height);
    const fast::Renderer renderer(scene, camera, settings);
    renderer.render(image, counters);
    return image;
}

}  // namespace

TEST_CASE("08_fast draws chapter 07's image of the bench scene (at most 1 level on 0.05% of pixels)")
{
    const SphereScene scene = bench_spheres();
    const Camera camera = camera_of(640, 480);
    Image reference(640, 480);
    Counters expected, got;
    Chapter07Renderer(scene).render(camera, DirectionTable(camera), reference, expected);
    const Image fast_image = render_fast(scene, camera, {}, got);
    const Diff d = compare(reference, fast_image);
    INFO("pixels that differ: " << d.off << ", largest difference " << d.worst);
    CHECK(d.worst <= 1);
    CHECK(static_cast<double>(d.off) <= 0.0005 * 640 * 480);
    // The same rays were traced: the packets only group them.
    CHECK(got.primary_rays == expected.primary_rays);
    CHECK(got.shadow_rays == expected.shadow_rays);
    CHECK(got.reflection_rays == expected.reflection_rays);
    CHECK(got.primary_rays + got.shadow_rays + got.reflection_rays > 800000);  // issue 5: ~830k
}

TEST_CASE("08_fast draws chapter 07's gallery (spheres and a checkered floor plane), with and without a BVH")
{
    const SphereScene scene = scene_by_name("chapter07");
    REQUIRE(scene.planes.size() == 1);
    const Camera camera = camera_of(320, 240);
    Image reference(320, 240);
    Counters expected;
    Chapter07Renderer(scene).render(camera, DirectionTable(camera), reference, expected);
    for (fast::Accel accel : {fast::Accel::brute, fast::Accel::bvh}) {
        for (bool simd_shading : {true, false}) {
            fast::Settings s;
            s.accel = accel;
            s.simd_shading = simd_shading;
            Counters got;
            const Image image = render_fast(scene, camera, s, got);
            const Diff d = compare(reference, image);
            INFO("BVH " << (accel == fast::Accel::bvh) << ", SIMD shading " << simd_shading
                        << ": pixels that differ: " << d.off << ", largest difference " << d.worst);
            CHECK(d.worst <= 1);
            CHECK(static_cast<double>(d.off) <= 0.0005 * 320 * 240);
            CHECK(got.shadow_rays == expected.shadow_rays);
            CHECK(got.reflection_rays == expected.reflection_rays);
        }
    }
}

TEST_CASE("08_fast with scalar shading, without the sqrt skip or the table draws the same image")
{
    const SphereScene scene = bench_spheres();
    const Camera camera = camera_of(200, 150);
    Counters c0, c1, c2, c3;
    const Image base = render_fast(scene, camera, {}, c0);
    fast::Settings scalar_shading;
    scalar_shading.simd_shading = false;
    fast::Settings no_skip;
    no_skip.skip_sqrt = false;
    fast::Settings no_table;
    no_table.direction_table = false;
    CHECK(base.bytes() == render_fast(scene, camera, scalar_shading, c1).bytes());
    CHECK(base.bytes() == render_fast(scene, camera, no_skip, c2).bytes());
    CHECK(base.bytes() == render_fast(scene, camera, no_table, c3).bytes());
}

TEST_CASE("08_fast's image and counters do not depend on the number of threads")
{
    const SphereScene scene = random_scene(50);
    const Camera camera = camera_of(203, 97);  // not a multiple of 16 wide: a partial packet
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
    CHECK(one.intersection_tests == two.intersection_tests);
    CHECK(one.shadow_rays == three.shadow_rays);
    CHECK(one.hits == three.hits);
}

TEST_CASE("the BVH and brute force draw the same image of random500, with far fewer tests")
{
    const SphereScene scene = random_scene(500);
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
    const SphereScene scene = random_scene(500);
    const Bvh bvh = build_bvh(scene.spheres);
    std::vector<int> seen(scene.spheres.size(), 0);
    for (const BvhNode& n : bvh.nodes) {
        if (n.count == 0) continue;
        CHECK(n.count <= Bvh::kLeafSize);
        for (int k = n.first; k < n.first + n.count; ++k) {
            const int i = bvh.order[static_cast<std::size_t>(k)];
            ++seen[static_cast<std::size_t>(i)];
            const Sphere& s = scene.spheres[static_cast<std::size_t>(i)];
            CHECK(glm::all(glm::lessThanEqual(n.lo, s.center - vec3(s.radius))));
            CHECK(glm::all(glm::greaterThanEqual(n.hi, s.center + vec3(s.radius))));
        }
    }
    for (int count : seen) CHECK(count == 1);
}

TEST_CASE("the kernel follows the scene: no shadow rays without lights, no reflections without mirrors")
{
    SphereScene dark = bench_spheres();
    dark.lights.clear();
    SphereScene matte = bench_spheres();
    for (Material& m : matte.materials) m.reflectivity = 0.0f;

    CHECK_FALSE(fast::choose_kernel(dark).shadows);
    CHECK(fast::choose_kernel(dark).reflections);
    CHECK(fast::choose_kernel(matte).shadows);
    CHECK_FALSE(fast::choose_kernel(matte).reflections);
    CHECK_FALSE(fast::choose_kernel(bench_spheres()).bvh);
    CHECK_FALSE(fast::choose_kernel(random_scene(fast::kBvhCrossover - 1)).bvh);  // + the ground
    CHECK(fast::choose_kernel(random_scene(fast::kBvhCrossover)).bvh);
    CHECK(fast::choose_kernel(random_scene(500)).bvh);

    const Camera camera = camera_of(160, 120);
    Counters dark_c, matte_c, full_c;
    render_fast(dark, camera, {}, dark_c);
    render_fast(matte, camera, {}, matte_c);
    render_fast(bench_spheres(), camera, {}, full_c);
    CHECK(dark_c.shadow_rays == 0);
    CHECK(dark_c.reflection_rays > 0);
    CHECK(matte_c.reflection_rays == 0);
    CHECK(matte_c.shadow_rays > 0);
    CHECK(full_c.shadow_rays > 0);
    CHECK(full_c.reflection_rays > 0);
    // Each kernel still draws the reference's picture of its scene.
    for (const SphereScene* s : {&dark, &matte}) {
        Image ref(160, 120), fast_image(160, 120);
        Counters c;
        Chapter07Renderer(*s).render(camera, DirectionTable(camera), ref, c);
        const fast::Renderer r(*s, camera);
        r.render(fast_image, c);
        CHECK(compare(ref, fast_image).worst <= 1);
    }
}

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

TEST_CASE("the SIMD intersection gives the scalar robust intersection's bits, far spheres and grazing rays included")
{
    std::mt19937 gen(8);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    int compared = 0, hits = 0;
    for (int round = 0; round < 400; ++round) {
        // Centres from 1 to 1e6 away, radii from 1e-3 to 1e4: the stiff cases of chapter 03.
        const float distance = std::pow(10.0f, 3.0f * (u(gen) + 1.0f));
        const vec3 centre = distance * glm::normalize(vec3(u(gen), u(gen), u(gen)) + vec3(0, 0, 1.5f));
        const float radius = std::pow(10.0f, 3.5f * u(gen) + 0.5f);
        fast::Packet p;
        vec3 o[16], d[16];
        for (int l = 0; l < 16; ++l) {
            o[l] = vec3(u(gen), u(gen), u(gen)) * (l % 4 == 0 ? radius * 2.0f : 1.0f);
            // Aim near the rim: some lanes graze, some miss by a hair.
            const vec3 aim = centre + radius * (1.0f + 1e-3f * u(gen)) * glm::normalize(vec3(u(gen), u(gen), u(gen)));
            d[l] = l == 15 ? vec3(0.0f) : glm::normalize(aim - o[l]);
            p.ox[l] = o[l].x; p.oy[l] = o[l].y; p.oz[l] = o[l].z;
            p.dx[l] = d[l].x; p.dy[l] = d[l].y; p.dz[l] = d[l].z;
        }
        p.finish();
        const fast::LaneHits h = fast::intersect_lanes<true>(p, centre.x, centre.y, centre.z, radius,
                                                             simd::splat_mask(-1));
        for (int l = 0; l < 16; ++l) {
            const std::optional<float> t = intersect_robust(o[l], d[l], centre, radius);
            ++compared;
            REQUIRE(bool(t) == (h.hit[l] != 0));
            if (t) {
                ++hits;
                CHECK(std::bit_cast<std::uint32_t>(*t) == std::bit_cast<std::uint32_t>(h.t[l]));
            }
        }
    }
    CHECK(compared == 6400);
    CHECK(hits > 1000);
    CHECK(hits < 6000);
}
