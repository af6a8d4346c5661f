// Chapter 12's picture in packets (packet_render.hpp) against the one drawn a ray at a time
// through the scene's tree (render.hpp): the same rays and the same bytes, for 1 and 2 threads,
// smooth-shaded, and from a camera that has moved and turned.
#include <doctest/doctest.h>

#include "chapters/12_triangles/packet_render.hpp"
#include "chapters/12_triangles/render.hpp"
#include "chapters/12_triangles/triangle_scene.hpp"
#include "common/image/compare.hpp"
#include "common/shapes/mesh_shapes.hpp"

using namespace raystep;

namespace {

// A model with corner normals, so the smooth shading and the lifted shadow rays are drawn too:
// an icosphere of level 3 with its corners' directions from the centre as their normals.
Mesh smooth_icosphere()
{
    Mesh m = icosphere(3);
    m.normals = m.vertices;
    m.normal_indices = m.triangles;
    return m;
}

struct OneRay {
    Image image;
    Counters counters;
};

OneRay one_ray_at_a_time(const Scene& scene, const Camera& camera, const CornerNormals* normals)
{
    OneRay r{Image(camera.width, camera.height), {}};
    const SceneBvh bvh(scene);
    TreeCounters tree;
    render_with_bvh(scene, bvh, camera, DirectionTable(camera), r.image, r.counters, tree, normals);
    return r;
}

// The same bytes. The one rule the two do not share, which of two triangles hit at exactly the
// same t wins, could change a pixel whose ray passes exactly through a shared edge; no camera
// ray of these scenes does, and a change that made one would show here.
void check_same(const Image& packets, const Image& one_ray)
{
    const PixelDifferences d = compare_pixels(packets, one_ray);
    MESSAGE("packets against one ray at a time: ", d.differing, " pixels differ, by at most ", d.largest, " levels");
    CHECK(d.differing == 0);
}

}  // namespace

TEST_CASE("packet render: chapter 12's picture and rays, smooth-shaded, at 1 and 2 threads")
{
    CornerNormals normals;
    const Scene scene = triangle_scene(smooth_icosphere(), &normals);
    REQUIRE(!normals.corners.empty());
    Camera camera;
    camera.width = 203;  // not a whole number of packets: the last lanes of each row are empty
    camera.height = 101;
    const OneRay expected = one_ray_at_a_time(scene, camera, &normals);
    Image one(camera.width, camera.height), two(camera.width, camera.height);
    Counters c1, c2;
    PacketRenderer(scene, camera, 1, &normals).render(one, c1);
    TreeCounters tree;
    PacketRenderer(scene, camera, 2, &normals).render(two, c2, &tree);
    CHECK(one.bytes() == two.bytes());
    CHECK(c1.primary_rays == expected.counters.primary_rays);
    CHECK(c1.shadow_rays == expected.counters.shadow_rays);
    CHECK(c1.shadow_rays > 10000);
    CHECK(c1.hits == c2.hits);
    CHECK(tree.nodes_visited > 0);
    check_same(one, expected.image);
}

TEST_CASE("packet render: a camera that has moved and turned draws what the scene's tree sees")
{
    const Scene scene = triangle_scene(cube());
    Camera camera = looking_at({300.0f, -250.0f, -500.0f}, {-100.0f, 50.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, std::nullopt);
    camera.width = 96;
    camera.height = 72;
    const OneRay expected = one_ray_at_a_time(scene, camera, nullptr);
    Image image(camera.width, camera.height);
    Counters counters;
    PacketRenderer renderer(scene, Camera{.width = camera.width, .height = camera.height}, 2);
    renderer.set_view(camera.eye, camera.turn);
    renderer.render(image, counters);
    CHECK(counters.primary_rays == expected.counters.primary_rays);
    CHECK(counters.shadow_rays == expected.counters.shadow_rays);
    check_same(image, expected.image);
    CHECK(image.bytes() != Image(camera.width, camera.height).bytes());
}
