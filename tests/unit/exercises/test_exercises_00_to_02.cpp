// The exercises of pages 00 to 02: each worked out with the chapters' own code, and the
// answer the page states checked against it.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "chapters/02_closest_hit/closest_hit.hpp"
#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/scene/scene.hpp"
#include "chapters/04_planes/ground_scene.hpp"
#include "common/shapes/plane.hpp"
#include "common/shapes/sphere.hpp"
#include "tests/unit/exercises/exercise_page.hpp"

using namespace raystep;
using namespace raystep::exercises;

namespace {

double degrees(double radians) { return radians * 180.0 / 3.14159265358979323846; }

// The full angle between the rays of the top and the bottom row of the middle column.
double vertical_fov(const Camera& camera)
{
    const vec3 top = camera.direction(camera.width / 2, 0);
    return 2.0 * degrees(std::acos(double(top.z)));
}

}  // namespace

TEST_CASE("exercise 00.1: one frame of chapter 02 makes 1,843,200 ray-sphere tests")
{
    const Scene scene = chapter02_scene();
    const Camera camera;
    const DirectionTable table(camera);
    Image image(camera.width, camera.height);
    Counters counters;
    render(scene, camera, table, image, counters);
    CHECK(counters.intersection_tests == 1843200);
    CHECK(states("docs/00-introduction.md", 1, with_commas(counters.intersection_tests)));
}

TEST_CASE("exercise 00.2: at 1280x480 the view is 102.9 degrees across and 50.4 up and down")
{
    const Camera camera{1280, 480};
    CHECK(camera.focal() == 510.0f);
    const double across = 2.0 * degrees(std::atan(640.0 / camera.focal()));
    CHECK(fixed(across, 1) == "102.9");
    CHECK(fixed(vertical_fov(camera), 1) == "50.4");
    CHECK(states("docs/00-introduction.md", 2, "102.9°"));
    CHECK(states("docs/00-introduction.md", 2, "50.4°"));
}

TEST_CASE("exercise 00.3: (0, 0.6, 0.8) reflected by the ground's normal (0, -1, 0) is (0, -0.6, 0.8)")
{
    const vec3 r = glm::reflect(vec3(0.0f, 0.6f, 0.8f), vec3(0.0f, -1.0f, 0.0f));
    CHECK(r.x == 0.0f);
    CHECK(r.y == doctest::Approx(-0.6f));
    CHECK(r.z == doctest::Approx(0.8f));
    CHECK(glm::length(r) == doctest::Approx(1.0f));
    CHECK(states("docs/00-introduction.md", 3, "`(0, −0.6, 0.8)`"));
}

TEST_CASE("exercise 01.1: at 320x480 the view is 124.0 degrees up and down, green 15 to 240")
{
    const Camera camera{320, 480};
    CHECK(camera.focal() == 127.5f);
    CHECK(fixed(vertical_fov(camera), 1) == "124.0");
    const auto green = [&](int y) { return to_byte(0.5f * camera.direction(160, y).y + 0.5f); };
    CHECK(green(0) == 15);
    CHECK(green(479) == 240);
    CHECK(states("docs/01-direction-table.md", 1, "124.0°"));
    CHECK(states("docs/01-direction-table.md", 1, "from 15 in the top row to 240"));
}

TEST_CASE("exercise 01.2: pixel (320, 0) of the direction table is RGB (128, 40, 220)")
{
    const vec3 d = Camera{}.direction(320, 0);
    const vec3 c = 0.5f * d + vec3(0.5f);  // chapter 01's direction_colour
    CHECK(to_byte(c.r) == 128);
    CHECK(to_byte(c.g) == 40);
    CHECK(to_byte(c.b) == 220);
    CHECK(states("docs/01-direction-table.md", 2, "RGB (128, 40, 220)"));
}

TEST_CASE("exercise 01.3: entry 0 has the smallest z, 0.5376, the opposite corner 0.5389")
{
    const Camera camera;
    const DirectionTable table(camera);
    std::size_t lowest = 0;
    for (std::size_t i = 0; i < table.size(); ++i)
        if (table[i].z < table[lowest].z) lowest = i;
    CHECK(lowest == 0);
    CHECK(fixed(table.at(0, 0).z, 4) == "0.5376");
    CHECK(fixed(table.at(639, 479).z, 4) == "0.5389");
    CHECK(states("docs/01-direction-table.md", 3, "0.5376"));
    CHECK(states("docs/01-direction-table.md", 3, "0.5389"));
}

