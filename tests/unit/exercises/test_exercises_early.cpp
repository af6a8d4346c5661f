// The exercises of pages 00 to 04: each worked out with the chapters' own code, and the
// answer the page states checked against it.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "chapters/02_closest_hit/closest_hit.hpp"
#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/scene/material.hpp"
#include "chapters/04_planes/ground_scene.hpp"
#include "common/shapes/plane.hpp"
#include "common/shapes/sphere.hpp"
#include "chapters/03_algebraic_vs_geometric/variants.hpp"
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

TEST_CASE("exercise 04.1: a cast for floor gives the squares at -60 and +60 one colour")
{
    const Plane ground = make_plane({0.0f, kGroundY, 0.0f}, {0.0f, -1.0f, 0.0f}, "ground");
    const Checker checker{{0.05f, 0.05f, 0.065f}, 120.0f};
    const vec3 colour(0.48f, 0.46f, 0.42f);
    const auto cast_colour = [&](const vec3& p) {  // the exercise's change: (int) for floor
        vec3 u, v;
        plane_axes(ground.normal, u, v);
        const vec3 local = p - ground.point;
        const int a = static_cast<int>(glm::dot(local, u) / checker.size);
        const int b = static_cast<int>(glm::dot(local, v) / checker.size);
        return (a + b) % 2 != 0 ? checker.other_colour : colour;
    };
    for (const vec3 along : {vec3(1.0f, 0.0f, 0.0f), vec3(0.0f, 0.0f, 1.0f)}) {
        const vec3 left = vec3(0.0f, kGroundY, 0.0f) - 60.0f * along + 10.0f * vec3(along.z, 0.0f, along.x);
        const vec3 right = left + 120.0f * along;
        CHECK(checker_colour(checker, colour, surface_coordinates(ground, left)) != checker_colour(checker, colour, surface_coordinates(ground, right)));
        CHECK(cast_colour(left) == cast_colour(right));
    }
    CHECK(states("docs/04-planes.md", 1, "240 units wide"));
}

TEST_CASE("exercise 04.2: the ground's normal turned over: the same t everywhere, the colours swapped")
{
    const Camera camera;
    const DirectionTable table(camera);
    const Plane up = make_plane({0.0f, kGroundY, 0.0f}, {0.0f, -1.0f, 0.0f}, "ground");
    const Plane down = make_plane({0.0f, kGroundY, 0.0f}, {0.0f, 1.0f, 0.0f}, "ground");
    const Checker checker{{0.05f, 0.05f, 0.065f}, 120.0f};
    const vec3 colour(0.48f, 0.46f, 0.42f);
    int hits = 0, swapped = 0;
    for (int y = 241; y < camera.height; y += 7)
        for (int x = 0; x < camera.width; x += 7) {
            const vec3 d = table.at(x, y);
            const std::optional<float> a = intersect_plane(camera.eye, d, up.point, up.normal);
            const std::optional<float> b = intersect_plane(camera.eye, d, down.point, down.normal);
            REQUIRE(a);
            REQUIRE(b);
            CHECK(*a == *b);
            const vec3 p = camera.eye + *a * d;
            // On a square's edge exactly (far rows land on whole multiples of 120), a and -a
            // are both whole, and both ways number the square alike.
            if (std::floor(p.x / 120.0f) == p.x / 120.0f || std::floor(p.z / 120.0f) == p.z / 120.0f) continue;
            ++hits;
            swapped += checker_colour(checker, colour, surface_coordinates(up, p)) != checker_colour(checker, colour, surface_coordinates(down, p));
        }
    CHECK(hits > 3000);
    CHECK(swapped == hits);
    CHECK(states("docs/04-planes.md", 2, "the same `t`"));
    CHECK(states("docs/04-planes.md", 2, "swap colours"));
}

TEST_CASE("exercise 04.3: row 240 runs parallel to the ground, row 241 meets it 51,000 units away")
{
    const Camera camera;
    const Plane ground = make_plane({0.0f, kGroundY, 0.0f}, {0.0f, -1.0f, 0.0f}, "ground");
    const auto t_at = [&](int row) {
        return intersect_plane(camera.eye, camera.direction(320, row), ground.point, ground.normal);
    };
    CHECK(!t_at(240));
    REQUIRE(t_at(241));
    const double by_hand = 200.0 * std::sqrt(1.0 + 255.0 * 255.0);
    CHECK(*t_at(241) == doctest::Approx(by_hand).epsilon(1e-4));
    CHECK(with_commas(static_cast<unsigned long long>(std::round(by_hand / 100.0) * 100)) == "51,000");
    CHECK(states("docs/04-planes.md", 3, "51,000 units"));
}

