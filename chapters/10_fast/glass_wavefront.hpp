// Chapter 10 with glass at SIMD speed: a band of rows traced breadth first. Where a packet's
// lanes part (one lane's ray reflects, its neighbour's refracts, a third stops), the rays they
// send on go into one queue for the next depth, whatever packet they came from; the next depth
// takes them from the queue sixteen at a time, so its packets are full again. Every ray is one
// of a tree (ray_tree.hpp), numbered so that a packet's lanes are consecutive rays; when the
// deepest depth is done, the colours are added up from the leaves, in chapter 09's order. Each
// step is chapter 09's, operation for operation, for 16 lanes at once (Fresnel's split in
// snell_lanes.hpp, the indices from the media's tables), so that every lane has chapter 09's
// bits; what stays lane by lane is a crossing met for the first time and Beer-Lambert's
// exponential. docs/10-fast.md, "Glass".
#pragma once

#include <bit>
#include <cstdint>

#include "chapters/09_refraction/refraction.hpp"
#include "chapters/10_fast/band_scratch.hpp"
#include "chapters/10_fast/glass_lanes.hpp"
#include "chapters/10_fast/hit_search.hpp"
#include "chapters/10_fast/light_queues.hpp"
#include "chapters/10_fast/pixels.hpp"
#include "chapters/10_fast/primary_rays.hpp"
#include "chapters/10_fast/shade.hpp"
#include "chapters/10_fast/snell_lanes.hpp"
#include "common/scene/scene.hpp"

namespace raystep::fast {

class GlassWavefront {
public:
    // `shader` shades opaque surfaces (with its shortcuts); `glass_shader` finds glass surfaces
    // without them: a normal one rounding off is amplified by refraction near the critical angle.
    GlassWavefront(const Scene& scene, const HitSearch& search, const Shader& shader,
                   const Shader& glass_shader, const GlassLanes& glass, TraceSettings trace)
        : scene_(scene),
          search_(search),
          shader_(shader),
          glass_shader_(glass_shader),
          glass_(glass),
          trace_(trace),
          lights_(scene, shader, search)
    {
    }

    //! region trace_band
    // Rows y0 .. y1-1: their primary rays packet by packet, then each depth's queue in full
    // packets until no ray is left, each depth's shadow rays after it, then the trees added
    // up and the pixels written.
    template <bool kBvh, bool kSkip, bool kOnce>
    void trace_band(const PrimaryRays& primary, bool eye_terms, const PixelWriter& pixels,
                    int width, int y0, int y1, Image& image, Counters& c, BandScratch& w) const
    {
        const int rows = y1 - y0;
        w.tree.clear();
        w.tree.begin_depth();
        w.tree.grow(static_cast<std::size_t>(rows * width));  // ray y*width+x: pixel (x, y0+y)
        w.tree.begin_depth();  // the rays depth 0 sends on
        w.media.reset(scene_.objects.size());
        w.next.clear();
        w.lights.begin_depth(0, static_cast<std::size_t>(rows * width), scene_.lights.size());
        std::int32_t packet = 0;
        for (int y = y0; y < y1; ++y)
            for (int x0 = 0; x0 < width; x0 += kLanes, ++packet) {
                const int lanes = std::min(kLanes, width - x0);
                c.primary_rays += static_cast<std::uint64_t>(lanes);
                Packet p = primary.packet(x0, y);
                Cone turned;
                ++w.tally.unregrouped[0];
                trace_level<kBvh, kSkip, kOnce>(
                    p, lanes, 0, (y - y0) * width + x0, simd::splat(1.0f), simd::splat_int(0),
                    simd::splat_int(packet), eye_terms, primary.cone(x0, y, turned), w, c);
            }
        lights_.template trace<kBvh, kSkip, kOnce>(w, c);
        for (int depth = 1; w.next.size() > 0; ++depth) {
            std::swap(w.now, w.next);
            w.next.clear();
            w.tally.unregrouped[static_cast<std::size_t>(depth)] += w.now.packets_unregrouped();
            const std::size_t first = w.tree.size() - w.now.size();  // this depth's first ray
            w.tree.begin_depth();  // the rays this depth sends on
            w.lights.begin_depth(static_cast<std::int32_t>(first), w.now.size(), scene_.lights.size());
            for (std::size_t i = 0; i < w.now.size(); i += kLanes) {
                Packet p;
                floatv weight;
                intv medium, from;
                const int lanes = w.now.load(i, p, weight, medium, from);
                trace_level<kBvh, kSkip, kOnce>(p, lanes, depth, static_cast<std::int32_t>(first + i),
                                                weight, medium, from, false, nullptr, w, c);
            }
            lights_.template trace<kBvh, kSkip, kOnce>(w, c);
        }
        w.tally.peak_bytes = std::max(w.tally.peak_bytes, w.bytes());
        w.tree.add_up();
        for (int y = y0; y < y1; ++y)
            for (int x0 = 0; x0 < width; x0 += kLanes) {
                const int lanes = std::min(kLanes, width - x0);
                V3 colour = w.tree.colours((y - y0) * width + x0);
                if (lanes < kLanes)  // past the row's end, lanes repeat the packet's first pixel
                    colour = select(live_lanes(lanes), colour, V3{simd::splat(colour.x[0]), simd::splat(colour.y[0]), simd::splat(colour.z[0])});
                pixels.write(x0, y, lanes, colour, image);
            }
    }
    //! endregion

private:
    // What each lane carries besides its ray: its path weight, medium and primary packet; the
    // packet's lanes are rays first, first + 1, ... of the tree.
    struct Lanes {
        std::int32_t first;
        floatv weight;
        intv medium, packet;
    };

