// The direct light of breadth-first glass tracing (glass_wavefront.hpp), with its shadow rays
// regrouped as the rays of each depth are. A lane whose surface faces away from a light sends
// it no shadow ray, so a packet's shadow rays to one light fill about half its lanes. Here each
// surface's ambient term is written at once and its shadow rays wait, one queue per light
// (shadow_queue.hpp), with what that light would bring were nothing in the way: the diffuse
// term and the parts of the highlight. When every packet of the depth is done, each queue is
// traced sixteen rays at a time, full; where some light gets through, the highlight's power is
// worked out and the share of the light the ray keeps is added to its surface's colour. The
// lights are taken in the scene's order, so each colour is summed as chapter 09 sums it:
// ambient, then light by light, the blocked ones left out. docs/10-fast.md, "Glass".
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "chapters/10_fast/band_scratch.hpp"
#include "chapters/10_fast/hit_search.hpp"
#include "chapters/10_fast/packet.hpp"
#include "chapters/10_fast/shade.hpp"
#include "chapters/10_fast/shadows_through_glass.hpp"
#include "common/scene/counters.hpp"
#include "common/scene/scene.hpp"

namespace raystep::fast {

class DeferredLights {
public:
    DeferredLights(const Scene& scene, const Shader& shader, const HitSearch& search)
        : scene_(scene), shader_(shader), search_(search), shadows_(scene)
    {
    }

    //! region queue_lights
    // The light at the surfaces of the `lit` lanes (rays first, first + 1, ... of the tree): the
    // ambient term, and for each light in front of a surface its shadow ray. A light that at
    // least three lanes in four face is traced at once, in this packet; from the first light
    // that fewer face on, the shadow rays wait in their queues with what the light would bring
    // (the diffuse term, and the highlight's parts), the later lights' too, so that each colour
    // still adds its lights in the scene's order.
    template <bool kBvh, bool kSkip, bool kDivideOnce>
    void queue(const Surface& s, const V3& to_eye, maskv lit, std::int32_t first, BandScratch& w, Counters& c) const
    {
        V3 sum = s.colour * s.ambient;
        maskv dimmed_now = simd::no_lanes();
        bool waiting_from_here = false;
        const intv rays = simd::splat_int(first) + simd::lane_numbers();
        for (std::size_t j = 0; j < scene_.lights.size(); ++j) {
            const PointLight& light = scene_.lights[j];
            const Shader::TowardsLight way = shader_.towards(s, light, lit);
            if (!simd::any(way.lit)) continue;
            c.shadow_rays += lanes_in(way.lit);
            ++w.tally.shadow_unregrouped;
            // lit: to_light leaves on the normal's side, from the point just above the surface
            if (!waiting_from_here && lanes_in(way.lit) >= kFullEnough) {
                const Packet shadow = packet_along<kBvh>(s.above, way.to_light);
                ++w.tally.shadow_packets, w.tally.shadow_lanes += lanes_in(way.lit);
                maskv dimmed;
                const V3 share = shadows_.kept_share<kBvh, kSkip, kDivideOnce>(shadow, way.lit, way.distance, search_, c, dimmed);
                dimmed_now |= dimmed;
                const maskv open = way.lit & (simd::gt(share.x, 0.0f) | simd::gt(share.y, 0.0f) | simd::gt(share.z, 0.0f));
                if (simd::any(open)) sum = select(open, sum + share * shader_.arriving(s, light, way, to_eye, open), sum);
                continue;
            }
            waiting_from_here = true;
            ShadowQueue& waiting = w.lights.queues[j];
            waiting.make_room(kLanes);
            waiting.push_lanes(way.lit, {s.above, way.to_light, way.distance, Shader::diffuse(s, light, way),
                                         Shader::highlight_cosine(s, way, to_eye), s.object, rays});
        }
        w.tree.set_colour(first, lit, sum);
        // With no light waiting, this packet's count is final; else the waiting lights may dim
        // the same surfaces again, and the flags keep each counted once.
        if (!waiting_from_here)
            c.glass_shadow_lanes += lanes_in(dimmed_now);
        else if (simd::any(dimmed_now))
            count_dimmed(rays - w.lights.first_ray, dimmed_now, w.lights.dimmed, c);
    }
    //! endregion

    //! region trace_lights
    // Every shadow ray queued at this depth, light by light, sixteen at a time: the share each
    // keeps of its light, and where any of it gets through, that share of the light it brings
    // (its highlight's power worked out only there) added to its ray's colour.
    template <bool kBvh, bool kSkip, bool kDivideOnce>
    void trace(BandScratch& w, Counters& c) const
    {
        for (std::size_t j = 0; j < w.lights.queues.size(); ++j) {
            ShadowQueue& waiting = w.lights.queues[j];
            for (std::size_t i = 0; i < waiting.size(); i += kLanes) {
                ShadowQueue::Lanes r;
                const int lanes = waiting.load(i, r);
                const maskv live = simd::from_bitmask(lanes == kLanes ? simd::kAllLanes : (1u << lanes) - 1u);
                const Packet shadow = packet_along<kBvh>(r.origin, r.direction);
                ++w.tally.shadow_packets, w.tally.shadow_lanes += static_cast<std::uint64_t>(lanes);
                maskv dimmed;
                const V3 share = shadows_.kept_share<kBvh, kSkip, kDivideOnce>(shadow, live, r.distance, search_, c, dimmed);
                if (simd::any(dimmed)) count_dimmed(r.ray - w.lights.first_ray, dimmed, w.lights.dimmed, c);
                const maskv open = live & (simd::gt(share.x, 0.0f) | simd::gt(share.y, 0.0f) | simd::gt(share.z, 0.0f));
                if (!simd::any(open)) continue;
                const V3 arriving = shader_.plus_highlight(r.diffuse, scene_.lights[j], r.r_dot_e, r.object, open);
                w.tree.add_light(r.ray, open, share * arriving);  // share is 1, exactly, where nothing blocks
            }
            waiting.clear();
        }
    }
    //! endregion

private:
    static constexpr std::uint64_t kFullEnough = kLanes - kLanes / 4;  // lanes: 12 of 16

    // Each surface with a dimmed shadow ray counted once, whichever lights it is dimmed for.
    static void count_dimmed(intv at, maskv dimmed, std::vector<std::int32_t>& seen, Counters& c)
    {
        const intv i = simd::select(dimmed, at, simd::splat_int(0));
        const maskv first_time = dimmed & simd::eq(simd::gather(seen.data(), i), 0);
        c.glass_shadow_lanes += lanes_in(first_time);
        simd::scatter(seen.data(), i, first_time, simd::splat_int(1));
    }

    const Scene& scene_;
    const Shader& shader_;
    const HitSearch& search_;
    ShadowsThroughGlass shadows_;
};

}  // namespace raystep::fast