namespace {

const vec3 kWhite{1.0f, 1.0f, 1.0f};

// Chapter 02's frame, and how many pixels each sphere of the scene shows.
std::vector<int> pixels_per_sphere(const Scene& scene, const Camera& camera, float start = INFINITY)
{
    const DirectionTable table(camera);
    const std::vector<Sphere> spheres = shapes_of<Sphere>(scene);
    std::vector<int> count(spheres.size(), 0);
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            float best = start;
            int shown = -1;
            for (std::size_t i = 0; i < spheres.size(); ++i) {
                const Sphere& s = spheres[i];
                const std::optional<float> t = intersect_geometric(camera.eye, table.at(x, y), s.centre, s.radius);
                if (t && *t < best) {
                    best = *t;
                    shown = static_cast<int>(i);
                }
            }
            if (shown >= 0) ++count[static_cast<std::size_t>(shown)];
        }
    return count;
}

// The seed's test as it stands: it gives up whenever tca < 0, inside or not.
bool seed_hits(const vec3& origin, const vec3& d, const Sphere& s)
{
    const vec3 oc = s.centre - origin;
    const float tca = glm::dot(oc, d);
    if (tca < 0.0f) return false;
    return glm::dot(oc, oc) - tca * tca <= s.radius * s.radius;
}

}  // namespace

TEST_CASE("exercise 02.1: from (0, 0, -850) every pixel is white, and with the seed's shortcut none")
{
    const Scene scene = chapter02_scene();
    const Camera camera{.eye = {0.0f, 0.0f, -850.0f}};
    const DirectionTable table(camera);
    Image image(camera.width, camera.height);
    Counters counters;
    render(scene, camera, table, image, counters);
    CHECK(counters.hits == 307200);
    int white = 0, seed_white = 0;
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            white += p[0] == 255 && p[1] == 255 && p[2] == 255;
            seed_white += seed_hits(camera.eye, table.at(x, y), std::get<Sphere>(scene.objects.back().shape));
        }
    CHECK(scene.objects.back().material.colour == kWhite);
    CHECK(white == 307200);
    CHECK(seed_white == 0);
    CHECK(states("docs/02-closest-hit.md", 1, "`hits` is 307,200"));
}

TEST_CASE("exercise 02.2: starting from 1,000 the violet sphere vanishes and the green loses its rim")
{
    const Scene scene = chapter02_scene();
    const Camera camera;
    const std::vector<int> all = pixels_per_sphere(scene, camera);
    const std::vector<int> near = pixels_per_sphere(scene, camera, 1000.0f);
    const std::size_t violet = 4, green = 3;
    CHECK(all[violet] > 0);
    CHECK(near[violet] == 0);
    CHECK(near[green] < all[green]);
    CHECK(near[green] > all[green] * 9 / 10);  // a thin ring
    for (std::size_t i : {0u, 1u, 2u}) CHECK(near[i] == all[i]);
    const Sphere& v = std::get<Sphere>(scene.objects[violet].shape);
    const Sphere& g = std::get<Sphere>(scene.objects[green].shape);
    const float g_distance = glm::length(g.centre - camera.eye);
    CHECK(with_commas(static_cast<unsigned long long>(glm::length(v.centre - camera.eye) - v.radius)) == "1,136");
    CHECK(with_commas(static_cast<unsigned long long>(std::sqrt(g_distance * g_distance - g.radius * g.radius))) == "1,017");
    CHECK(states("docs/02-closest-hit.md", 2, "1,136 units"));
    CHECK(states("docs/02-closest-hit.md", 2, "between 1,000 and 1,017 units"));
}

TEST_CASE("exercise 02.3: the yellow sphere listed first draws the same image")
{
    const Scene scene = chapter02_scene();
    Scene moved = scene;
    std::rotate(moved.objects.begin(), moved.objects.begin() + 2, moved.objects.begin() + 3);
    REQUIRE(moved.objects[0].material.colour == scene.objects[2].material.colour);
    const Camera camera;
    const DirectionTable table(camera);
    Image a(camera.width, camera.height), b(camera.width, camera.height);
    Counters counters;
    render(scene, camera, table, a, counters);
    render(moved, camera, table, b, counters);
    CHECK(a.bytes() == b.bytes());
    CHECK(states("docs/02-closest-hit.md", 3, "byte for byte"));
}
