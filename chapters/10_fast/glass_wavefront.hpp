// Chapter 10 with glass at SIMD speed: a band of rows traced breadth first. Where a packet's
// lanes part (one lane's ray reflects, its neighbour's refracts, a third stops), the rays they
// send on go into one queue for the next depth, whatever packet they came from; the next depth
// takes them from the queue sixteen at a time, so its packets are full again. Every ray is a
// node of a tree (ray_tree.hpp); when the deepest depth is done, the colours are added up from
// the leaves, in chapter 09's order. What is lane by lane is only what is per ray and cheap:
// Fresnel's split at a glass surface, chapter 09's own functions, so that every lane has chapter
// 09's bits. docs/10-fast.md, "Glass in full packets".
#pragma once

#include <bit>
#include <cstdint>
#include <variant>

#include "chapters/09_refraction/refraction.hpp"
#include "chapters/10_fast/glass_lanes.hpp"
#include "chapters/10_fast/hit_search.hpp"
#include "chapters/10_fast/pixels.hpp"
#include "chapters/10_fast/primary_rays.hpp"
#include "chapters/10_fast/ray_tree.hpp"
#include "chapters/10_fast/shade.hpp"
#include "chapters/10_fast/shadows_through_glass.hpp"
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
          shadows_(scene)
    {
    }

    //! region trace_band
    // Rows y0 .. y1-1: their primary rays packet by packet, then each depth's queue in full
    // packets until no ray is left, then the trees added up and the pixels written.
    template <bool kBvh, bool kSkip, bool kOnce>
    void trace_band(const PrimaryRays& primary, bool eye_terms, const PixelWriter& pixels,
                    int width, int y0, int y1, Image& image, Counters& c, BandScratch& w) const
    {
        const int rows = y1 - y0;
        w.nodes.assign(static_cast<std::size_t>(rows * width),
                       RayNode{});  // node y*width+x: pixel (x, y0+y)
        w.media.reset(scene_.objects.size());
        w.next.clear();
        std::int32_t packet = 0;
        for (int y = y0; y < y1; ++y)
            for (int x0 = 0; x0 < width; x0 += kLanes, ++packet) {
                const int lanes = std::min(kLanes, width - x0);
                c.primary_rays += static_cast<std::uint64_t>(lanes);
                Packet p = primary.packet(x0, y);
                Cone turned;
                const intv first = simd::splat_int((y - y0) * width + x0);
                ++w.tally.unregrouped[0];
                trace_level<kBvh, kSkip, kOnce>(
                    p, lanes, 0, first + lane_numbers(), simd::splat(1.0f), simd::splat_int(0),
                    simd::splat_int(packet), eye_terms, primary.cone(x0, y, turned), w, c);
            }
        for (int depth = 1; w.next.size() > 0; ++depth) {
            std::swap(w.now, w.next);
            w.next.clear();
            w.tally.unregrouped[static_cast<std::size_t>(depth)] += w.now.packets_unregrouped();
            for (std::size_t i = 0; i < w.now.size(); i += kLanes) {
                Packet p;
                floatv weight;
                intv node, medium, from;
                const int lanes = w.now.load(i, p, weight, node, medium, from);
                trace_level<kBvh, kSkip, kOnce>(p, lanes, depth, node, weight, medium, from, false,
                                                nullptr, w, c);
            }
        }
        w.tally.peak_bytes = std::max(w.tally.peak_bytes, w.bytes());
        add_up(w.nodes);
        for (int y = y0; y < y1; ++y)
            for (int x0 = 0; x0 < width; x0 += kLanes) {
                V3 colour{};  // every lane set below
                for (int l = 0; l < kLanes; ++l) {
                    const vec3& v = w.nodes[static_cast<std::size_t>((y - y0) * width +
                                                                     std::min(x0 + l, width - 1))]
                                        .colour;
                    colour.x[l] = v.x, colour.y[l] = v.y, colour.z[l] = v.z;
                }
                pixels.write(x0, y, std::min(kLanes, width - x0), colour, image);
            }
    }
    //! endregion

