// Chapter 09's shadows through glass for 16 shadow rays at once: what share of a light each
// lane's shadow ray keeps past the objects in its way. Chapter 09's transmittance multiplies
// every object's share in the scene's order; an object the ray does not cross has share 1,
// which changes no bit, so only the objects a lane crosses are multiplied in, still in the
// scene's order. Which lanes cross an object is a SIMD test, the robust one: with exact
// divisions, chapter 09's t, bit for bit; with kDivideOnce (the shortcuts), the packet's 1/(d.d)
// for two of the three, as in the opaque kernels (a shadow ray's t is only compared with the
// light's distance and measures the length inside glass). The share of a crossing, its
// transparency per surface and Beer-Lambert inside, is chapter 09's share_through, lane by lane.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <variant>
#include <vector>

#include "chapters/09_refraction/glass_shadows.hpp"
#include "chapters/10_fast/hit_search.hpp"
#include "common/scene/scene.hpp"

namespace raystep::fast {

class ShadowsThroughGlass {
public:
    explicit ShadowsThroughGlass(const Scene& scene) : scene_(scene)
    {
        // std::pow(tau, surfaces) for the 0, 1 or 2 surfaces a shadow ray crosses, as chapter 09
        // computes it, once per object.
        for (const Object& o : scene.objects)
            powers_.push_back({std::pow(o.material.transparency, 0.0f),
                               std::pow(o.material.transparency, 1.0f),
                               std::pow(o.material.transparency, 2.0f)});
    }

    //! region through
    // The share of light each `live` lane keeps over `distance`: 1 with nothing in the way, 0
    // behind an opaque object, chapter 09's product behind glass.
    template <bool kDivideOnce = false>
    V3 through(const Packet& p, maskv live, floatv distance, Counters& c) const
    {
        V3 share = splat(vec3(1.0f));
        maskv open = live;  // lanes some light still reaches
        std::uint64_t tests = 0;
        for (std::size_t i = 0; i < scene_.objects.size() && simd::any(open); ++i) {
            const Object& o = scene_.objects[i];
            tests += lanes_in(open);
            if (const Sphere* s = std::get_if<Sphere>(&o.shape))
                past_sphere<kDivideOnce>(p, *s, i, distance, open, share);
            else
                past_plane(p, std::get<Plane>(o.shape), o.material.transparency, distance, open,
                           share);
            open &= simd::gt(share.x, 0.0f) | simd::gt(share.y, 0.0f) | simd::gt(share.z, 0.0f);
        }
        c.intersection_tests += tests;
        return share;
    }
    //! endregion

    // The share each `lit` lane's shadow ray keeps, with the lanes something is in the way of
    // in `dimmed` (counted as hits, as chapter 09 counts them). By brute force, through() is
    // the whole test; through a BVH, occluded() finds the blocked lanes and only they need it.
    template <bool kBvh, bool kSkip, bool kDivideOnce>
    V3 kept_share(const Packet& shadow, maskv lit, floatv distance, const HitSearch& search, Counters& c,
                  maskv& dimmed) const
    {
        if constexpr (!kBvh) {
            const V3 share = through<kDivideOnce>(shadow, lit, distance, c);
            dimmed = lit & (simd::ne(share.x, 1.0f) | simd::ne(share.y, 1.0f) | simd::ne(share.z, 1.0f));
            c.hits += lanes_in(dimmed);
            return share;
        } else {
            dimmed = search.occluded<kBvh, kSkip, kDivideOnce>(shadow, lit, distance, c);
            return simd::any(dimmed) ? through<kDivideOnce>(shadow, dimmed, distance, c) : splat(vec3(1.0f));
        }
    }

private:
    //! region past_sphere
    // Chapter 09's share_through for the open lanes and sphere i: the first root t_a (the hit)
    // and, from outside, the far root t_b; the length inside is from max(t_a or 0) to
    // min(t_b or t_a, distance); one surface crossed for each end inside the shadow ray.
    template <bool kDivideOnce>
    void past_sphere(const Packet& p, const Sphere& s, std::size_t i, floatv distance, maskv open,
                     V3& share) const
    {
        floatv t_b = simd::splat(0.0f);  // set by the test only where it gets that far
        maskv has_b = simd::no_lanes();
        const LaneHits h =
            intersect_lanes<true, kDivideOnce>(p, offset_from(p, s.centre.x, s.centre.y, s.centre.z),
                                               s.radius * s.radius, open, &t_b, &has_b);
        const maskv crossing = h.hit & simd::lt(h.t, distance);
        if (!simd::any(crossing)) return;
        const Material& m = scene_.objects[i].material;
        if (m.transparency == 0.0f) {
            share = select(crossing, splat(vec3(0.0f)), share);
            return;
        }
        const floatv enter = simd::select(has_b, h.t, simd::splat(0.0f));
        const floatv far = simd::select(has_b, t_b, h.t);
        const floatv leave =
            simd::select(simd::lt(distance, far), distance, far);  // std::min(far, distance)
        const maskv short_of_light =
            simd::lt(leave, distance);  // the ray leaves the sphere before the light
        const maskv two = has_b & short_of_light;
        const maskv one = (has_b & ~short_of_light) | (~has_b & short_of_light);
        const auto& tau_to = powers_[i];  // tau^0, tau^1, tau^2
        const floatv kept =
            simd::select(two, simd::splat(tau_to[2]),
                         simd::select(one, simd::splat(tau_to[1]), simd::splat(tau_to[0])));
        if (m.absorption == vec3(0.0f)) {  // Beer-Lambert's exp(-0) is 1: kept * 1, bit for bit
            share = select(crossing, share * kept, share);
            return;
        }
        for (std::uint32_t bits = simd::movemask(crossing); bits != 0; bits &= bits - 1) {
            const int l = std::countr_zero(bits);
            const vec3 past = kept[l] * beer_lambert(m.absorption, leave[l] - enter[l]);
            share.x[l] *= past.x, share.y[l] *= past.y, share.z[l] *= past.z;
        }
    }
    //! endregion

    // A plane in the way keeps its transparency's share (chapter 09's share_through).
    static void past_plane(const Packet& p, const Plane& plane, float tau, floatv distance,
                           maskv open, V3& share)
    {
        const LaneHits h = intersect_plane_lanes(p, plane, open);
        share = select(h.hit & simd::lt(h.t, distance), share * simd::splat(tau), share);
    }

    const Scene& scene_;
    std::vector<std::array<float, 3>> powers_;  // per object: tau^0, tau^1, tau^2
};

}  // namespace raystep::fast
