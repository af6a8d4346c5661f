// The pieces of glass in packets, each against chapter 09's scalar code bit for bit: Fresnel's
// split for 16 lanes (on random rays and at the stiff places: the critical angle, head on,
// grazing, equal indices), shadow rays through glass, the tree's sums against the recursion,
// the media a crossing leads to, and a queue's last, partial packet.
// Built with chapter 10's own flags (-march=native), so it tests the code 10_fast runs.
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <random>

#include "chapters/09_refraction/refraction.hpp"
#include "chapters/09_refraction/scenes.hpp"
#include "chapters/10_fast/ray_tree.hpp"
#include "chapters/10_fast/shadows_through_glass.hpp"
#include "chapters/10_fast/snell_lanes.hpp"

using namespace raystep;
using namespace raystep::fast;

namespace {

bool same_bits(float a, float b)
{
    return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}

vec3 random_unit(std::mt19937& gen)
{
    std::normal_distribution<float> g;
    return glm::normalize(vec3(g(gen), g(gen), g(gen)));
}

}  // namespace

TEST_CASE(
    "Fresnel's split for 16 lanes has chapter 09's bits, at the critical angle and at the stiff "
    "places too")
{
    std::mt19937 gen(31);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const float indices[][2] = {
        {1.0f, 1.5f}, {1.5f, 1.0f}, {1.5f, 1.5f}, {1.0f, 2.4f}, {1.33f, 1.0f}};
    int compared = 0, total_internal = 0, near_critical = 0, mismatches = 0;
    for (int round = 0; round < 400; ++round) {
        V3 d, n;
        floatv n1, n2;
        vec3 ds[simd::kLanes], ns[simd::kLanes];
        for (int l = 0; l < simd::kLanes; ++l) {
            const auto& pair = indices[(round + l) % 5];
            n1[l] = pair[0], n2[l] = pair[1];
            ns[l] = random_unit(gen);
            // The angle of incidence: anywhere, or within a hair of the critical angle, head on
            // or grazing, so that cos^2(theta_t) lands on both sides of 0.
            float cos_i = unit(gen);
            const int kind = (round / 4) % 4;
            if (kind == 1 && pair[0] > pair[1]) {
                const float critical = std::sqrt(1.0f - (pair[1] / pair[0]) * (pair[1] / pair[0]));
                cos_i = critical * (1.0f + (unit(gen) - 0.5f) * 1e-5f);
                ++near_critical;
            }
            if (kind == 2) cos_i = 1.0f - unit(gen) * 1e-7f;  // head on (the clamp to 1 may act)
            if (kind == 3) cos_i = unit(gen) * 1e-6f;         // grazing
            const vec3 side = glm::normalize(glm::cross(ns[l], random_unit(gen)));
            ds[l] = -cos_i * ns[l] + std::sqrt(std::max(0.0f, 1.0f - cos_i * cos_i)) * side;
            d.x[l] = ds[l].x, d.y[l] = ds[l].y, d.z[l] = ds[l].z;
            n.x[l] = ns[l].x, n.y[l] = ns[l].y, n.z[l] = ns[l].z;
        }
        const SplitLanes lanes = split_lanes(d, n, n1, n2);
        for (int l = 0; l < simd::kLanes; ++l) {
            // Inside object 3 of index n1 (or in air), crossing into object 7 of index n2, or
            // out of object 3 into air.
            const Media media = n1[l] == 1.0f ? Media{} : Media{}.crossed(3, n1[l], true);
            const bool leaving = n2[l] == 1.0f;
            const Split s = split_at(media, leaving ? 3 : 7, glass(leaving ? n1[l] : n2[l]),
                                     !leaving, ds[l], ns[l], FresnelModel::exact);
            REQUIRE(s.indices.n1 == static_cast<float>(n1[l]));  // (a lane is no reference)
            REQUIRE(s.indices.n2 == static_cast<float>(n2[l]));
            ++compared;
            total_internal += !s.transmitted;
            bool same = s.transmitted.has_value() == simd::lane_set(lanes.transmitted, l) &&
                        same_bits(s.reflectance, lanes.reflectance[l]);
            if (s.transmitted)
                same = same && same_bits(s.transmitted->x, lanes.direction.x[l]) &&
                       same_bits(s.transmitted->y, lanes.direction.y[l]) &&
                       same_bits(s.transmitted->z, lanes.direction.z[l]);
            mismatches += !same;
        }
    }
    CHECK(compared == 400 * simd::kLanes);
    CHECK(total_internal > 100);
    CHECK(near_critical > 100);
    CHECK(mismatches == 0);
}

