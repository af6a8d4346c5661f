// The pieces of glass in packets, each against chapter 09's scalar code bit for bit: Fresnel's
// split for 16 lanes (on random rays and at the stiff places: the critical angle, head on,
// grazing, equal indices), shadow rays through glass, whether a ray enters its surface, the
// tree's sums against the recursion, the media a crossing leads to, and a queue's last, partial
// packet.
// Built with chapter 10's own flags (-march=native), so it tests the code 10_fast runs.
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "chapters/09_refraction/refraction.hpp"
#include "chapters/09_refraction/scenes.hpp"
#include "chapters/10_fast/band_scratch.hpp"
#include "chapters/10_fast/shade.hpp"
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

TEST_CASE("whether a ray enters its surface, 16 lanes at once, is enters() of every shape, also on the rim")
{
    // Points on the gallery's spheres and plane, and directions from every side: random ones, and
    // ones rounded to lie along the surface, where the dot product is a rounding from 0.
    const Scene scene = glass_gallery_scene();
    const Shader shader(scene, ShadingShortcuts{});
    std::mt19937 gen(31);
    int mismatches = 0, in = 0, out = 0;
    for (int round = 0; round < 200; ++round) {
        V3 point{}, d{};
        simd::intv object{};
        bool expected[simd::kLanes] = {};
        for (int l = 0; l < simd::kLanes; ++l) {
            const auto i = static_cast<std::size_t>((round * simd::kLanes + l) % static_cast<int>(scene.objects.size()));
            const Object& o = scene.objects[i];
            vec3 at, dir = random_unit(gen);
            if (const Sphere* sp = std::get_if<Sphere>(&o.shape)) {
                const vec3 out_normal = random_unit(gen);
                at = sp->centre + sp->radius * out_normal;
                if (round % 2 == 1) dir = glm::normalize(glm::cross(out_normal, dir));  // along the surface
            } else {
                const Plane& pl = std::get<Plane>(o.shape);
                at = pl.point + vec3(dir.x, 0.0f, dir.z) * 100.0f;
                if (round % 2 == 1) dir = glm::normalize(glm::cross(pl.normal, dir));
            }
            object[l] = static_cast<std::int32_t>(i);
            point.x[l] = at.x, point.y[l] = at.y, point.z[l] = at.z;
            d.x[l] = dir.x, d.y[l] = dir.y, d.z[l] = dir.z;
            expected[l] = std::visit([&](const auto& shape) { return enters(shape, at, dir); }, o.shape);
        }
        const maskv got = shader.entering(point, d, object);
        for (int l = 0; l < simd::kLanes; ++l) {
            mismatches += simd::lane_set(got, l) != expected[l];
            (expected[l] ? in : out) += 1;
        }
    }
    CHECK(mismatches == 0);
    CHECK(in > 100);
    CHECK(out > 100);
}

TEST_CASE(
    "a ray tree adds up as chapter 09's recursion: own light, the two shares, then absorption")
{
    // A glass surface (ray 0, depth 0) whose reflected ray hits a mirror (ray 1) and whose
    // transmitted ray crosses absorbing glass to a matte surface (ray 2), both at depth 1; the
    // mirror's reflection is the sky (ray 3, depth 2). Each is written as a packet writes it:
    // lane 0 of a packet whose first ray it is.
    RayTree tree;
    tree.begin_depth();
    REQUIRE(tree.grow(1) == 0);
    tree.begin_depth();
    const maskv one = simd::from_bitmask(1u);
    auto colour = [](vec3 c) { return V3{simd::splat(c.x), simd::splat(c.y), simd::splat(c.z)}; };
    tree.start(0, one);
    tree.set_colour(0, one, colour(vec3(0.01f, 0.02f, 0.03f)));
    REQUIRE(tree.grow(1) == 1);
    tree.link(0, one, 0, simd::splat_int(1), simd::splat(0.08f));
    REQUIRE(tree.grow(1) == 2);
    tree.link(0, one, 1, simd::splat_int(2), simd::splat(0.87f));
    tree.begin_depth();
    tree.start(1, one);
    tree.set_colour(1, one, colour(vec3(0.3f, 0.1f, 0.2f)));
    REQUIRE(tree.grow(1) == 3);
    tree.link(1, one, 0, simd::splat_int(3), simd::splat(0.4f));
    tree.start(2, one);
    tree.set_colour(2, one, colour(vec3(0.5f, 0.6f, 0.7f)));
    tree.set_absorbed(2, vec3(0.9f, 0.99f, 0.95f));
    tree.begin_depth();
    tree.start(3, one);
    tree.set_colour(3, one, colour(vec3(0.2f, 0.3f, 0.9f)));
    tree.add_up();
    vec3 mirror = vec3(0.3f, 0.1f, 0.2f);
    mirror += 0.4f * vec3(0.2f, 0.3f, 0.9f);
    const vec3 matte = vec3(0.5f, 0.6f, 0.7f) * vec3(0.9f, 0.99f, 0.95f);
    vec3 glass_colour = vec3(0.01f, 0.02f, 0.03f);
    glass_colour += 0.08f * mirror;
    glass_colour += 0.87f * matte;
    auto at = [&](std::int32_t ray) {
        const V3 c = tree.colours(ray);
        return vec3(c.x[0], c.y[0], c.z[0]);
    };
    CHECK(at(0) == glass_colour);
    CHECK(at(1) == mirror);
    CHECK(at(2) == matte);
    CHECK(at(3) == vec3(0.2f, 0.3f, 0.9f));
}

