// Chapter 07's bench scene (chapters/07_reflections/scenes.hpp): the rays a frame of it traces,
// and where its spheres stand.
#include <doctest/doctest.h>

#include <cmath>

#include "chapters/07_reflections/reflections.hpp"
#include "chapters/07_reflections/scenes.hpp"

using namespace raystep;

TEST_CASE("the bench scene traces about the 830,000 rays it is defined by, and prunes as it should")
{
    const Scene scene = bench_scene();
    const Camera camera;  // the seed's 640x480
    const DirectionTable table(camera);
    Image image(camera.width, camera.height);
    Counters c;
    TraceSettings settings;
    settings.max_depth = kBenchMaxDepth;
    render_frame(scene, camera, table, settings, image, c);
    const std::uint64_t rays = c.primary_rays + c.shadow_rays + c.reflection_rays;
    CHECK(rays > 800000);
    CHECK(rays < 860000);
    CHECK(c.per_depth[0] == 640 * 480);
    CHECK(c.per_depth[5] == 0);
    CHECK(c.shadow_rays < 2 * (c.primary_rays + c.reflection_rays));
}

TEST_CASE("the bench scene: four spheres rest on the ground sphere, one floats")
{
    const Scene scene = bench_scene();
    CHECK_NOTHROW(validate(scene));
    const std::vector<Sphere> spheres = shapes_of<Sphere>(scene);
    REQUIRE(spheres.size() == 6);
    REQUIRE(scene.objects.size() == 6);
    const Sphere& ground = spheres[0];
    CHECK(ground.centre == vec3(0, 5150, 300));
    CHECK(ground.radius == 5000.0f);
    for (std::size_t i = 1; i <= 4; ++i) {
        CAPTURE(i);
        const Sphere& s = spheres[i];
        // The placement: centre r straight above the ground's top at (x, z).
        const double x = s.centre.x, z = s.centre.z;
        const double top = 5150.0 - std::sqrt(5000.0 * 5000.0 - x * x - (z - 300.0) * (z - 300.0));
        CHECK(s.centre.y == static_cast<float>(top - double(s.radius)));
        // Straight above is not quite along the ground's normal: the sphere sinks in a little.
        const double gap = glm::length(dvec3(s.centre) - dvec3(ground.centre)) -
                           double(ground.radius) - double(s.radius);
        CHECK(gap < 0.0);
        CHECK(gap > -1.0);
    }
    CHECK(spheres[1].centre.x == 0.0f);
    CHECK(spheres[1].centre.z == 100.0f);
    CHECK(spheres[1].radius == 150.0f);
    CHECK(spheres[5].centre == vec3(120, -250, 450));
    CHECK(scene.objects[4].material.reflectivity == 0.0f);
    CHECK(scene.objects[1].material.reflectivity == 0.5f);
    for (const Object& o : scene.objects) {
        const Material& m = o.material;
        CHECK(m.ambient == 0.1f);
        CHECK(m.diffuse == 0.9f);
        CHECK(m.specular == 0.6f);
        CHECK(m.shininess == 32.0f);
    }
    REQUIRE(scene.lights.size() == 2);
    CHECK(scene.lights[0].position == vec3(-500, -600, -300));
    CHECK(scene.lights[1].intensity == vec3(0.5f, 0.5f, 0.45f));
    CHECK(scene.background == vec3(0.10f, 0.14f, 0.28f));
    CHECK(kBenchMaxDepth == 4);
}