TEST_CASE("shadow rays through glass in lanes keep chapter 09's share of the light, bit for bit")
{
    const Scene scene = glass_gallery_scene();
    const ShadowsThroughGlass shadows(scene);
    std::mt19937 gen(5);
    std::uniform_real_distribution<float> x(-400.0f, 300.0f), z(-450.0f, 0.0f);
    int compared = 0, dimmed = 0, dark = 0, mismatches = 0;
    for (int round = 0; round < 300; ++round) {
        Packet p;
        floatv distance;
        Ray rays[simd::kLanes];
        for (int l = 0; l < simd::kLanes; ++l) {
            // From points on and above the floor toward one of the lights: through the glass
            // spheres, past them, or stopped by an opaque one.
            const vec3 from(x(gen), kGroundY - 0.5f - 30.0f * static_cast<float>(round % 3),
                            z(gen));
            const vec3 to = scene.lights[static_cast<std::size_t>(l % 2)].position;
            const float length = glm::length(to - from);
            rays[l] = {from, (to - from) / length};
            distance[l] = length;
            p.ox[l] = from.x, p.oy[l] = from.y, p.oz[l] = from.z;
            p.dx[l] = rays[l].direction.x, p.dy[l] = rays[l].direction.y,
            p.dz[l] = rays[l].direction.z;
        }
        p.finish<false>();
        Counters c;
        const V3 share = shadows.through(p, simd::all_lanes(), distance, c);
        for (int l = 0; l < simd::kLanes; ++l) {
            Counters scalar;
            const vec3 expected = transmittance(rays[l], distance[l], scene, scalar);
            ++compared;
            dimmed += expected != vec3(1.0f) && expected != vec3(0.0f);
            dark += expected == vec3(0.0f);
            mismatches += !(same_bits(expected.x, share.x[l]) &&
                            same_bits(expected.y, share.y[l]) && same_bits(expected.z, share.z[l]));
        }
    }
    MESSAGE("shadow rays compared " << compared << ", through glass " << dimmed << ", stopped "
                                    << dark);
    CHECK(dimmed > 100);
    CHECK(dark > 100);
    CHECK(mismatches == 0);
}

TEST_CASE(
    "a ray tree adds up as chapter 09's recursion: own light, the two shares, then absorption")
{
    // A glass surface (node 0) whose reflected ray hits a mirror (node 1, its reflection the
    // sky: node 3) and whose transmitted ray crosses absorbing glass to a matte surface (node 2).
    std::vector<RayNode> nodes(4);
    nodes[0].colour = vec3(0.01f, 0.02f, 0.03f);
    nodes[0].child = {1, 2};
    nodes[0].share = {0.08f, 0.87f};
    nodes[1].colour = vec3(0.3f, 0.1f, 0.2f);
    nodes[1].child = {3, -1};
    nodes[1].share = {0.4f, 0.0f};
    nodes[2].colour = vec3(0.5f, 0.6f, 0.7f);
    nodes[2].absorbs = true;
    nodes[2].absorbed = vec3(0.9f, 0.99f, 0.95f);
    nodes[3].colour = vec3(0.2f, 0.3f, 0.9f);
    add_up(nodes);
    vec3 mirror = vec3(0.3f, 0.1f, 0.2f);
    mirror += 0.4f * vec3(0.2f, 0.3f, 0.9f);
    const vec3 matte = vec3(0.5f, 0.6f, 0.7f) * vec3(0.9f, 0.99f, 0.95f);
    vec3 glass_colour = vec3(0.01f, 0.02f, 0.03f);
    glass_colour += 0.08f * mirror;
    glass_colour += 0.87f * matte;
    CHECK(nodes[0].colour == glass_colour);
    CHECK(nodes[2].colour == matte);
}