    //! region trace_level
    // The first `lanes` lanes of p at `depth` (rays first, first + 1, ... of the tree): their
    // closest hits, each lane's own light (its shadow rays queued for the depth's end), and the
    // rays they send on queued for depth + 1.
    template <bool kBvh, bool kSkip, bool kOnce>
    void trace_level(Packet& p, int lanes, int depth, std::int32_t first, floatv weight,
                     intv medium, intv packet, bool from_eye, const Cone* cone, BandScratch& w,
                     Counters& c) const
    {
        const maskv live = live_lanes(lanes);
        w.tree.start(first, live);
        w.next.make_room(2 * static_cast<std::size_t>(kLanes));  // each lane sends at most two rays on
        ++w.tally.packets[static_cast<std::size_t>(depth)];
        w.tally.lanes[static_cast<std::size_t>(depth)] += static_cast<std::uint64_t>(lanes);
        c.per_depth[static_cast<std::size_t>(depth)] += static_cast<std::uint64_t>(lanes);
        p.template finish<kBvh>();
        floatv t;
        intv object;
        // Exact divisions: a t one rounding off would be amplified by refraction.
        search_.closest<kBvh, kSkip, false>(p, live, from_eye, t, object, c, cone);
        const maskv hit = live & simd::ge(object, 0);
        w.tree.set_colour(first, live & ~hit, splat(scene_.background));
        if (!simd::any(hit)) return;

        const maskv on_glass = glass_.transparent(hit, object);
        const maskv opaque = hit & ~on_glass;
        // A packet with glass lanes finds all its surfaces without the shortcuts (the opaque
        // lanes' points and normals then have chapter 09's bits too, one pass instead of two).
        const Surface s = (simd::any(on_glass) ? glass_shader_ : shader_).surface_at(p, hit, t, object);
        // Own light for every opaque lane, and for glass that is not wholly transparent.
        const maskv lit =
            opaque | (on_glass & simd::lt(glass_.transparency(on_glass, object), 1.0f));
        const V3 d{p.dx, p.dy, p.dz};
        lights_.template queue<kBvh, kSkip, kOnce>(s, -d, lit, first, w, c);

        const Lanes at{first, weight, medium, packet};
        if (simd::any(opaque)) opaque_lanes(p, opaque, depth, at, s, w, c);
        if (simd::any(on_glass)) glass_lanes(p, on_glass, object, depth, at, s, w, c);
        const maskv absorbing = hit & w.media.absorbing(medium);
        for_lanes(absorbing, [&](int l) {
            const float length = glm::length(vec3(p.dx[l], p.dy[l], p.dz[l]));
            w.tree.set_absorbed(first + l, beer_lambert(w.media.media[static_cast<std::size_t>(medium[l])].absorption(),
                                                        t[l] * length));
        });
    }
    //! endregion

    // Chapter 07's mirror rule for 16 lanes: each keeps (1 - k) of its light, and sends a
    // reflection ray on while the depth and the path weight allow.
    void opaque_lanes(const Packet& p, maskv opaque, int depth, const Lanes& at, const Surface& s,
                      BandScratch& w, Counters& c) const
    {
        const floatv weight = at.weight;
        const floatv k = s.reflectivity;
        w.tree.set_keeps(at.first, opaque, 1.0f - k);  // 1 - 0 is 1: a plain surface keeps it all
        if (depth >= trace_.max_depth) return;
        const maskv more = opaque & simd::gt(k, 0.0f) & simd::ge(weight * k, trace_.min_weight);
        if (!simd::any(more)) return;
        const V3 d{p.dx, p.dy, p.dz};
        const V3 r = reflect(d, s.normal);
        // As in renderer.hpp: only a grazing ray's reflection needs its own push off the surface.
        const bool grazing = simd::any(more & simd::lt(dot(r, s.normal), 0.0f));
        const V3 origin = grazing ? offset_origin(s.point, s.error, s.normal, r) : s.above;
        send_on(w, at, more, 0, k, origin, r, weight * k, at.medium);
        c.reflection_rays += lanes_in(more);
    }