TEST_CASE("a ray tree reads a packet's children as one run, and children in any order by gathers")
{
    // Two packets of 16 rays at depth 0. The first sends a reflected ray on from every other
    // lane, numbered in lane order as send_on numbers them (one run); the second from every
    // lane, numbered backwards (no run: the gathers). Each sum is own + share * child.
    RayTree tree;
    tree.begin_depth();
    REQUIRE(tree.grow(2 * simd::kLanes) == 0);
    tree.begin_depth();
    const maskv all = simd::all_lanes();
    auto shade = [](int ray) { return vec3(0.01f * ray, 0.5f - 0.003f * ray, 0.2f + 0.007f * ray); };
    auto lanes_of = [](auto f) {
        V3 v;
        for (int l = 0; l < simd::kLanes; ++l) v.x[l] = f(l).x, v.y[l] = f(l).y, v.z[l] = f(l).z;
        return v;
    };
    floatv shares;
    for (int l = 0; l < simd::kLanes; ++l) shares[l] = 0.25f + 0.01f * l;
    std::vector<int> child_of(2 * simd::kLanes, -1);
    for (int packet = 0; packet < 2; ++packet) {
        const std::int32_t first = packet * simd::kLanes;
        tree.start(first, all);
        tree.set_colour(first, all, lanes_of([&](int l) { return shade(first + l); }));
        std::uint32_t bits = 0;
        for (int l = 0; l < simd::kLanes; l += packet == 0 ? 2 : 1) bits |= 1u << l;
        const maskv m = simd::from_bitmask(bits);
        const std::int32_t start = tree.grow(static_cast<std::size_t>(std::popcount(bits)));
        intv children = simd::splat_int(-1);
        int k = 0;
        for (int l = 0; l < simd::kLanes; ++l)
            if ((bits >> l) & 1u) {
                children[l] = packet == 0 ? start + k : start + simd::kLanes - 1 - k;
                child_of[static_cast<std::size_t>(first + l)] = children[l];
                ++k;
            }
        tree.link(first, m, 0, children, shares);
    }
    tree.begin_depth();
    const auto depth_1 = static_cast<std::int32_t>(2 * simd::kLanes);
    for (std::int32_t first = depth_1; first < static_cast<std::int32_t>(tree.size()); first += simd::kLanes) {
        tree.start(first, all);
        tree.set_colour(first, all, lanes_of([&](int l) { return shade(first + l); }));
    }
    tree.add_up();
    int compared = 0;
    for (int ray = 0; ray < 2 * simd::kLanes; ++ray) {
        const V3 c = tree.colours(ray);
        const int l = ray % simd::kLanes;
        vec3 expected = shade(ray);
        if (child_of[static_cast<std::size_t>(ray)] >= 0)
            expected += shares[l] * shade(child_of[static_cast<std::size_t>(ray)]);
        CHECK(vec3(c.x[0], c.y[0], c.z[0]) == expected);
        ++compared;
    }
    CHECK(compared == 2 * simd::kLanes);
}

