// The triangle (common/shapes/triangle.hpp) and the generated meshes (mesh_shapes.hpp): the
// two intersection tests against the binary128 reference (tests/unit/support/
// triangle_reference.hpp). The lesson in numbers: rays aimed at the shared edges and corners of
// closed meshes slip through Moeller-Trumbore's cracks and never through the watertight test's;
// and on ordinary rays both find t within a few ulps. Seeded (common/maths/random.hpp), so the
// counts are the same on every run.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "chapters/12_triangles/leak_lab.hpp"
#include "common/maths/random.hpp"
#include "common/shapes/mesh_shapes.hpp"
#include "common/shapes/triangle.hpp"
#include "tests/unit/support/triangle_reference.hpp"

using namespace raystep;
using raystep::reference::reference_intersect;
using raystep::reference::TriangleReference;

namespace {

constexpr int kMethods = 2;
const std::string kMethodNames[kMethods] = {"Moeller-Trumbore", "watertight"};

std::optional<TriangleHit> hit_by(int method, const Triangle& tri, const vec3& o, const vec3& d,
                                  float tmin = 0.0f)
{
    return hit_by(kTriangleMethods[static_cast<std::size_t>(method)], tri, o, d, tmin);
}

vec3 random_in_ball(Random& random, double radius) { return vec3(random.in_ball(radius)); }

// ---- Rays aimed at shared edges and corners of a closed mesh: chapter 12's leak lab.

std::string describe(const LeakTally& t)
{
    return std::to_string(t.leaks) + " leaks, " + std::to_string(t.double_hits) + " double hits in " +
           std::to_string(t.rays) + " rays";
}

// ---- Random rays and their t error.

struct ErrorStats {
    std::vector<double> ulps;
    int hits = 0, both_hit = 0, wrong_side = 0;  // wrong_side: disagrees with the reference ...
    int wrong_far_from_edge = 0;                 // ... where the hit is not within tolerance of an edge
    double worst_wrong_distance = 0;             // the largest distance of a wrong answer, over the tolerance