private:
    // What each lane carries besides its ray: its node, path weight, medium and primary packet.
    struct Lanes {
        intv node;
        floatv weight;
        intv medium, packet;
    };

    //! region trace_level
    // The first `lanes` lanes of p at `depth`: their closest hits, each lane's own light into its
    // node, and the rays they send on queued for depth + 1.
    template <bool kBvh, bool kSkip, bool kOnce>
    void trace_level(Packet& p, int lanes, int depth, intv node, floatv weight, intv medium,
                     intv packet, bool from_eye, const Cone* cone, BandScratch& w,
                     Counters& c) const
    {
        const maskv live =
            simd::from_bitmask(lanes == kLanes ? simd::kAllLanes : (1u << lanes) - 1u);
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
        for_lanes(live & ~hit, [&](int l) { node_of(w, node, l).colour = scene_.background; });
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
        maskv shadowed = simd::no_lanes();
        const V3 light =
            shader_.direct_light<kBvh, kSkip, kOnce, true>(s, -d, lit, search_, c, &shadowed, &shadows_);
        c.glass_shadow_lanes += lanes_in(shadowed);

        const Lanes at{node, weight, medium, packet};
        if (simd::any(opaque)) opaque_lanes(p, opaque, depth, at, s, light, w, c);
        if (simd::any(on_glass)) glass_lanes(p, on_glass, object, depth, at, s, light, w, c);
        for_lanes(hit, [&](int l) {
            if (!w.media.absorbs[static_cast<std::size_t>(medium[l])]) return;
            RayNode& n = node_of(w, node, l);
            n.absorbs = true;
            const float length = glm::length(vec3(p.dx[l], p.dy[l], p.dz[l]));
            n.absorbed = beer_lambert(
                w.media.media[static_cast<std::size_t>(medium[l])].absorption(), t[l] * length);
        });
    }
    //! endregion

    // Chapter 07's mirror rule for 16 lanes: each keeps (1 - k) of its light, and sends a
    // reflection ray on while the depth and the path weight allow.
    void opaque_lanes(const Packet& p, maskv opaque, int depth, const Lanes& at, const Surface& s,
                      const V3& light, BandScratch& w, Counters& c) const
    {
        const intv node = at.node;
        const floatv weight = at.weight;
        const floatv k = s.reflectivity;
        const V3 own = select(simd::eq(k, 0.0f), light, (1.0f - k) * light);
        for_lanes(opaque, [&](int l) { node_of(w, node, l).colour = lane(own, l); });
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
                     const Surface& s, const V3& light, BandScratch& w, Counters& c) const
    {
        const intv node = at.node, medium = at.medium;
        const floatv weight = at.weight;
        floatv n1 = simd::splat(1.0f), n2 = simd::splat(1.0f);
        std::uint32_t entering = 0;
        for_lanes(on_glass, [&](int l) {
            const Object& o = scene_.objects[static_cast<std::size_t>(object[l])];
            const vec3 d(p.dx[l], p.dy[l], p.dz[l]), point = lane(s.point, l);
            const bool in =
                std::visit([&](const auto& shape) { return enters(shape, point, d); }, o.shape);
            entering |= static_cast<std::uint32_t>(in) << l;
            const IndexPair ni = indices_at(w.media.media[static_cast<std::size_t>(medium[l])],
                                            object[l], o.material.refractive_index, in);
            n1[l] = ni.n1, n2[l] = ni.n2;
        });
        const V3 d{p.dx, p.dy, p.dz};
        const SplitLanes split = split_lanes(d, s.normal, n1, n2);
        c.fresnel_terms += lanes_in(on_glass);
        c.total_internal_reflections += lanes_in(on_glass & ~split.transmitted);
        const floatv tau = glass_.transparency(on_glass, object), k = s.reflectivity;
        const floatv reflected_share = (1.0f - tau) * k + tau * split.reflectance;
        const floatv transmitted_share = tau * (1.0f - split.reflectance);
        const V3 own =
            select(simd::lt(tau, 1.0f), ((1.0f - tau) * (1.0f - k)) * light, splat(vec3(0.0f)));
        for_lanes(on_glass, [&](int l) { node_of(w, node, l).colour = lane(own, l); });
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
        intv beyond = medium;
        for_lanes(transmits, [&](int l) {
            const Material& m = scene_.objects[static_cast<std::size_t>(object[l])].material;
            beyond[l] = w.media.crossed(medium[l], object[l], m, ((entering >> l) & 1u) != 0);
        });
        send_on(w, at, transmits, 1, transmitted_share, origin, split.direction, transmitted_weight,
                beyond);
        c.refraction_rays[static_cast<std::size_t>(depth + 1)] += lanes_in(transmits);
    }
    //! endregion

    // The rays of lanes m (branch 0: reflected, 1: transmitted) queued for the next depth,
    // packed together (RayQueue::push_lanes): their nodes made in lane order, and each lane's
    // node linked to its child.
    static void send_on(BandScratch& w, const Lanes& at, maskv m, int branch, floatv share,
                        const V3& origin, const V3& direction, floatv weight, intv medium)
    {
        const auto first = static_cast<std::int32_t>(w.nodes.size());
        w.nodes.resize(w.nodes.size() + lanes_in(m));
        std::int32_t child = first;
        for_lanes(m, [&](int l) {
            RayNode& n = w.nodes[static_cast<std::size_t>(at.node[l])];
            n.child[static_cast<std::size_t>(branch)] = child++;
            n.share[static_cast<std::size_t>(branch)] = share[l];
        });
        w.next.push_lanes(m, origin, direction, weight, medium, at.packet, first);
    }

    template <typename F>
    static void for_lanes(maskv m, F&& f)
    {
        for (std::uint32_t bits = simd::movemask(m); bits != 0; bits &= bits - 1)
            f(std::countr_zero(bits));
    }
    static RayNode& node_of(BandScratch& w, intv node, int l)
    {
        return w.nodes[static_cast<std::size_t>(node[l])];
    }
    static vec3 lane(const V3& v, int l) { return {v.x[l], v.y[l], v.z[l]}; }
    static intv lane_numbers()
    {
        intv n;
        for (int l = 0; l < kLanes; ++l) n[l] = l;
        return n;
    }

    const Scene& scene_;
    const HitSearch& search_;
    const Shader& shader_;
    const Shader& glass_shader_;
    const GlassLanes& glass_;
    TraceSettings trace_;
    ShadowsThroughGlass shadows_;
};

}  // namespace raystep::fast
