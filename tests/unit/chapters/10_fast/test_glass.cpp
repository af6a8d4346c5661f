// Chapter 10 with chapter 09's glass: the fast renderer against chapter 09's renderer on the
// glass scene (images and counts), the glass path left out where there is no glass, and the two
// stiff packets: every lane on glass, no lane on glass.
#include <doctest/doctest.h>

#include <cstdlib>

#include "chapters/10_fast/renderer.hpp"
#include "chapters/10_fast/scenes.hpp"
#include "chapters/09_refraction/render.hpp"
#include "tests/unit/chapters/10_fast/image_contract.hpp"

using namespace raystep;
using namespace raystep::fast_test;

namespace {

struct FastFrame {
    Image image;
    Counters counters;
};

FastFrame render_fast(const Scene& scene, const Camera& camera, fast::Settings settings, int max_depth)
{
    settings.max_depth = max_depth;
    FastFrame f{Image(camera.width, camera.height), {}};
    const fast::Renderer renderer(scene, camera, settings);
    renderer.render(f.image, f.counters);
    return f;
}

struct GlassFrame {
    Image image;
    Counters tally;
};

GlassFrame render_10(const Scene& scene, const Camera& camera, int max_depth)
{
    GlassFrame f{Image(camera.width, camera.height), {}};
    f.tally = render_glass(scene, camera, DirectionTable(camera), glass_settings_for(scene, max_depth), 1, f.image, [] {});
    return f;
}

std::uint64_t refraction_rays(const Counters& t) { return t.refraction_rays_total(); }

// The rays chapter 09 traced, counted alike: its own scalar code traced every glass lane's subtree.
void check_counts_of_10(const FastFrame& f, const Counters& t)
{
    CHECK(f.counters.primary_rays == t.primary_rays);
    CHECK(f.counters.shadow_rays == t.shadow_rays);
    CHECK(f.counters.reflection_rays == t.reflection_rays);
    CHECK(f.counters.hits == t.hits);
    CHECK(f.counters.fresnel_terms == t.fresnel_terms);
    CHECK(f.counters.total_internal_reflections == t.total_internal_reflections);
    CHECK(f.counters.refraction_rays_total() == refraction_rays(t));
}

}  // namespace

TEST_CASE("10_fast draws chapter 09's glass scene: exactly without shortcuts, within the contract with them")
{
    const Scene scene = scene_by_name("glass");
    const int depth = max_depth_for("glass");
    REQUIRE(depth == kMaxDepthLimit);  // as chapter 09 draws it
    const Camera camera = camera_of(320, 240);
    const GlassFrame reference = render_10(scene, camera, depth);
    for (bool packets : {true, false})
        for (fast::Accel accel : {fast::Accel::brute, fast::Accel::bvh})
            for (int threads : {1, 2})
                for (bool exact : {true, false}) {
                    fast::Settings s = exact ? fast::Settings::exact() : fast::Settings{};
                    s.accel = accel;
                    s.threads = threads;
                    s.glass_in_packets = packets;
                    const FastFrame f = render_fast(scene, camera, s, depth);
                    const Diff d = compare(reference.image, f.image);
                    INFO("packets " << packets << ", BVH " << (accel == fast::Accel::bvh) << ", threads " << threads
                                    << ", exact " << exact << ": pixels that differ " << d.off
                                    << ", largest difference " << d.worst);
                    MESSAGE("packets " << packets << ", BVH " << (accel == fast::Accel::bvh) << ", threads "
                                       << threads << ", exact " << exact << ": pixels that differ " << d.off
                                       << ", largest difference " << d.worst);
                    CHECK(f.counters.primary_rays == reference.tally.primary_rays);
                    // In packets no lane is handed to chapter 09's code; lane by lane, the glass ones are.
                    CHECK((f.counters.glass_lanes > 0) == !packets);
                    CHECK(f.counters.glass_shadow_lanes > 0);
                    if (exact) {
                        CHECK(f.image.bytes() == reference.image.bytes());
                        check_counts_of_10(f, reference.tally);
                        if (packets) CHECK(f.counters.per_depth == reference.tally.per_depth);
                        // Brute force tests what chapter 09 tests, shadow rays through glass too.
                        if (packets && accel == fast::Accel::brute)
                            CHECK(f.counters.intersection_tests == reference.tally.intersection_tests);
                    }
                    check_within_contract(reference.image, f.image);
                }
}