    //! region glass_lanes
    // Chapter 09's shade_glass for the glass lanes: the indices on both sides of each surface
    // (lane by lane: each ray has its own media), Fresnel's split for all lanes at once, what
    // each surface keeps of its own light, and the reflected and transmitted rays queued.
    void glass_lanes(const Packet& p, maskv on_glass, intv object, int depth, const Lanes& at,
                     const Surface& s, BandScratch& w, Counters& c) const
    {
        const intv medium = at.medium;
        const floatv weight = at.weight;
        const V3 d{p.dx, p.dy, p.dz};
        // chapter 09's indices_at: n1 is the medium's, n2 the one past the surface, the entry
        // that crossing it leads to (worked out lane by lane the first time a band meets it).
        const maskv entering = on_glass & glass_shader_.entering(s.point, d, object);
        intv beyond = w.media.known_crossings(on_glass, medium, object, entering);
        for_lanes(on_glass & simd::lt(beyond, 0), [&](int l) {
            const Material& m = scene_.objects[static_cast<std::size_t>(object[l])].material;
            beyond[l] = w.media.crossed(medium[l], object[l], m, simd::lane_set(entering, l));
        });
        const intv from = simd::select(on_glass, medium, simd::splat_int(0));
        const floatv n1 = w.media.index_of(from), n2 = w.media.index_of(beyond);
        const SplitLanes split = split_lanes(d, s.normal, n1, n2);
        c.fresnel_terms += lanes_in(on_glass);
        c.total_internal_reflections += lanes_in(on_glass & ~split.transmitted);
        const floatv tau = glass_.transparency(on_glass, object), k = s.reflectivity;
        const floatv reflected_share = (1.0f - tau) * k + tau * split.reflectance;
        const floatv transmitted_share = tau * (1.0f - split.reflectance);
        // Glass wholly transparent has no light of its own (and sent no shadow ray).
        const maskv clear = on_glass & simd::ge(tau, 1.0f);
        w.tree.set_colour(at.first, clear, splat(vec3(0.0f)));
        w.tree.set_keeps(at.first, on_glass & ~clear, (1.0f - tau) * (1.0f - k));
        if (depth >= trace_.max_depth) return;

        const floatv reflected_weight = weight * reflected_share,
                     transmitted_weight = weight * transmitted_share;
        const maskv reflects = on_glass & simd::gt(reflected_share, 0.0f) &
                               simd::ge(reflected_weight, trace_.min_weight);
        if (simd::any(reflects)) {
            const V3 r = reflect(d, s.normal);
            const V3 origin = offset_origin(s.point, s.error, s.normal, r);
            send_on(w, at, reflects, 0, reflected_share, origin, r, reflected_weight, medium);
            c.reflection_rays += lanes_in(reflects);
        }
        const maskv transmits = on_glass & split.transmitted & simd::gt(transmitted_share, 0.0f) &
                                simd::ge(transmitted_weight, trace_.min_weight);
        if (!simd::any(transmits)) return;
        // The far side of the surface: offset_origin pushes against n, since t . n < 0.
        const V3 origin = offset_origin(s.point, s.error, s.normal, split.direction);
        send_on(w, at, transmits, 1, transmitted_share, origin, split.direction, transmitted_weight,
                beyond);
        c.refraction_rays[static_cast<std::size_t>(depth + 1)] += lanes_in(transmits);
    }
    //! endregion

    // The rays of lanes m (branch 0: reflected, 1: transmitted) queued for the next depth,
    // packed together (RayQueue::push_lanes): made in the tree in lane order, each lane linked
    // to its child (the child numbers spread to their lanes by simd::expand).
    static void send_on(BandScratch& w, const Lanes& at, maskv m, int branch, floatv share,
                        const V3& origin, const V3& direction, floatv weight, intv medium)
    {
        const std::int32_t first_child = w.tree.grow(lanes_in(m));
        w.tree.link(at.first, m, branch, simd::splat_int(first_child) + simd::expand(m, simd::lane_numbers()), share);
        w.next.push_lanes(m, origin, direction, weight, medium, at.packet);
    }

    template <typename F>
    static void for_lanes(maskv m, F&& f)
    {
        for (std::uint32_t bits = simd::movemask(m); bits != 0; bits &= bits - 1)
            f(std::countr_zero(bits));
    }
    static maskv live_lanes(int lanes)
    {
        return simd::from_bitmask(lanes == kLanes ? simd::kAllLanes : (1u << lanes) - 1u);
    }

    const Scene& scene_;
    const HitSearch& search_;
    const Shader& shader_;
    const Shader& glass_shader_;
    const GlassLanes& glass_;
    TraceSettings trace_;
    DeferredLights lights_;
};

}  // namespace raystep::fast
