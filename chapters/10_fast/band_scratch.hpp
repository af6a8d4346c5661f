// What breadth-first glass tracing keeps between depths (glass_wavefront.hpp): the rays
// waiting at the next depth, one array per field, so that any 16 of them load as one packet
// however their parents were scattered; the shadow rays waiting for the depth's end, by light
// (shadow_queue.hpp); the tree of every ray traced (ray_tree.hpp); the media
// the rays travel in; and how full the packets were, depth by depth. docs/10-fast.md, "Glass".
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "chapters/09_refraction/media.hpp"
#include "chapters/10_fast/packet.hpp"
#include "chapters/10_fast/ray_tree.hpp"
#include "chapters/10_fast/shadow_queue.hpp"
#include "common/scene/counters.hpp"

namespace raystep::fast {

// Rays waiting to be traced at one depth: origin, direction, path weight, their medium (an
// entry of MediaArena) and the primary packet they descend from; ray i of a depth's queue is
// ray i of that depth in the tree. The arrays only grow (a band's queue is reused for the
// next), and room for a packet's rays is made once per packet, not per ray.
struct RayQueue {
    std::vector<float> ox, oy, oz, dx, dy, dz, weight;
    std::vector<std::int32_t> medium, packet;

    std::size_t size() const { return size_; }
    void clear() { size_ = 0; }
    // Room for `more` rays past the current ones, and a register's lanes beyond them for
    // push_lanes' whole-register stores.
    void make_room(std::size_t more)
    {
        if (size_ + more + kLanes <= medium.size()) return;
        const std::size_t n = std::max<std::size_t>(2 * medium.size(), size_ + more + kLanes + 1024);
        for (auto* v : {&ox, &oy, &oz, &dx, &dy, &dz, &weight}) v->resize(n);
        medium.resize(n), packet.resize(n);
    }
    // After make_room: the rays of lanes m, packed after the current ones in lane order. Each
    // field is compressed (simd::compress) and stored a whole register at once; its lanes past
    // the last ray are overwritten by the next push.
    void push_lanes(maskv m, const V3& o, const V3& d, floatv w, intv med, intv from)
    {
        auto put = [&](auto& field, auto lanes) {
            const auto packed = simd::compress(m, lanes);
            std::memcpy(&field[size_], &packed, sizeof packed);
        };
        put(ox, o.x), put(oy, o.y), put(oz, o.z), put(dx, d.x), put(dy, d.y), put(dz, d.z);
        put(weight, w), put(medium, med), put(packet, from);
        size_ += static_cast<std::size_t>(std::popcount(simd::movemask(m)));
    }
    std::size_t bytes() const
    {
        return medium.capacity() * (7 * sizeof(float) + 2 * sizeof(std::int32_t));
    }

    // The packets these rays would take if each primary packet traced its own rays alone: its
    // rays are side by side here (each depth queues them in the order of the one before),
    // and each run of them fills ceil(run / kLanes) packets.
    // The runs' ends are found a register at a time: where a ray's packet differs from the next's.
    std::uint64_t packets_unregrouped() const
    {
        std::uint64_t packets = 0;
        std::size_t start = 0;  // the current run's first ray
        for (std::size_t i = 0; i < size_; i += kLanes) {
            intv here, next;  // rays i .. i+kLanes-1 and the ones after (make_room left the room)
            std::memcpy(&here, &packet[i], sizeof here), std::memcpy(&next, &packet[i + 1], sizeof next);
            const std::size_t left = size_ - i;  // the last ray ends the last run
            std::uint32_t ends = simd::movemask(simd::ne(here, next));
            ends = left < kLanes ? (ends & ((1u << (left - 1)) - 1u)) | (1u << (left - 1)) : ends;
            for (; ends != 0; ends &= ends - 1) {
                const std::size_t end = i + static_cast<std::size_t>(std::countr_zero(ends)) + 1;
                packets += (end - start + kLanes - 1) / kLanes, start = end;
            }
        }
        return packets;
    }

