// Chapter 12's first measurement: do rays slip through a closed mesh? Rays are aimed at the
// places where two triangles meet (every corner, and points along every edge) from inside and
// from outside, and each of the two tests of common/shapes/triangle.hpp answers, for every
// triangle, whether the ray hits it there. No triangle claiming the ray is a leak: the ray
// passes through the surface unseen (from inside it escapes, from outside it goes on to the far
// side). Two or more claiming it is a double hit: harmless for a closest hit, but whatever
// counts crossings (is a point inside the mesh? which medium is a glass ray in?) counts two.
// The watertight test's tie rule leaves none. The meshes are convex, so no other crossing lies
// near the aimed-at point. Seeded: the same counts each run.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/maths/random.hpp"
#include "common/shapes/mesh.hpp"
#include "common/shapes/triangle.hpp"

namespace raystep {

enum class TriangleMethod { moller_trumbore, watertight };
inline constexpr std::array<TriangleMethod, 2> kTriangleMethods{TriangleMethod::moller_trumbore,
                                                                TriangleMethod::watertight};

inline const char* method_name(TriangleMethod m)
{
    return m == TriangleMethod::moller_trumbore ? "Moeller-Trumbore" : "watertight";
}

inline std::optional<TriangleHit> hit_by(TriangleMethod m, const Triangle& tri, const vec3& o,
                                         const vec3& d, float tmin = 0.0f)
{
    if (m == TriangleMethod::moller_trumbore) return intersect_moller_trumbore<float>(tri, o, d, tmin);
    return intersect_watertight(tri, o, d, tmin);
}

struct LeakTally {
    int rays = 0, leaks = 0, double_hits = 0;
};

// How many triangles claim a hit near t = 1 for the ray from `origin` through `target` (a point
// on the surface, so t = 1 there).
inline int claims_at_target(TriangleMethod m, const std::vector<Triangle>& tris, const vec3& origin,
                            const vec3& target)
{
    const vec3 d = target - origin;
    int n = 0;
    for (const Triangle& tri : tris) {
        const std::optional<TriangleHit> h = hit_by(m, tri, origin, d);
        if (h && std::abs(h->t - 1.0f) < 1e-3f) ++n;
    }
    return n;
}

inline void count_claims(LeakTally& tally, int claims)
{
    ++tally.rays;
    tally.leaks += claims == 0;
    tally.double_hits += claims >= 2;
}

// The targets: every corner, and three points along every edge (its midpoint and two random
// ones), each computed in float, so as close to the edge as float can put them.
inline std::vector<vec3> edge_and_corner_targets(const Mesh& mesh, Random& random)
{
    std::vector<vec3> targets(mesh.vertices);
    for (const MeshEdge& e : edges_of(mesh)) {
        const vec3 p = mesh.vertices[static_cast<std::size_t>(e.a)];
        const vec3 q = mesh.vertices[static_cast<std::size_t>(e.b)];
        const float s1 = random.uniform_float(0.0f, 1.0f);
        const float s2 = random.uniform_float(0.0f, 1.0f);
        for (float s : {0.5f, s1, s2}) targets.push_back(p + s * (q - p));
    }
    return targets;
}

// Each method's tally, from inside and from outside.
struct MeshLeaks {
    LeakTally inside[2], outside[2];  // indexed like kTriangleMethods

    int leaks(TriangleMethod m) const
    {
        const int i = static_cast<int>(m);
        return inside[i].leaks + outside[i].leaks;
    }
    int double_hits(TriangleMethod m) const
    {
        const int i = static_cast<int>(m);
        return inside[i].double_hits + outside[i].double_hits;
    }
    int rays() const { return inside[0].rays + outside[0].rays; }
};

// From inside: an origin near the centre. From outside: an origin beyond the target, away from
// the centre, in a cone of about 17 degrees (so the ray enters there, never grazes).
inline MeshLeaks tally_leaks(const Mesh& mesh, const dvec3& centre, double size, std::uint64_t seed)
{
    Random random(seed);
    const std::vector<Triangle> tris = triangles_of(mesh);
    MeshLeaks tally;
    for (const vec3& target : edge_and_corner_targets(mesh, random)) {
        const vec3 inner = vec3(centre + dvec3(vec3(random.in_ball(0.3 * size))));
        const dvec3 out = glm::normalize(dvec3(target) - centre) + 0.3 * random.in_ball(1.0);
        const vec3 outer = vec3(dvec3(target) + size * random.uniform(0.5, 3.0) * glm::normalize(out));
        for (const TriangleMethod m : kTriangleMethods) {
            const int i = static_cast<int>(m);
            count_claims(tally.inside[i], claims_at_target(m, tris, inner, target));
            count_claims(tally.outside[i], claims_at_target(m, tris, outer, target));
        }
    }
    return tally;
}

// The time of one test: rays from `origin` to every target of the mesh, each tested against
// every triangle, by method m, in nanoseconds per ray-triangle test. The hits are counted so
// that the compiler cannot drop the work.
inline double ns_per_test(TriangleMethod m, const Mesh& mesh, const vec3& origin, std::uint64_t seed,
                          int& hits)
{
    Random random(seed);
    const std::vector<Triangle> tris = triangles_of(mesh);
    const std::vector<vec3> targets = edge_and_corner_targets(mesh, random);
    const auto start = std::chrono::steady_clock::now();
    hits = 0;
    for (const vec3& target : targets) {
        const vec3 d = target - origin;
        for (const Triangle& tri : tris) hits += hit_by(m, tri, origin, d).has_value() ? 1 : 0;
    }
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
    return ns / (double(targets.size()) * double(tris.size()));
}

}  // namespace raystep
