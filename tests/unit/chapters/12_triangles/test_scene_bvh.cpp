// Chapter 12: the scene's tree (scene_bvh.hpp) answers as chapter 02's loop does, and the
// chapter's picture through it is the loop's picture, byte for byte; the leak picture marks
// Moeller-Trumbore's leaks and the watertight test has none.
#include <doctest/doctest.h>

#include <cstring>
#include <optional>

#include "chapters/06_shadows/shadows.hpp"
#include "chapters/12_triangles/boxes_picture.hpp"
#include "chapters/12_triangles/leak_picture.hpp"
#include "chapters/12_triangles/render.hpp"
#include "chapters/12_triangles/scene_bvh.hpp"
#include "chapters/12_triangles/triangle_scene.hpp"
#include "common/maths/random.hpp"
#include "common/shapes/mesh_shapes.hpp"

using namespace raystep;

namespace {

// The chapter's scene with a small model in place of the file's: an icosphere of level 3.
Scene small_scene() { return triangle_scene(icosphere(3)); }

}  // namespace

TEST_CASE("scene bvh: the closest hit and the shadow query are the loop's, on random rays")
{
    const Scene scene = small_scene();
    validate(scene);
    const SceneBvh bvh(scene);
    CHECK(bvh.bounded_objects() == scene.objects.size() - 1);  // all but the ground plane
    Random random(12);
    int hits = 0, blocked = 0;
    for (int i = 0; i < 20000; ++i) {
        const vec3 origin = vec3(random.in_ball(900.0));
        const vec3 target = vec3(dvec3(0.0, 100.0, 0.0) + random.in_ball(400.0));
        const Ray ray{origin, glm::normalize(target - origin)};
        Counters loop_counters, tree_counters;
        TreeCounters tree;
        const std::optional<Hit> expected = closest_hit(ray, scene, loop_counters);
        const std::optional<Hit> got = bvh.closest_hit(ray, tree_counters, tree);
        REQUIRE(got.has_value() == expected.has_value());
        if (expected) {
            ++hits;
            CHECK(got->t == expected->t);
            CHECK(got->object == expected->object);
        }
        const float distance = glm::length(target - origin);
        const bool loop_blocked = occluded(ray, distance, scene, loop_counters);
        CHECK(bvh.occluded(ray, distance, tree_counters, tree) == loop_blocked);
        blocked += loop_blocked;
        // The tree tests fewer objects than the loop's every one (the scene has 1,300).
        CHECK(tree_counters.intersection_tests < loop_counters.intersection_tests);
    }
    CHECK(hits > 5000);
    CHECK(blocked > 2000);
}

TEST_CASE("scene bvh: the chapter's picture through the tree is chapter 06's, byte for byte")
{
    const Scene scene = small_scene();
    Camera camera;
    camera.width = 160;
    camera.height = 120;
    const DirectionTable table(camera);
    Image loop(camera.width, camera.height), tree_image(camera.width, camera.height);
    Counters loop_counters, tree_counters;
    render_shadowed(scene, camera, table, loop, loop_counters);
    const SceneBvh bvh(scene);
    TreeCounters tree;
    render_with_bvh(scene, bvh, camera, table, tree_image, tree_counters, tree);
    CHECK(std::memcmp(loop.pixel(0, 0), tree_image.pixel(0, 0), 160u * 120u * 3u) == 0);
    CHECK(tree_counters.primary_rays == loop_counters.primary_rays);
    CHECK(tree_counters.shadow_rays == loop_counters.shadow_rays);
    CHECK(tree_counters.intersection_tests * 10 < loop_counters.intersection_tests);
    CHECK(tree.nodes_visited > 0);
}

TEST_CASE("the leak picture: Moeller-Trumbore lets rays through the edges, the watertight test none")
{
    Camera camera;
    camera.width = 320;
    camera.height = 240;
    Image image(camera.width, camera.height);
    const LeakPicture picture = draw_leak_picture(camera, image);
    MESSAGE("leak picture: ", picture.rays, " rays; Moeller-Trumbore ", picture.leaks[0], " leaks, ",
            picture.double_hits[0], " double hits; watertight ", picture.leaks[1], " leaks, ",
            picture.double_hits[1], " double hits");
    CHECK(picture.rays > 1000);
    CHECK(picture.leaks[1] == 0);
    CHECK(picture.double_hits[1] == 0);
    CHECK(picture.leaks[0] > 0);
}

TEST_CASE("the boxes picture: one box where a ray misses the root box, more where it meets the objects")
{
    CHECK(box_step(1) == 0);
    CHECK(box_step(2) == 1);
    CHECK(box_step(8) == 1);
    CHECK(box_step(9) == 2);
    CHECK(box_step(32) == 3);
    CHECK(box_step(33) == 4);
    const Scene scene = small_scene();
    const SceneBvh bvh(scene);
    Camera camera;
    camera.width = 160;
    camera.height = 120;
    const DirectionTable table(camera);
    Image image(camera.width, camera.height);
    const BoxesPicture picture = draw_boxes_picture(bvh, camera, table, image);
    CHECK(picture.rays == 160u * 120u);
    // The ray of the bottom row's middle pixel passes below every object: the root box alone.
    Counters counters;
    TreeCounters tree;
    bvh.closest_hit(Ray{camera.eye, table.at(80, 119)}, counters, tree);
    CHECK(tree.nodes_visited == 1);
    Image one(1, 1);
    one.set(0, 0, heat_colour(0));
    CHECK(std::memcmp(image.pixel(80, 119), one.pixel(0, 0), 3) == 0);
    // Some rays go down the tree: more boxes than the root, and the mean over one.
    CHECK(picture.most > 8);
    CHECK(picture.boxes > picture.rays);
    CHECK(picture.boxes < picture.rays * static_cast<std::uint64_t>(bvh.tree().nodes.size()));
}
