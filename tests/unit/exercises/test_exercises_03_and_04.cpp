// The exercises of pages 03 and 04: each worked out with the chapters' own code, and the
// answer the page states checked against it.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/scene/scene.hpp"
#include "chapters/04_planes/ground_scene.hpp"
#include "common/shapes/plane.hpp"
#include "common/shapes/sphere.hpp"
#include "chapters/03_algebraic_vs_geometric/variants.hpp"
#include "tests/unit/exercises/exercise_page.hpp"

using namespace raystep;
using namespace raystep::exercises;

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