TEST_CASE("glass in packets: the rays of every depth regrouped into packets at least 75 % full")
{
    const Scene scene = scene_by_name("glass");
    const Camera camera = camera_of(320, 240);
    fast::Settings s;
    s.max_depth = max_depth_for("glass");
    const fast::Renderer renderer(scene, camera, s);
    Image image(camera.width, camera.height);
    Counters counters;
    fast::LaneTally lanes;
    renderer.render(image, counters, &lanes);
    // Depth 0 is the rows' pixels: 320 is a whole number of packets, so every lane is live.
    CHECK(lanes.occupancy(0) == 1.0);
    CHECK(lanes.lanes[0] == counters.primary_rays);
    std::uint64_t deeper = 0;
    const auto bands = static_cast<std::uint64_t>((camera.height + s.band_rows - 1) / s.band_rows);
    for (std::size_t d = 1; d < lanes.lanes.size(); ++d) {
        INFO("depth " << d);
        CHECK(lanes.lanes[d] == counters.per_depth[d]);  // every ray traced in some packet
        // At most one packet per band and depth is partial: the last of the band's queue.
        CHECK(lanes.packets[d] <= (lanes.lanes[d] + simd::kLanes - 1) / simd::kLanes + bands);
        deeper += lanes.lanes[d];
    }
    CHECK(deeper == counters.reflection_rays + counters.refraction_rays_total());
    MESSAGE("mean occupancy of the secondary packets " << lanes.occupancy(-1));
    CHECK(lanes.occupancy(-1) >= 0.75);
    CHECK(lanes.peak_bytes > 0);
    // The shadow rays, regrouped by light: every one traced in some packet, the packets nearly
    // full where each packet's own would be about half full with 16 lanes (a lane facing away
    // from a light sends it none).
    CHECK(lanes.shadow_lanes == counters.shadow_rays);
    MESSAGE("shadow packets: " << lanes.shadow_occupancy() << " live, " << lanes.shadow_occupancy(false)
                               << " had each packet sent its own");
    CHECK(lanes.shadow_occupancy() >= 0.9);
    CHECK(lanes.shadow_occupancy(false) < lanes.shadow_occupancy() - 0.3);
}

TEST_CASE("the glass scene's image and glass counts do not depend on the number of threads")
{
    const Scene scene = scene_by_name("glass");
    const Camera camera = camera_of(203, 97);  // partial packets at the end of each row
    fast::Settings s;
    s.threads = 1;
    const FastFrame one = render_fast(scene, camera, s, max_depth_for("glass"));
    s.threads = 2;
    const FastFrame two = render_fast(scene, camera, s, max_depth_for("glass"));
    CHECK(one.image.bytes() == two.image.bytes());
    CHECK(one.counters.glass_lanes == two.counters.glass_lanes);
    CHECK(one.counters.glass_shadow_lanes == two.counters.glass_shadow_lanes);
    CHECK(one.counters.fresnel_terms == two.counters.fresnel_terms);
    CHECK(one.counters.shadow_rays == two.counters.shadow_rays);
}

TEST_CASE("the glass scene's image and counts do not depend on how many rows a band holds")
{
    // 97 rows: no band size below divides it evenly, so the last band is always short.
    const Scene scene = scene_by_name("glass");
    const Camera camera = camera_of(203, 97);
    fast::Settings s;
    s.threads = 1;
    const FastFrame reference = render_fast(scene, camera, s, max_depth_for("glass"));
    for (int rows : {0, 1, 3, 8, 200}) {  // 0: taken as 1; 200: the whole image in one band
        CAPTURE(rows);
        s.threads = 2;
        s.band_rows = rows;
        const FastFrame f = render_fast(scene, camera, s, max_depth_for("glass"));
        CHECK(f.image.bytes() == reference.image.bytes());
        CHECK(f.counters.shadow_rays == reference.counters.shadow_rays);
        CHECK(f.counters.reflection_rays == reference.counters.reflection_rays);
        CHECK(f.counters.refraction_rays_total() == reference.counters.refraction_rays_total());
        CHECK(f.counters.intersection_tests == reference.counters.intersection_tests);
        CHECK(f.counters.hits == reference.counters.hits);
    }
}