    // Rays first .. first+kLanes-1 as one packet; past the end, lanes repeat ray `first` (they
    // are never live, but every lane holds a real ray, so no lane computes with garbage).
    int load(std::size_t first, Packet& p, floatv& w, intv& m, intv& from) const
    {
        const int lanes = static_cast<int>(std::min<std::size_t>(kLanes, size() - first));
        auto fill = [&](auto& lanes_out, const auto& field) {
            for (int l = 0; l < kLanes; ++l)
                lanes_out[l] = field[first + static_cast<std::size_t>(l < lanes ? l : 0)];
        };
        if (lanes == kLanes) {
            std::memcpy(&p.ox, &ox[first], sizeof p.ox),
                std::memcpy(&p.oy, &oy[first], sizeof p.oy);
            std::memcpy(&p.oz, &oz[first], sizeof p.oz),
                std::memcpy(&p.dx, &dx[first], sizeof p.dx);
            std::memcpy(&p.dy, &dy[first], sizeof p.dy),
                std::memcpy(&p.dz, &dz[first], sizeof p.dz);
            std::memcpy(&w, &weight[first], sizeof w);
            std::memcpy(&m, &medium[first], sizeof m),
                std::memcpy(&from, &packet[first], sizeof from);
            return lanes;
        }
        fill(p.ox, ox), fill(p.oy, oy), fill(p.oz, oz), fill(p.dx, dx), fill(p.dy, dy),
            fill(p.dz, dz);
        fill(w, weight), fill(m, medium), fill(from, packet);
        return lanes;
    }

private:
    std::size_t size_ = 0;
};

// The media rays are in, each stored once: entry 0 is air, where every primary ray starts; a
// reflected ray keeps its parent's entry, a transmitted one the entry its crossing leads to.
// A scene has few media (air, inside each glass, inside glass inside glass), and each crossing
// from one entry through one surface, in or out, is worked out once and remembered. What
// packets need of an entry, its index and whether it absorbs, is a table of one entry each:
// up to 16 entries, a permute of one register (lookup16), beyond that a gather.
struct MediaArena {
    std::vector<Media> media{Media{}};
    // Per entry (the first 16 always there, unused ones 0): its innermost medium's refractive
    // index, and 1 where that medium absorbs (rays in it are dimmed), else 0.
    std::vector<float> index = table_of(kAirIndex), absorbs = table_of(0.0f);

    // A band starts with air alone; `objects` is the scene's object count.
    void reset(std::size_t objects)
    {
        media.resize(1), index = table_of(kAirIndex), absorbs = table_of(0.0f);
        objects_ = objects;
        crossings_.assign(2 * objects, -1);
    }

    // The refractive index of each lane's entry, and which lanes' entries absorb.
    floatv index_of(intv entry) const { return simd::look_up(index.data(), index.size(), entry); }
    maskv absorbing(intv entry) const { return simd::ne(simd::look_up(absorbs.data(), absorbs.size(), entry), 0.0f); }

    // The entries the crossings of lanes m lead to, where they are known already; -1 where not
    // (crossed() works them out), 0 in the other lanes.
    intv known_crossings(maskv m, intv from, intv object, maskv entering) const
    {
        const intv at = (from * static_cast<std::int32_t>(objects_) + object) * 2 +
                        simd::select(entering, simd::splat_int(1), simd::splat_int(0));
        return simd::select(m, simd::gather(crossings_.data(), simd::select(m, at, simd::splat_int(0))),
                            simd::splat_int(0));
    }