TEST_CASE("exercise 03.1: in double the textbook form's wall stands at 10^8: 100000000 for 99999999")
{
    const dvec3 o{0.0, 0.0, -1e8}, d{0.0, 0.0, 1.0}, c{0.0, 0.0, 0.0};
    CHECK(*intersect_algebraic(o, d, c, 1.0) == 100000000.0);
    CHECK(*intersect_half_b(o, d, c, 1.0) == 100000000.0);
    CHECK(*intersect_robust(o, d, c, 1.0) == doctest::Approx(99999999.0).epsilon(1e-15));
    CHECK(states("docs/03-algebraic-vs-geometric.md", 1, "answer 100000000"));
    CHECK(states("docs/03-algebraic-vs-geometric.md", 1, "say 99999999"));
    CHECK(states("docs/03-algebraic-vs-geometric.md", 1, "`printf '0 0 -1e8 0 0 1 0 0 0 1\\n' > wall.cases`"));
}

TEST_CASE("exercise 03.2: line 9 scaled by 1024 gives every float answer times 1024 exactly")
{
    const vec3 d{0.0f, 0.0f, 1.0f}, c{0.0f, 0.0f, 0.0f};
    const vec3 o{0.5f, 0.0f, -4100.0f}, big = 1024.0f * o;
    const auto both = [&](auto method) {
        const std::optional<float> small = method(o, d, c, 1.0f), scaled = method(big, d, c, 1024.0f);
        REQUIRE(small);
        REQUIRE(scaled);
        CHECK(*scaled == 1024.0f * *small);
        return *scaled;
    };
    CHECK(both([](auto... a) { return intersect_algebraic(a...); }) == 4198400.0f);
    CHECK(both([](auto... a) { return intersect_geometric(a...); }) == 4197376.0f);
    CHECK(both([](auto... a) { return intersect_robust(a...); }) == 4197513.0f);
    CHECK(states("docs/03-algebraic-vs-geometric.md", 2, "`512 0 -4198400 0 0 1 0 0 0 1024`"));
    CHECK(states("docs/03-algebraic-vs-geometric.md", 2, "`geometric` 4197376"));
    CHECK(states("docs/03-algebraic-vs-geometric.md", 2, "`robust` 4197513"));
}

TEST_CASE("exercise 03.3: the tiny family's double rows, as the appendix prints them")
{
    std::ifstream in(std::string(RAYSTEP_SOURCE_DIR) + "/docs/03-appendix-lab.md");
    std::map<std::string, std::string> med_ulps;  // method -> the tiny family's double median
    for (std::string line; std::getline(in, line);) {
        std::istringstream row(line);
        std::string family, method, precision, cases, fragile, wrong, median_rel, max_rel, ulps;
        row >> family >> method >> precision >> cases >> fragile >> wrong >> median_rel >> max_rel >> ulps;
        if (family == "tiny" && precision == "double") med_ulps[method] = ulps;
    }
    REQUIRE(med_ulps.size() == 6);
    const auto as_page = [](const std::string& e) {  // 2.28e+05 -> 2.28·10⁵
        const std::string mantissa = e.substr(0, e.find('e'));
        const std::string exponent = e.substr(e.find('e') + 2);
        static const char* const superscript[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
        std::string s = mantissa + "·10";
        for (char ch : std::to_string(std::stoi(exponent))) s += superscript[ch - '0'];
        return s;
    };
    CHECK(states("docs/03-algebraic-vs-geometric.md", 3, as_page(med_ulps["algebraic"])));
    CHECK(states("docs/03-algebraic-vs-geometric.md", 3, as_page(med_ulps["geometric"])));
    CHECK(med_ulps["algebraic"] == med_ulps["half_b"]);
    CHECK(std::stod(med_ulps["robust"]) < 1.0);
}
