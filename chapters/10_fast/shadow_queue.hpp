// The shadow rays of one depth of breadth-first glass tracing, waiting by light for the depth
// to end (light_queues.hpp traces them), one array per field as RayQueue holds the rays of a
// depth (band_scratch.hpp). docs/10-fast.md, "Glass".
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "chapters/10_fast/lanes3.hpp"

namespace raystep::fast {

// The shadow rays to one light waiting at one depth: origin, direction and the light's
// distance; what the light brings unblocked, as far as it is known before the shadow ray is
// traced (the diffuse term, and r.e of the highlight, whose power waits: a blocked ray needs
// none); the object hit (its material's highlight) and the tree's ray whose colour it adds to.
// Like RayQueue, the arrays only grow and keep a register's lanes past the last ray.
struct ShadowQueue {
    std::vector<float> ox, oy, oz, dx, dy, dz, distance, red, green, blue, r_dot_e;
    std::vector<std::int32_t> object, ray;

    // One waiting shadow ray's lanes, as push_lanes takes them and load gives them back.
    struct Lanes {
        V3 origin, direction;
        floatv distance;
        V3 diffuse;
        floatv r_dot_e;
        intv object, ray;
    };

    std::size_t size() const { return size_; }
    void clear() { size_ = 0; }
    void make_room(std::size_t more)
    {
        if (size_ + more + kLanes <= ray.size()) return;
        const std::size_t n = std::max<std::size_t>(2 * ray.size(), size_ + more + kLanes + 1024);
        for (auto* v : {&ox, &oy, &oz, &dx, &dy, &dz, &distance, &red, &green, &blue, &r_dot_e})
            v->resize(n);
        object.resize(n), ray.resize(n);
    }
    // After make_room: the shadow rays of lanes m, packed after the current ones in lane order.
    RAYSTEP_HOT void push_lanes(maskv m, const Lanes& r)
    {
        auto put = [&](auto& field, auto lanes) {
            const auto packed = simd::compress(m, lanes);
            std::memcpy(&field[size_], &packed, sizeof packed);
        };
        put(ox, r.origin.x), put(oy, r.origin.y), put(oz, r.origin.z);
        put(dx, r.direction.x), put(dy, r.direction.y), put(dz, r.direction.z), put(distance, r.distance);
        put(red, r.diffuse.x), put(green, r.diffuse.y), put(blue, r.diffuse.z);
        put(r_dot_e, r.r_dot_e), put(object, r.object), put(ray, r.ray);
        size_ += static_cast<std::size_t>(std::popcount(simd::movemask(m)));
    }
    // Rays first .. first+kLanes-1 (the lanes past the end repeat ray `first`); how many are live.
    int load(std::size_t first, Lanes& r) const
    {
        const int lanes = static_cast<int>(std::min<std::size_t>(kLanes, size_ - first));
        auto get = [&](auto& out, const auto& field) {
            if (lanes == kLanes) {
                std::memcpy(&out, &field[first], sizeof out);
                return;
            }
            out = std::remove_reference_t<decltype(out)>{};  // (the compiler cannot see the loop fill every lane)
            for (int l = 0; l < kLanes; ++l) out[l] = field[first + static_cast<std::size_t>(l < lanes ? l : 0)];
        };
        get(r.origin.x, ox), get(r.origin.y, oy), get(r.origin.z, oz);
        get(r.direction.x, dx), get(r.direction.y, dy), get(r.direction.z, dz), get(r.distance, distance);
        get(r.diffuse.x, red), get(r.diffuse.y, green), get(r.diffuse.z, blue);
        get(r.r_dot_e, r_dot_e), get(r.object, object), get(r.ray, ray);
        return lanes;
    }
    std::size_t bytes() const { return ray.capacity() * (11 * sizeof(float) + 2 * sizeof(std::int32_t)); }

private:
    std::size_t size_ = 0;
};

// The shadow queues of one depth, one a light (light_queues.hpp), and which of the depth's
// rays some light was dimmed for (glass_shadow_lanes counts each such surface once, as the
// opaque kernels do).
struct LightQueues {
    std::vector<ShadowQueue> queues;
    std::int32_t first_ray = 0;        // the depth's first ray in the tree
    std::vector<std::int32_t> dimmed;  // by ray number less first_ray: 1 once counted

    // A depth of `rays` rays, from ray `first` on, starts, in a scene of `lights` lights: none
    // of them counted yet.
    void begin_depth(std::int32_t first, std::size_t rays, std::size_t lights)
    {
        queues.resize(lights);
        first_ray = first;
        dimmed.assign(rays + kLanes, 0);
    }

    std::size_t bytes() const
    {
        std::size_t n = dimmed.capacity() * sizeof(std::int32_t);
        for (const ShadowQueue& q : queues) n += q.bytes();
        return n;
    }
};

}  // namespace raystep::fast