TEST_CASE("a ray tree keeps its share of a ray's own light, and adds lights to rays in any order")
{
    // 16 rays: an ambient colour each, then two lights' terms added to scattered rays (the
    // second light to every third ray only), then add_up: keeps * (ambient + light 0 + light 1),
    // summed in that order.
    RayTree tree;
    tree.begin_depth();
    REQUIRE(tree.grow(simd::kLanes) == 0);
    tree.begin_depth();
    const maskv all = simd::all_lanes();
    tree.start(0, all);
    V3 ambient, first, second;
    floatv keeps;
    intv backwards;
    std::uint32_t every_third = 0;
    for (int l = 0; l < simd::kLanes; ++l) {
        ambient.x[l] = 0.01f * l, ambient.y[l] = 0.02f, ambient.z[l] = 0.1f + 0.001f * l;
        first.x[l] = 0.3f + 0.01f * l, first.y[l] = 0.1f, first.z[l] = 0.7f - 0.02f * l;
        second.x[l] = 0.05f, second.y[l] = 0.2f + 0.03f * l, second.z[l] = 0.11f;
        keeps[l] = l % 2 == 0 ? 1.0f : 0.15f;
        backwards[l] = simd::kLanes - 1 - l;
        if (l % 3 == 0) every_third |= 1u << l;
    }
    tree.set_colour(0, all, ambient);
    tree.set_keeps(0, simd::from_bitmask(0xaaaau & simd::kAllLanes), simd::splat(0.15f));  // the odd rays
    tree.add_light(backwards, all, first);  // lane l brings light to ray 15 - l
    tree.add_light(backwards, simd::from_bitmask(every_third), second);
    tree.add_up();
    const V3 c = tree.colours(0);
    for (int ray = 0; ray < simd::kLanes; ++ray) {
        const int l = simd::kLanes - 1 - ray;  // the lane that brought its light
        vec3 sum = vec3(ambient.x[ray], ambient.y[ray], ambient.z[ray]) + vec3(first.x[l], first.y[l], first.z[l]);
        if (l % 3 == 0) sum += vec3(second.x[l], second.y[l], second.z[l]);
        INFO("ray " << ray);
        CHECK(vec3(c.x[ray], c.y[ray], c.z[ray]) == sum * keeps[ray]);
    }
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

TEST_CASE("the media arena's index and absorption per lane: by permute up to 16 entries, by gather past")
{
    // Entry k + 1 is the inside of object k, entered from air: 20 objects make 21 entries, so
    // the tables outgrow one register part way. Odd objects absorb.
    const int objects = 20;
    MediaArena arena;
    arena.reset(objects);
    auto check_every_entry = [&] {
        for (std::size_t first = 0; first < arena.media.size(); first += kLanes) {
            intv entry;
            for (int l = 0; l < kLanes; ++l)
                entry[l] = static_cast<std::int32_t>(std::min(first + static_cast<std::size_t>(l), arena.media.size() - 1));
            const floatv index = arena.index_of(entry);
            const maskv absorbing = arena.absorbing(entry);
            for (int l = 0; l < kLanes; ++l) {
                const Media& m = arena.media[static_cast<std::size_t>(entry[l])];
                INFO("entries " << arena.media.size() << ", lane " << l << ", entry " << entry[l]);
                CHECK(index[l] == m.index());
                CHECK(simd::lane_set(absorbing, l) == (m.absorption() != vec3(0.0f)));
            }
        }
    };
    for (int k = 0; k < objects; ++k) {
        Material m;
        m.refractive_index = 1.1f + 0.01f * static_cast<float>(k);
        m.absorption = k % 2 == 1 ? vec3(0.5f, 0.0f, 0.0f) : vec3(0.0f);
        CHECK(arena.crossed(0, k, m, true) == k + 1);
        check_every_entry();
    }
    CHECK(arena.index.size() == 21);  // past 16: the gathers' table
    arena.reset(objects);
    CHECK(arena.index.size() == 16);  // a new band: one register again
    check_every_entry();
}

TEST_CASE("threads' scratch memories side by side share no pair of cache lines")
{
    // The renderer keeps one BandScratch per thread in a vector: each must start on a 128-byte
    // boundary of its own, so no two threads write into one pair of 64-byte lines.
    const std::vector<BandScratch> scratch(3);
    for (const BandScratch& w : scratch) {
        const auto at = reinterpret_cast<std::uintptr_t>(&w);
        CHECK(at % 128 == 0);
    }
    CHECK(sizeof(BandScratch) % 128 == 0);
}

TEST_CASE("rays pushed lane by lane are packed in lane order; a queue's last packet repeats a real ray")
{
    // Lanes 1, 4 and 6 (of those there are) send a ray on, twice: the queue holds them side by side,
    // in lane order.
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
        q.push_lanes(m, origin, direction, weight, medium, from);
    }
    REQUIRE(q.size() == static_cast<std::size_t>(2 * sent));
    const int expected[] = {1, 4, 6};
    for (std::size_t i = 0; i < q.size(); ++i) {
        CHECK(q.ox[i] == static_cast<float>(expected[i % static_cast<std::size_t>(sent)]));
        CHECK(q.medium[i] == expected[i % static_cast<std::size_t>(sent)]);
    }
    Packet p;
    floatv w;
    intv med, packet;
    const int lanes = q.load(0, p, w, med, packet);
    CHECK(q.packets_unregrouped() == 1);
    CHECK(lanes == std::min(2 * sent, simd::kLanes));
    for (int l = 0; l < simd::kLanes; ++l) {
        const int ray = l < lanes ? l : 0;
        CHECK(static_cast<float>(p.ox[l]) == static_cast<float>(expected[ray % sent]));  // lanes copied out: a lane is no reference
        CHECK(static_cast<int>(packet[l]) == 4);
        CHECK(static_cast<float>(p.dz[l]) == 1.0f);
    }
}