TEST_CASE("scenes without glass take none of the glass path: chapter 07's image, and no glass work")
{
    const Camera camera = camera_of(320, 240);
    for (const char* name : {"chapter07", "bench"}) {
        const Scene scene = scene_by_name(name);
        INFO("scene " << name);
        CHECK_FALSE(fast::choose_kernel(scene, {}).glass);
        CHECK(describe(fast::choose_kernel(scene, {})).find("glass") == std::string::npos);
        Image reference(camera.width, camera.height);
        Counters expected;
        render_frame(scene, camera, DirectionTable(camera), trace_settings_for(scene, kBenchMaxDepth), reference,
                     expected);
        for (bool exact : {true, false}) {
            const FastFrame f =
                render_fast(scene, camera, exact ? fast::Settings::exact() : fast::Settings{}, max_depth_for(name));
            if (exact) CHECK(f.image.bytes() == reference.bytes());
            check_within_contract(reference, f.image);
            CHECK(f.counters.glass_lanes == 0);
            CHECK(f.counters.glass_shadow_lanes == 0);
            CHECK(f.counters.fresnel_terms == 0);
            CHECK(f.counters.refraction_rays_total() == 0);
        }
    }
    CHECK(fast::choose_kernel(scene_by_name("glass"), {}).glass);
}

TEST_CASE("a packet where every lane hits glass, and one where none does")
{
    const Camera camera = camera_of(67, 33);  // 67: the last packet of a row is partial
    const int depth = max_depth_for("glass");
    // Every lane: a glass sphere 10 units in front of the eye, wider than the view, around the
    // whole gallery. Every primary lane goes to chapter 09's code, so even the shortcuts leave
    // the image chapter 09's, bit for bit.
    Scene every = scene_by_name("chapter07");
    every.add(Sphere{camera.eye + vec3(0.0f, 0.0f, 1010.0f), 1000.0f}, glass(1.5f));
    const GlassFrame every_10 = render_10(every, camera, depth);
    for (bool packets : {true, false})
        for (bool exact : {true, false}) {
            fast::Settings s = exact ? fast::Settings::exact() : fast::Settings{};
            s.glass_in_packets = packets;
            const FastFrame f = render_fast(every, camera, s, depth);
            INFO("packets " << packets << ", exact " << exact);
            CHECK(f.counters.glass_lanes == (packets ? 0u : static_cast<std::uint64_t>(camera.width * camera.height)));
            CHECK(f.counters.fresnel_terms >= static_cast<std::uint64_t>(camera.width * camera.height));
            CHECK(f.counters.reflection_rays == every_10.tally.reflection_rays);
            // Lane by lane, chapter 09's code draws every pixel, shortcuts or not; in packets the
            // shortcuts shade the opaque surfaces seen through the glass.
            if (exact || !packets) CHECK(f.image.bytes() == every_10.image.bytes());
            check_within_contract(every_10.image, f.image);
        }
    // No lane: a glass sphere behind the eye, which no ray of the frame meets. The glass path is
    // on, yet every lane stays SIMD: chapter 07's image, which chapter 09 draws too.
    Scene none = scene_by_name("chapter07");
    none.add(Sphere{camera.eye - vec3(0.0f, 0.0f, 3000.0f), 50.0f}, glass(1.5f));
    const GlassFrame none_10 = render_10(none, camera, kBenchMaxDepth);
    Image reference_07(camera.width, camera.height);
    Counters c07;
    render_frame(none, camera, DirectionTable(camera), trace_settings_for(none, kBenchMaxDepth), reference_07, c07);
    CHECK(none_10.image.bytes() == reference_07.bytes());
    for (bool exact : {true, false}) {
        const FastFrame f = render_fast(none, camera, exact ? fast::Settings::exact() : fast::Settings{}, kBenchMaxDepth);
        CHECK(fast::choose_kernel(none, {}).glass);
        CHECK(f.counters.glass_lanes == 0);
        CHECK(f.counters.fresnel_terms == 0);
        if (exact) CHECK(f.image.bytes() == none_10.image.bytes());
        check_within_contract(none_10.image, f.image);
    }
}