    double quantile(double q)
    {
        if (ulps.empty()) return 0;
        std::sort(ulps.begin(), ulps.end());
        return ulps[static_cast<std::size_t>(q * static_cast<double>(ulps.size() - 1))];
    }
};

// The distance from the reference's crossing point to the nearest of the triangle's edge lines:
// a barycentric weight times the height over that weight's opposite edge (2 area / edge length).
double distance_to_edges(const Triangle& tri, const TriangleReference& ref)
{
    const double twice_area = glm::length(doubled_area_vector(tri));
    const double la = glm::length(dvec3(tri.c) - dvec3(tri.b));
    const double lb = glm::length(dvec3(tri.a) - dvec3(tri.c));
    const double lc = glm::length(dvec3(tri.b) - dvec3(tri.a));
    const double da = std::abs(static_cast<double>(ref.wa)) * twice_area / la;
    const double db = std::abs(static_cast<double>(ref.wb)) * twice_area / lb;
    const double dc = std::abs(static_cast<double>(ref.wc)) * twice_area / lc;
    return std::min({da, db, dc});
}

// The size of the numbers both tests compute with: the corners' distances from the origin.
double scene_size(const Triangle& tri, const vec3& o)
{
    const dvec3 od(o);
    return std::max({glm::length(dvec3(tri.a) - od), glm::length(dvec3(tri.b) - od),
                     glm::length(dvec3(tri.c) - od)});
}

// One ray, both methods, against the reference. A method may disagree with the reference on
// inside/outside only for a ray within `edge_tolerance` of an edge: its answer is then the
// right one for a ray moved by a few roundings of the scene's coordinates.
void judge(ErrorStats stats[kMethods], const Triangle& tri, const vec3& o, const vec3& d,
           double edge_tolerance)
{
    const TriangleReference ref = reference_intersect(tri, o, d);
    const double distance = ref.meets_plane ? distance_to_edges(tri, ref) : 0.0;
    for (int m = 0; m < kMethods; ++m) {
        const std::optional<TriangleHit> h = hit_by(m, tri, o, d);
        stats[m].hits += h.has_value();
        if (h.has_value() != ref.hit()) {
            ++stats[m].wrong_side;
            stats[m].wrong_far_from_edge += distance > edge_tolerance;
            stats[m].worst_wrong_distance = std::max(stats[m].worst_wrong_distance, distance / edge_tolerance);
        }
        if (h && ref.hit()) {
            ++stats[m].both_hit;
            stats[m].ulps.push_back(reference::ulps(h->t, ref.t));
        }
    }
}

std::string describe(ErrorStats& s)
{
    char line[256];
    std::snprintf(line, sizeof line,
                  "t error in ulps: median %.2f, 99%% %.2f, max %.2f over %d hits; %d wrong side "
                  "(%d beyond the edge tolerance; the farthest at %.3g times it)",
                  s.quantile(0.5), s.quantile(0.99), s.quantile(1.0), s.both_hit, s.wrong_side,
                  s.wrong_far_from_edge, s.worst_wrong_distance);
    return line;
}

// A random triangle of size about `size` around `centre`, no thinner than 1 : 20, and a ray
// from 1 to 10 sizes away aimed at a point drawn from a region a quarter bigger than the
// triangle (so some rays miss, some pass near the edges), at least `min_angle` radians off the
// triangle's plane.
struct RandomRay {
    Triangle tri;
    vec3 origin, direction;
};

RandomRay random_ray(Random& random, const dvec3& centre, double size, double min_angle)
{
    while (true) {
        Triangle tri{vec3(centre + dvec3(random_in_ball(random, size))),
                     vec3(centre + dvec3(random_in_ball(random, size))),
                     vec3(centre + dvec3(random_in_ball(random, size)))};
        const dvec3 n2 = doubled_area_vector(tri);
        const double longest = std::max({glm::length(dvec3(tri.b - tri.a)), glm::length(dvec3(tri.c - tri.b)),
                                         glm::length(dvec3(tri.a - tri.c))});
        if (glm::length(n2) < longest * longest / 20.0) continue;  // too thin for this test
        const double u = random.uniform(-0.25, 1.25);
        const double v = random.uniform(-0.25, 1.25 - u);
        const dvec3 aim = dvec3(tri.a) + u * (dvec3(tri.b) - dvec3(tri.a)) + v * (dvec3(tri.c) - dvec3(tri.a));
        const dvec3 from = random.unit_vector();
        const double sine = std::abs(glm::dot(from, glm::normalize(n2)));
        if (sine < std::sin(min_angle)) continue;
        const vec3 origin = vec3(aim + size * random.uniform(1.0, 10.0) * from);
        const double length = std::exp2(random.uniform(-4, 4));
        const vec3 direction = vec3(length * glm::normalize(aim - dvec3(origin)));
        return {tri, origin, direction};
    }
}

// The tolerance for inside/outside: 16 roundings of the scene's size.
constexpr double kEdgeRoundings = 16.0 * 0x1p-24;

void random_rays(ErrorStats stats[kMethods], std::uint64_t seed, int n, const dvec3& centre, double size)
{
    Random random(seed);
    for (int i = 0; i < n; ++i) {
        const RandomRay r = random_ray(random, centre, size, 0.2);
        judge(stats, r.tri, r.origin, r.direction, kEdgeRoundings * scene_size(r.tri, r.origin));
    }
}

// The bounds for ordinary rays (1 : 20 at worst, 11 degrees or more off the plane), about twice
// the worst measured over 100000 rays at five scales (Moeller-Trumbore 32 ulps, watertight 5;
// medians under 1). Moeller-Trumbore's t is a ratio of two triple products, each rounded in
// the corners' offsets from a and its own cross products; the watertight test's t is the
// corners' z averaged with weights that round only in the shear. A bug in either (a wrong
// corner, a lost term) moves t by far more.
constexpr double kMaxUlps[kMethods] = {64.0, 10.0};
constexpr double kMedianUlps = 2.0;

void check_ordinary(ErrorStats stats[kMethods])
{
    for (int m = 0; m < kMethods; ++m) {
        CAPTURE(kMethodNames[m]);
        MESSAGE(kMethodNames[m], ": ", describe(stats[m]));
        CHECK(stats[m].both_hit > 1000);  // the rays do hit, and are compared
        CHECK(stats[m].wrong_far_from_edge == 0);
        CHECK(stats[m].quantile(0.5) <= kMedianUlps);
        CHECK(stats[m].quantile(1.0) <= kMaxUlps[m]);
    }
}

}  // namespace