    // The entry after a ray in entry `from` crosses the surface of `object` (Media::crossed).
    std::int32_t crossed(std::int32_t from, int object, const Material& m, bool entering)
    {
        const std::size_t at =
            (static_cast<std::size_t>(from) * objects_ + static_cast<std::size_t>(object)) * 2 +
            (entering ? 1 : 0);
        if (crossings_[at] >= 0) return crossings_[at];
        const Media after = media[static_cast<std::size_t>(from)].crossed(
            object, m.refractive_index, entering, m.absorption);
        media.push_back(after);
        set_entry(index, media.size() - 1, after.index());
        set_entry(absorbs, media.size() - 1, after.absorption() != vec3(0.0f) ? 1.0f : 0.0f);
        crossings_.resize(media.size() * objects_ * 2, -1);  // a row of crossings for the new entry
        return crossings_[at] = static_cast<std::int32_t>(media.size() - 1);
    }
    std::size_t bytes() const
    {
        return media.capacity() * sizeof(Media) + (index.capacity() + absorbs.capacity()) * sizeof(float) +
               crossings_.capacity() * sizeof(std::int32_t);
    }

private:
    static std::vector<float> table_of(float air)
    {
        std::vector<float> table(16, 0.0f);
        table[0] = air;
        return table;
    }
    static void set_entry(std::vector<float>& table, std::size_t e, float v)
    {
        if (e < table.size()) table[e] = v;
        else table.push_back(v);
    }

    std::size_t objects_ = 0;
    std::vector<std::int32_t>
        crossings_;  // [(from * objects + object) * 2 + entering]: the entry, or -1
};

//! region lane_tally
// How full the packets were at each depth: packets traced and the lanes live in them. Depth 0
// is a row's pixels, full but for a row's last packet; deeper, the regrouped rays. Beside them,
// the packets the same rays would have filled had each primary packet kept its own rays.
struct LaneTally {
    std::array<std::uint64_t, kMaxDepthLimit + 1> packets{}, lanes{}, unregrouped{};
    // The shadow packets traced and their live lanes; the packets each surface's packet would
    // have sent to its lights alone.
    std::uint64_t shadow_packets = 0, shadow_lanes = 0, shadow_unregrouped = 0;
    std::size_t peak_bytes = 0;  // the most one band's queues, tree and media held (per thread)

    LaneTally& operator+=(const LaneTally& o)
    {
        for (std::size_t d = 0; d < packets.size(); ++d)
            packets[d] += o.packets[d], lanes[d] += o.lanes[d], unregrouped[d] += o.unregrouped[d];
        shadow_packets += o.shadow_packets, shadow_lanes += o.shadow_lanes, shadow_unregrouped += o.shadow_unregrouped;
        peak_bytes = std::max(peak_bytes, o.peak_bytes);
        return *this;
    }
    // Live lanes over lanes there were, at `depth`, or over every depth from 1 on (depth -1);
    // in the packets traced, or in those had the rays not been regrouped.
    double occupancy(int depth, bool regrouped = true) const
    {
        const std::array<std::uint64_t, kMaxDepthLimit + 1>& traced = regrouped ? packets : unregrouped;
        std::uint64_t p = 0, l = 0;
        for (std::size_t d = depth < 0 ? 1 : static_cast<std::size_t>(depth);
             d <= (depth < 0 ? packets.size() - 1 : static_cast<std::size_t>(depth)); ++d)
            p += traced[d], l += lanes[d];
        return p == 0 ? 0.0 : static_cast<double>(l) / (static_cast<double>(p) * kLanes);
    }
    // Live lanes of the shadow packets, regrouped or as each surface's packet would send them.
    double shadow_occupancy(bool regrouped = true) const
    {
        const std::uint64_t p = regrouped ? shadow_packets : shadow_unregrouped;
        return p == 0 ? 0.0 : static_cast<double>(shadow_lanes) / (static_cast<double>(p) * kLanes);
    }
};
//! endregion

// One thread's working memory, kept from band to band and frame to frame. Each starts 128
// bytes apart from the next (cores fetch cache lines in pairs): packed side by side in the
// renderer's vector, one thread's tally, written at every packet, would share a line with the
// next thread's queue, read at every packet, and the two cores would pass that line back and
// forth (the glass scene on 2 threads: 27.1 ms a frame packed, 22.8 ms aligned).
struct alignas(128) BandScratch {
    RayQueue now, next;
    RayTree tree;
    MediaArena media;
    LightQueues lights;
    LaneTally tally;

    std::size_t bytes() const
    {
        return now.bytes() + next.bytes() + tree.bytes() + media.bytes() + lights.bytes();
    }
};

}  // namespace raystep::fast