TEST_CASE(
    "the media arena: each crossing worked out once, and the media it leads to are chapter 09's")
{
    const Scene scene = glass_gallery_scene();
    MediaArena arena;
    arena.reset(scene.objects.size());
    const int shell = static_cast<int>(scene.objects.size()) - 4,
              inner = shell + 1;  // the air inside the shell
    const Material& glass_m = scene.objects[static_cast<std::size_t>(shell)].material;
    const Material& air_m = scene.objects[static_cast<std::size_t>(inner)].material;
    const std::int32_t in_shell = arena.crossed(0, shell, glass_m, true);
    const std::int32_t in_air = arena.crossed(in_shell, inner, air_m, true);
    CHECK(arena.crossed(0, shell, glass_m, true) == in_shell);  // remembered, not added again
    CHECK(arena.media.size() == 3);
    const Media expected =
        Media{}.crossed(shell, glass_m.refractive_index, true).crossed(inner, 1.0f, true);
    CHECK(arena.media[static_cast<std::size_t>(in_air)].count == expected.count);
    CHECK(arena.media[static_cast<std::size_t>(in_air)].index() == expected.index());
    // Leaving the shell's glass from inside its air (a ray that skips the inner surface) drops
    // the glass and keeps the air.
    const std::int32_t out = arena.crossed(in_air, shell, glass_m, false);
    CHECK(arena.media[static_cast<std::size_t>(out)].count == 1);
    CHECK(arena.media[static_cast<std::size_t>(out)].index() == 1.0f);
    CHECK_FALSE(arena.absorbs[static_cast<std::size_t>(out)]);
}

TEST_CASE("rays pushed lane by lane are packed in lane order; a queue's last packet repeats a real ray")
{
    // Lanes 1, 4 and 6 (of those there are) send a ray on, twice: the queue holds them side by side,
    // in lane order, with the nodes 10, 11, ... they were given.
    RayQueue q;
    const maskv m = simd::from_bitmask(0b1010010u & simd::kAllLanes);
    const int sent = std::popcount(simd::movemask(m));
    floatv x, weight;
    intv medium, from;
    for (int l = 0; l < simd::kLanes; ++l)
        x[l] = static_cast<float>(l), weight[l] = 0.5f, medium[l] = l, from[l] = 4;
    const V3 origin{x, x, x}, direction{simd::splat(0.0f), simd::splat(0.0f), simd::splat(1.0f)};
    for (int round = 0; round < 2; ++round) {
        q.make_room(2 * simd::kLanes);
        q.push_lanes(m, origin, direction, weight, medium, from, 10 + round * sent);
    }
    REQUIRE(q.size() == static_cast<std::size_t>(2 * sent));
    const int expected[] = {1, 4, 6};
    for (std::size_t i = 0; i < q.size(); ++i) {
        CHECK(q.ox[i] == static_cast<float>(expected[i % static_cast<std::size_t>(sent)]));
        CHECK(q.medium[i] == expected[i % static_cast<std::size_t>(sent)]);
        CHECK(q.node[i] == 10 + static_cast<int>(i));
    }
    Packet p;
    floatv w;
    intv node, med, packet;
    const int lanes = q.load(0, p, w, node, med, packet);
    CHECK(q.packets_unregrouped() == 1);
    CHECK(lanes == std::min(2 * sent, simd::kLanes));
    for (int l = 0; l < simd::kLanes; ++l) {
        const int ray = l < lanes ? l : 0;
        CHECK(static_cast<int>(node[l]) == 10 + ray);  // lanes copied out: a lane is no reference
        CHECK(static_cast<int>(packet[l]) == 4);
        CHECK(static_cast<float>(p.dz[l]) == 1.0f);
    }
}