TEST_CASE("triangle: the textbook cases, both methods")
{
    const Triangle tri{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    CHECK(geometric_normal(tri) == vec3(0, 0, 1));
    for (int m = 0; m < kMethods; ++m) {
        CAPTURE(kMethodNames[m]);
        // Every value is a small binary fraction: the answers are exact.
        const std::optional<TriangleHit> down = hit_by(m, tri, {0.25f, 0.25f, 1}, {0, 0, -1});
        REQUIRE(down);
        CHECK(down->t == 1.0f);
        CHECK(down->barycentric == vec3(0.5f, 0.25f, 0.25f));
        const std::optional<TriangleHit> up = hit_by(m, tri, {0.5f, 0.25f, -2}, {0, 0, 4});
        REQUIRE(up);  // from behind too: both forms accept either side
        CHECK(up->t == 0.5f);
        CHECK(up->barycentric == vec3(0.25f, 0.5f, 0.25f));
        CHECK_FALSE(hit_by(m, tri, {0.75f, 0.75f, 1}, {0, 0, -1}));  // beyond the long edge
        CHECK_FALSE(hit_by(m, tri, {-0.25f, 0.5f, 1}, {0, 0, -1}));  // beside a
        CHECK_FALSE(hit_by(m, tri, {0.25f, 0.25f, 1}, {0, 0, 1}));   // behind the origin
        CHECK_FALSE(hit_by(m, tri, {0.25f, 0.25f, 1}, {0, 0, -1}, 1.0f));  // not beyond tmin
        CHECK_FALSE(hit_by(m, tri, {0.25f, 0.25f, 1}, {1, 0, 0}));   // parallel to the plane
        CHECK_FALSE(hit_by(m, tri, {0.25f, 0.25f, 1}, {0, 0, 0}));   // no direction
    }
}

TEST_CASE("triangle: the reference agrees with the textbook cases")
{
    const Triangle tri{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const TriangleReference r = reference_intersect(tri, {0.25f, 0.25f, 1}, {0, 0, -1});
    CHECK(r.hit());
    CHECK(r.where == reference::Where::inside);
    CHECK(static_cast<double>(r.t) == 1.0);
    CHECK(static_cast<double>(r.wa) == 0.5);
    CHECK(static_cast<double>(r.wb) == 0.25);
    const TriangleReference edge = reference_intersect(tri, {0.5f, 0.5f, 1}, {0, 0, -1});
    CHECK(edge.where == reference::Where::edge);
    CHECK(edge.hit());
    CHECK_FALSE(reference_intersect(tri, {0.75f, 0.75f, 1}, {0, 0, -1}).hit());
    CHECK_FALSE(reference_intersect(tri, {0.25f, 0.25f, 1}, {1, 0, 0}).meets_plane);
    CHECK(reference::ulps(1.0f, 1.0) == 0.0);
    CHECK(reference::ulps(std::nextafter(1.0f, 2.0f), 1.0) == 1.0);
}

TEST_CASE("triangle: validate refuses non-finite corners and zero area, and accepts a thin one")
{
    const float nan = std::nanf("");
    CHECK_THROWS_AS(validate(Triangle{{nan, 0, 0}, {1, 0, 0}, {0, 1, 0}}, "triangle 0"), SceneError);
    CHECK_THROWS_AS(validate(Triangle{{0, 0, 0}, {INFINITY, 0, 0}, {0, 1, 0}}, "triangle 0"), SceneError);
    CHECK_THROWS_AS(validate(Triangle{{1, 2, 3}, {1, 2, 3}, {1, 2, 3}}, "triangle 0"), SceneError);
    CHECK_THROWS_AS(validate(Triangle{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, "triangle 0"), SceneError);
    CHECK_NOTHROW(validate(Triangle{{0, 0, 0}, {1, 0, 0}, {0.5f, 1e-7f, 0}}, "triangle 0"));
    CHECK_NOTHROW(validate(Triangle{{1e6f, 1e6f, 1e6f}, {1e6f + 1, 1e6f, 1e6f}, {1e6f, 1e6f + 0.0625f, 1e6f}}, "triangle 0"));
}

TEST_CASE("triangle meshes: closed, outward, and the expected sizes")
{
    for (int level = 0; level <= 3; ++level) {
        const Mesh m = icosphere(level);
        CAPTURE(level);
        CHECK(m.vertices.size() == 10u * (1u << (2 * level)) + 2u);
        CHECK(m.triangles.size() == 20u * (1u << (2 * level)));
    }
    CHECK(cube().triangles.size() == 12u);
    CHECK(cube().vertices.size() == 8u);
    for (const Mesh& m : {icosphere(0), icosphere(2), cube(), icosphere(1, dvec3(1e6), 100.0)}) {
        // Closed: every edge has exactly two triangles, which run along it in opposite senses
        // (consistently wound): one goes from a to b, the other from b to a.
        int bad = 0;
        for (const MeshEdge& e : edges_of(m)) {
            int forward = 0;
            for (const int i : e.triangles)
                for (int k = 0; k < 3; ++k) {
                    const auto& t = m.triangles[static_cast<std::size_t>(i)];
                    forward += t[k] == e.a && t[(k + 1) % 3] == e.b;
                }
            bad += e.triangles.size() != 2 || forward != 1;
        }
        CHECK(bad == 0);
        // Outward: each normal points away from the centre (the mean of the corners).
        dvec3 centre(0.0);
        for (const vec3& v : m.vertices) centre += dvec3(v);
        centre /= static_cast<double>(m.vertices.size());
        int inward = 0;
        for (const Triangle& t : triangles_of(m)) {
            validate(t, "mesh triangle");
            const dvec3 middle = (dvec3(t.a) + dvec3(t.b) + dvec3(t.c)) / 3.0;
            inward += glm::dot(dvec3(geometric_normal(t)), middle - centre) <= 0.0;
        }
        CHECK(inward == 0);
    }
}

TEST_CASE("triangle: rays at the shared edges and corners of closed meshes hit exactly one triangle by the watertight test")
{
    struct Case {
        std::string name;
        Mesh mesh;
        dvec3 centre;
        double size;
    };
    const dvec3 far(1e6, -1e6, 1e6);
    const std::vector<Case> cases = {
        {"icosphere 0", icosphere(0), dvec3(0.0), 1.0},
        {"icosphere 1", icosphere(1), dvec3(0.0), 1.0},
        {"icosphere 2", icosphere(2), dvec3(0.0), 1.0},
        {"icosphere 3", icosphere(3), dvec3(0.0), 1.0},
        {"cube", cube(), dvec3(0.0), 1.0},
        {"icosphere 2 at 1e6", icosphere(2, far, 100.0), far, 100.0},
        {"cube at 1e6", cube(far, 10.0), far, 10.0},
        {"icosphere 2, r 1e-6", icosphere(2, dvec3(0.0), 1e-6), dvec3(0.0), 1e-6},
    };
    int mt_leaks = 0;
    std::uint64_t seed = 1;
    for (const Case& c : cases) {
        CAPTURE(c.name);
        const MeshLeaks t = tally_leaks(c.mesh, c.centre, c.size, seed++);
        for (int m = 0; m < kMethods; ++m) {
            MESSAGE(c.name, ", ", kMethodNames[m], ": from inside ", describe(t.inside[m]),
                    "; from outside ", describe(t.outside[m]));
        }
        CHECK(t.inside[1].leaks == 0);
        CHECK(t.outside[1].leaks == 0);
        CHECK(t.inside[1].double_hits == 0);  // the tie rule (tie_break)
        CHECK(t.outside[1].double_hits == 0);
        mt_leaks += t.inside[0].leaks + t.outside[0].leaks;
    }
    // The lesson needs a crack to show: if Moeller-Trumbore never leaked here, the comparison
    // would show nothing, and the chapter's claim would need another look.
    CHECK(mt_leaks > 0);
}

// Six triangles around a corner at the origin, in the plane z = 0, every coordinate a small
// whole number, so the sheared corners of a ray along z are exact and a ray over an edge or
// the corner has edge functions of exactly 0: only the tie rule decides which triangle takes it.
std::vector<Triangle> fan_around_origin(bool reversed)
{
    const vec3 ring[6] = {{2, 0, 0}, {1, 2, 0}, {-1, 2, 0}, {-2, 0, 0}, {-1, -2, 0}, {1, -2, 0}};
    std::vector<Triangle> fan;
    for (int i = 0; i < 6; ++i) {
        const vec3 p = ring[i], q = ring[(i + 1) % 6];
        fan.push_back(reversed ? Triangle{vec3(0.0f), q, p} : Triangle{vec3(0.0f), p, q});
    }
    return fan;
}

TEST_CASE("triangle: a ray exactly over a shared edge or corner is taken by exactly one triangle (the tie rule)")
{
    // The corner, a point on each of the six inner edges, and on either side of each.
    std::vector<glm::vec2> points = {{0, 0}};
    const glm::vec2 ring[6] = {{2, 0}, {1, 2}, {-1, 2}, {-2, 0}, {-1, -2}, {1, -2}};
    for (const glm::vec2& r : ring) points.push_back(0.5f * r);
    for (int i = 0; i < 6; ++i) points.push_back(0.25f * (ring[i] + ring[(i + 1) % 6]));
    int tested = 0;
    for (const bool reversed : {false, true})
        for (const float dz : {1.0f, -1.0f})
            for (const glm::vec2& xy : points) {
                const vec3 origin(xy.x, xy.y, -4.0f * dz);
                int claims = 0;
                for (const Triangle& tri : fan_around_origin(reversed))
                    claims += intersect_watertight(tri, origin, vec3(0.0f, 0.0f, dz)).has_value();
                CAPTURE(reversed);
                CAPTURE(dz);
                CAPTURE(xy.x);
                CAPTURE(xy.y);
                CHECK(claims == 1);
                ++tested;
            }
    CHECK(tested == 4 * 13);
    // And the tie rule's own signs: swapping an edge's ends gives the opposite sign.
    const ShearedCorner p{1.0f, 2.0f, 0.0f}, q{-1.0f, 2.0f, 0.0f}, r{3.0f, 5.0f, 0.0f};
    CHECK(tie_break(p, q) == -tie_break(q, p));
    CHECK(tie_break(p, r) == -tie_break(r, p));
    CHECK(tie_break(p, p) == 0.0f);
}

TEST_CASE("triangle: t within a few ulps of the reference on random rays, at every scale")
{
    const struct {
        std::string name;
        dvec3 centre;
        double size;
    } scales[] = {{"size 1", dvec3(0.0), 1.0},
                  {"size 1e6", dvec3(0.0), 1e6},
                  {"size 1e-6", dvec3(0.0), 1e-6},
                  {"size 1 at 1e6", dvec3(1e6, 2e6, -1e6), 1.0},
                  {"size 1e-6 at 1", dvec3(1.0, 0.5, -0.75), 1e-6}};
    std::uint64_t seed = 100;
    for (const auto& s : scales) {
        CAPTURE(s.name);
        MESSAGE("random rays, ", s.name, ":");
        ErrorStats stats[kMethods];
        random_rays(stats, seed++, 20000, s.centre, s.size);
        check_ordinary(stats);
    }
}

namespace {

// A triangle given in its own plane (z = 0), turned by a random rotation and moved to `centre`,
// in double, and rounded to float once per corner.
Triangle placed_triangle(Random& random, const dvec3& centre, const dvec3& a, const dvec3& b, const dvec3& c)
{
    const dvec3 x = random.unit_vector();
    const dvec3 y = glm::normalize(glm::cross(x, random.unit_vector()));
    const dvec3 z = glm::cross(x, y);
    auto place = [&](const dvec3& p) { return vec3(centre + p.x * x + p.y * y + p.z * z); };
    return {place(a), place(b), place(c)};
}

// A ray at `angle` radians off the triangle's plane (from either side), from 1 to 3 sizes away,
// aimed at a point drawn from a region a quarter bigger than the triangle.
RandomRay ray_at_angle(Random& random, const Triangle& tri, double angle, double size)
{
    const dvec3 n = dvec3(geometric_normal(tri));
    const double u = random.uniform(-0.25, 1.25);
    const double v = random.uniform(-0.25, 1.25 - u);
    const dvec3 aim = dvec3(tri.a) + u * (dvec3(tri.b) - dvec3(tri.a)) + v * (dvec3(tri.c) - dvec3(tri.a));
    const dvec3 along = glm::normalize(glm::cross(n, random.unit_vector()));  // in the plane
    const double side = random.uniform() < 0.5 ? -1.0 : 1.0;
    const dvec3 from = std::cos(angle) * along + side * std::sin(angle) * n;
    const vec3 origin = vec3(aim + size * random.uniform(1.0, 3.0) * from);
    return {tri, origin, vec3(glm::normalize(aim - dvec3(origin)))};
}

}  // namespace

TEST_CASE("triangle: slivers and needles, 1 : 100 to 1 : 1e6")
{
    // A thin triangle's plane is ill-determined by its corners: nudge a corner off the plane by
    // one rounding and the plane tilts by that over the triangle's height. Both forms round the
    // corners' offsets from the origin, so t's error grows with the thinness
    //   kappa = (longest edge)^2 / (2 area)   (1 / h for these: base 1, height h),
    // and is bounded by a constant times kappa: about twice the worst measured (Moeller-Trumbore
    // 2.4 kappa, watertight 0.19 kappa). Inside/outside is where the two forms part: the
    // watertight test's decision is the signs of 2D edge functions of the rounded corners, so
    // it is right up to a few roundings of the corners whatever the shape; Moeller-Trumbore's
    // u and v are divided by det, itself a small difference for a thin triangle, so its
    // decision is right only up to kappa times that.
    constexpr double kThinUlps[kMethods] = {5.0, 0.5};
    Random random(7);
    for (double h : {1e-2, 1e-4, 1e-6}) {
        for (bool needle : {false, true}) {
            const std::string name = std::string(needle ? "needle" : "sliver") + " 1 : " + describe(1.0 / h);
            CAPTURE(name);
            const double kappa = 1.0 / h;
            ErrorStats stats[kMethods];
            for (int i = 0; i < 20000; ++i) {
                const Triangle tri = placed_triangle(random, dvec3(0.3, -0.2, 0.1), dvec3(0, 0, 0), dvec3(1, 0, 0),
                                                     needle ? dvec3(1, h, 0) : dvec3(0.5, h, 0));
                const RandomRay r = ray_at_angle(random, tri, random.uniform(0.5, 1.5), 1.0);
                judge(stats, r.tri, r.origin, r.direction, kEdgeRoundings * scene_size(r.tri, r.origin));
            }
            for (int m = 0; m < kMethods; ++m) {
                CAPTURE(kMethodNames[m]);
                MESSAGE(name, ", ", kMethodNames[m], ": ", describe(stats[m]));
                CHECK(stats[m].both_hit > 1000);
                CHECK(stats[m].quantile(1.0) <= kThinUlps[m] * kappa);
            }
            CHECK(stats[1].worst_wrong_distance <= 1.0);
            CHECK(stats[0].worst_wrong_distance <= kappa);
        }
    }
}

TEST_CASE("triangle: rays nearly in the triangle's plane")
{
    // t's sensitivity to a rounding of the corners grows as 1 / sin(angle): a ray nearly in the
    // plane meets it far from where a nudged plane would be met. So the error in ulps times
    // sin(angle) is what stays bounded, and the inside/outside tolerance grows the same way.
    // The bounds are about twice the worst measured (Moeller-Trumbore 4.7, watertight 0.85).
    constexpr double kGrazingUlps[kMethods] = {10.0, 2.0};
    Random random(11);
    for (double angle : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5}) {
        CAPTURE(angle);
        ErrorStats stats[kMethods];
        double worst_scaled[kMethods] = {0, 0};
        int non_finite = 0;
        for (int i = 0; i < 20000; ++i) {
            const Triangle tri = placed_triangle(random, dvec3(-0.4, 0.2, 0.7), dvec3(0, 0, 0), dvec3(1, 0, 0),
                                                 dvec3(random.uniform(0, 1), random.uniform(0.3, 1), 0));
            const RandomRay r = ray_at_angle(random, tri, angle, 1.0);
            const double tolerance = kEdgeRoundings * scene_size(r.tri, r.origin) / std::sin(angle);
            judge(stats, r.tri, r.origin, r.direction, tolerance);
            for (int m = 0; m < kMethods; ++m) {
                const std::optional<TriangleHit> h = hit_by(m, r.tri, r.origin, r.direction);
                if (h) non_finite += !all_finite(h->t, h->barycentric);
            }
        }
        for (int m = 0; m < kMethods; ++m) {
            for (double u : stats[m].ulps) worst_scaled[m] = std::max(worst_scaled[m], u * std::sin(angle));
            CAPTURE(kMethodNames[m]);
            MESSAGE("angle ", angle, ", ", kMethodNames[m], ": ", describe(stats[m]),
                    "; worst ulps x sin(angle) ", worst_scaled[m]);
            CHECK(stats[m].both_hit > 1000);
            CHECK(stats[m].wrong_far_from_edge == 0);
            CHECK(worst_scaled[m] <= kGrazingUlps[m]);
        }
        CHECK(non_finite == 0);
    }
}

TEST_CASE("triangle: a zero-area triangle is refused by validate and never hit")
{
    const vec3 p(0.1f, 0.2f, 0.3f);
    const vec3 far(1e6f, -1e6f, 1e6f);
    const std::vector<Triangle> degenerate = {
        {p, p, p},                                   // one point
        {p, p, vec3(1, 2, 3)},                       // two corners the same
        {vec3(0), vec3(1, 1, 1), vec3(2, 2, 2)},     // on one line, c beyond b
        {vec3(0), vec3(2, 2, 2), vec3(1, 1, 1)},     // on one line, c between
        {p, 2.0f * p, 4.0f * p},                     // on a line through 0, in binary fractions
        {far, far + vec3(1, 2, 3), far + vec3(2, 4, 6)},  // on one line, far from the origin
    };
    Random random(13);
    int hits[kMethods] = {0, 0};
    for (const Triangle& tri : degenerate) {
        CAPTURE(describe(tri.a));
        CHECK_THROWS_AS(validate(tri, "triangle 0"), SceneError);
        const dvec3 a(tri.a), span = dvec3(tri.c) - dvec3(tri.a), other = dvec3(tri.b) - dvec3(tri.a);
        for (int i = 0; i < 20000; ++i) {
            // Aimed at a point of the segment (the one the corners span), from anywhere around,
            // some from along its line.
            const double s = random.uniform(-0.1, 1.1);
            const dvec3 aim = a + s * (glm::length(span) >= glm::length(other) ? span : other);
            const dvec3 from = i % 10 == 0 && glm::length(span) > 0 ? glm::normalize(span) : random.unit_vector();
            const vec3 origin = vec3(aim + random.uniform(0.5, 5.0) * from);
            const vec3 direction = vec3(aim) - origin;
            for (int m = 0; m < kMethods; ++m) hits[m] += hit_by(m, tri, origin, direction).has_value();
        }
    }
    for (int m = 0; m < kMethods; ++m) {
        CAPTURE(kMethodNames[m]);
        CHECK(hits[m] == 0);
    }
}

TEST_CASE("triangle: far below float's range, a hit is finite or not reported")
{
    // Corners 1e-30 apart: the cross products are below float's smallest number (1e-45 at
    // best) and come out 0 or subnormal. Nothing may come out NaN.
    Random random(17);
    int bad[kMethods] = {0, 0}, found[kMethods] = {0, 0};
    for (int i = 0; i < 20000; ++i) {
        const RandomRay r = random_ray(random, dvec3(0.0), 1e-30, 0.2);
        for (int m = 0; m < kMethods; ++m) {
            const std::optional<TriangleHit> h = hit_by(m, r.tri, r.origin, r.direction);
            found[m] += h.has_value();
            if (h) bad[m] += !all_finite(h->t, h->barycentric) || !(h->t > 0.0f);
        }
    }
    for (int m = 0; m < kMethods; ++m) {
        MESSAGE(kMethodNames[m], " at size 1e-30: ", found[m], " hits of 20000 rays");
        CHECK(bad[m] == 0);
    }
}

namespace {

// The time per test of `test` over the rays, in nanoseconds: the best of five passes, the one
// least disturbed by whatever else the machine runs. `sum` keeps the compiler from dropping
// the work.
template <typename Test>
double nanoseconds_per_test(const std::vector<RandomRay>& rays, int passes_of_rays, Test test)
{
    double best = 1e300;
    volatile float sink = 0.0f;
    for (int trial = 0; trial < 5; ++trial) {
        float sum = 0.0f;
        const auto start = std::chrono::steady_clock::now();
        for (int p = 0; p < passes_of_rays; ++p)
            for (const RandomRay& r : rays) sum += test(r);
        const auto stop = std::chrono::steady_clock::now();
        sink = sink + sum;
        const double ns = std::chrono::duration<double, std::nano>(stop - start).count();
        best = std::min(best, ns / (static_cast<double>(passes_of_rays) * static_cast<double>(rays.size())));
    }
    return best;
}

}  // namespace

TEST_CASE("triangle: timing lab, the time of a test against its error (reported, not asserted)")
{
    // Timings depend on the machine and on what else it runs: they are printed, never checked.
    // Each form's error on the same rays is the ordinary-ray statistics above.
    Random random(19);
    std::vector<RandomRay> rays;
    for (int i = 0; i < 4096; ++i) rays.push_back(random_ray(random, dvec3(0.0), 1.0, 0.2));
    ErrorStats stats[kMethods];
    for (const RandomRay& r : rays) judge(stats, r.tri, r.origin, r.direction, kEdgeRoundings * scene_size(r.tri, r.origin));

    const double mt = nanoseconds_per_test(rays, 50, [](const RandomRay& r) {
        const auto h = intersect_moller_trumbore<float>(r.tri, r.origin, r.direction);
        return h ? h->t : 0.0f;
    });
    const double mt_double = nanoseconds_per_test(rays, 50, [](const RandomRay& r) {
        const auto h = intersect_moller_trumbore<double>(r.tri, dvec3(r.origin), dvec3(r.direction));
        return h ? static_cast<float>(h->t) : 0.0f;
    });
    const double wt = nanoseconds_per_test(rays, 50, [](const RandomRay& r) {
        const auto h = intersect_watertight(r.tri, r.origin, r.direction);
        return h ? h->t : 0.0f;
    });
    // In a mesh the per-ray part (axes and shear) is made once and shared by every triangle.
    std::vector<WatertightRay> prepared;
    for (const RandomRay& r : rays) prepared.push_back(make_watertight_ray(r.origin, r.direction));
    std::size_t next = 0;
    const double wt_shared = nanoseconds_per_test(rays, 50, [&](const RandomRay& r) {
        const auto h = intersect_watertight(r.tri, prepared[next]);
        next = next + 1 == prepared.size() ? 0 : next + 1;
        return h ? h->t : 0.0f;
    });
    const double quad = nanoseconds_per_test(rays, 2, [](const RandomRay& r) {
        return static_cast<float>(reference_intersect(r.tri, r.origin, r.direction).t);
    });
    char table[1024];
    std::snprintf(table, sizeof table,
                  "ns per test (best of 5) and t error in ulps on %zu ordinary rays:\n"
                  "  Moeller-Trumbore, float    %6.1f ns   median %.2f, max %.2f ulps\n"
                  "  Moeller-Trumbore, double   %6.1f ns\n"
                  "  watertight, float          %6.1f ns   median %.2f, max %.2f ulps\n"
                  "  watertight, shared per ray %6.1f ns\n"
                  "  binary128 reference        %6.1f ns   (the answer)",
                  rays.size(), mt, stats[0].quantile(0.5), stats[0].quantile(1.0), mt_double, wt,
                  stats[1].quantile(0.5), stats[1].quantile(1.0), wt_shared, quad);
    MESSAGE(table);
    CHECK(stats[0].both_hit > 100);  // the rays hit, so the table compares something
}
