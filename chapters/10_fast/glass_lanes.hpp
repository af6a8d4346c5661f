// Chapter 10 with chapter 09's glass, lane by lane: which lanes hit glass, and the simple way
// to draw them that the regrouping (glass_wavefront.hpp) is measured against (the --steps rows
// before it; Settings::glass_in_packets off). There every ray a packet traces travels in air:
// primary rays start at the eye, reflection rays leave opaque surfaces. So a lane stays SIMD
// until its closest hit is a transparent object; there chapter 09's trace_glass takes over with
// air as the medium, the lane's depth and path weight, and works out the whole glass subtree
// with its own arithmetic, one lane at a time. And with glass in the scene a blocked shadow ray
// may still let light through, so a lane whose SIMD shadow ray was blocked gets its direct light
// from chapter 09's direct_light_through_glass. docs/10-fast.md, "Glass".
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <optional>
#include <vector>

#include "chapters/09_refraction/refraction.hpp"
#include "chapters/10_fast/hit_search.hpp"
#include "common/scene/scene.hpp"
#include "common/shading/surface.hpp"

namespace raystep::fast {

class GlassLanes {
public:
    GlassLanes(const Scene& scene, int max_depth)
        : scene_(scene), settings_(glass_settings_for(scene, max_depth))
    {
        for (const Object& o : scene.objects) transparency_.push_back(o.material.transparency);
        transparency_.resize(std::max<std::size_t>(transparency_.size(), 16), 0.0f);  // lookup16's table
    }

    // The transparency of each `hit` lane's object (object 0's in the other lanes). Up to 16
    // objects, a permute of one register (as Shader::field fetches), not a gather from memory.
    floatv transparency(maskv hit, intv object) const
    {
        const intv i = simd::select(hit, object, simd::splat_int(0));
        return simd::look_up(transparency_.data(), transparency_.size(), i);
    }

    // Which of the `hit` lanes hit a transparent object.
    maskv transparent(maskv hit, intv object) const { return hit & simd::gt(transparency(hit, object), 0.0f); }

    //! region finish
    // The colour of every `glass` lane at this level, chapter 09's trace_glass from air, into
    // `colour`; the lane's whole subtree is traced here, so it takes no further SIMD level.
    void finish(const Packet& p, maskv glass, int depth, floatv weight, V3& colour, Counters& c) const
    {
        Counters tally;  // chapter 09's counts of the subtrees, as chapter 09 counts them
        Counters again;
        for (std::uint32_t m = simd::movemask(glass); m != 0; m &= m - 1) {
            const int l = std::countr_zero(m);
            const Ray ray = lane_ray(p, l);
            // The hit once more, by chapter 09's search: a t one rounding off (a shortcut's)
            // is amplified by refraction, near the critical angle, into a different path.
            const std::optional<Hit> hit = closest_hit(ray, scene_, again);
            set_lane(colour, l,
                     hit ? shade_at(ray, *hit, depth, weight[l], tally) : scene_.background);
            ++c.glass_lanes;
        }
        c += tally;
        c.intersection_tests += again.intersection_tests;  // the search done twice: only its work
    }
    //! endregion

    // The direct light of every `shadowed` lane (an opaque surface with at least one blocked
    // shadow ray) worked out again by chapter 09, whose shadow rays pass through glass, into
    // `light`. Its rays were counted already by the SIMD pass, once each as chapter 09 counts
    // them; only its intersection tests are added, work done a second time.
    void relight(const Packet& p, maskv shadowed, floatv t, intv object, V3& light, Counters& c) const
    {
        Counters again;
        for (std::uint32_t m = simd::movemask(shadowed); m != 0; m &= m - 1) {
            const int l = std::countr_zero(m);
            const Ray ray = lane_ray(p, l);
            const raystep::Surface s = raystep::surface_at(scene_, ray, Hit{t[l], object[l]});
            set_lane(light, l, direct_light_through_glass(scene_, s, again));
            ++c.glass_shadow_lanes;
        }
        c.intersection_tests += again.intersection_tests;
    }

private:
    // Chapter 09's trace_glass from `hit` on, in air: no absorption on the way.
    vec3 shade_at(const Ray& ray, const Hit& hit, int depth, float weight, Counters& tally) const
    {
        const raystep::Surface s = raystep::surface_at(scene_, ray, hit);
        return s.material.transparency == 0.0f
                   ? shade_opaque(scene_, ray, s, Media{}, depth, weight, settings_, tally)
                   : shade_glass(scene_, ray, s, Media{}, depth, weight, settings_, tally);
    }

    static Ray lane_ray(const Packet& p, int l)
    {
        return {{p.ox[l], p.oy[l], p.oz[l]}, {p.dx[l], p.dy[l], p.dz[l]}};
    }

    static void set_lane(V3& v, int l, const vec3& value)
    {
        v.x[l] = value.x;
        v.y[l] = value.y;
        v.z[l] = value.z;
    }

    const Scene& scene_;
    GlassSettings settings_;  // chapter 09's: the same limits as the SIMD levels, exact Fresnel
    std::vector<float> transparency_;  // per object of the scene
};

}  // namespace raystep::fast
