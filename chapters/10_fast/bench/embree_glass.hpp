// The glass scene with chapter 09's shading (chapters/09_refraction/refraction.hpp) and Intel
// Embree 3 finding every hit: rays one at a time and recursive like chapter 09 (render1,
// rtcIntersect1), or breadth first, each depth's rays of a block of rows regrouped into full
// packets of 16 (render16, rtcIntersect16). Everything that does not search the scene is chapter
// 09's own: surface_at, split_at, the media, Fresnel, beer_lambert, share_through, the Phong
// terms. Only the searches are Embree's, and with them the hit distance of a sphere, rounded
// its own way: a reflected or bent ray starts a rounding away from chapter 09's, and where it
// grazes an edge it may end elsewhere, a few pixels of the frame (and a few rays behind them),
// as in the opaque rows. The composition itself is chapter 09's to the bit: given chapter 09's
// hit distances, both modes draw its image and count its rays.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <variant>
#include <vector>

#include "chapters/09_refraction/glass_shadows.hpp"
#include "chapters/09_refraction/media.hpp"
#include "chapters/09_refraction/refraction.hpp"
#include "chapters/10_fast/bench/embree_scene.hpp"
#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/shading/phong.hpp"
#include "common/shading/shadows.hpp"
#include "common/shading/surface.hpp"

namespace raystep::bench {

class EmbreeGlassRenderer {
public:
    EmbreeGlassRenderer(const Scene& scene, const Camera& camera, int max_depth)
        : scene_(scene),
          camera_(camera),
          table_(camera),
          embree_(scene, {.planes = true, .context_filter = true}),
          settings_(glass_settings_for(scene, max_depth))
    {
    }

    // rtcIntersect1, one ray at a time, recursive like chapter 09's trace_glass.
    void render1(Image& image, Counters& counters, int threads, bool pin) const
    {
        parallel_rows(camera_.height, threads, pin, counters, [&](int y, Counters& c) {
            std::vector<int> found;  // the shadow rays' objects (transmittance)
            for (int x = 0; x < camera_.width; ++x) {
                ++c.primary_rays;
                const vec3 colour =
                    trace1({camera_.eye, table_.at(x, y)}, Media{}, 0, 1.0f, c, found);
                srgb_.set_pixel(image, x, y, colour);
            }
        });
    }

    // rtcIntersect16 on each depth's rays of a block of rows, regrouped (trace_block16).
    void render16(Image& image, Counters& counters, int threads, bool pin) const
    {
        parallel_blocks(
            camera_.height, threads, pin, counters,
            [&](int first, int end, Counters& c) { trace_block16(first, end, image, c); });
    }

private:
    // A ray a surface sends on: reflected (in the medium the ray came through) or transmitted
    // (into Shaded::beyond), with the share of the surface's colour it brings, the factor
    // chapter 09 multiplies the recursion's answer by.
    struct Next {
        Ray ray;
        float weight;  // the path's weight at the new ray, for the cut-off
        float share;
        bool crosses;  // transmitted: in `beyond`
    };
    // A surface's own light and the rays it sends on, reflected first as chapter 09 adds them.
    struct Shaded {
        vec3 own;
        Next next[2];
        int count = 0;
        Media beyond;  // the transmitted ray's media
    };

    std::optional<Hit> closest1(const Ray& ray) const
    {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        RTCRayHit rh{};
        set_ray(rh.ray, ray, INFINITY);
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(embree_.get(), &context, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
        return Hit{rh.ray.tfar, embree_.object(rh.hit.geomID, rh.hit.primID)};
    }

    // The colour at the end of `ray` in `media`, seen from its start: what trace_glass returns
    // for an Embree hit, the absorption applied after the surface's own light and its rays'.
    static vec3 dimmed(const vec3& colour, const Media& media, const Ray& ray, float t)
    {
        if (media.absorption() == vec3(0.0f)) return colour;
        return colour * beer_lambert(media.absorption(), t * glm::length(ray.direction));
    }

    vec3 trace1(const Ray& ray, const Media& media, int depth, float weight, Counters& c,
                std::vector<int>& found) const
    {
        ++c.per_depth[static_cast<std::size_t>(depth)];
        const std::optional<Hit> hit = closest1(ray);
        if (!hit) return scene_.background;
        ++c.hits;
        const Shaded s = shade(ray, *hit, media, depth, weight, c, found);
        vec3 colour = s.own;
        for (int i = 0; i < s.count; ++i) {
            const Next& n = s.next[i];
            colour += n.share *
                      trace1(n.ray, n.crosses ? s.beyond : media, depth + 1, n.weight, c, found);
        }
        return dimmed(colour, media, ray, hit->t);
    }

    // Chapter 09's shade_opaque and shade_glass, branch for branch and in the same arithmetic,
    // with the recursion handed back to the caller: theirs calls trace_glass, which searches
    // the scene itself, so it cannot be called here.
    Shaded shade(const Ray& ray, const Hit& hit, const Media& media, int depth, float weight,
                 Counters& c, std::vector<int>& found) const
    {
        const Surface s = surface_at(scene_, ray, hit);
        const Material& m = s.material;
        const float k = m.reflectivity;
        const bool deeper = depth < settings_.trace.max_depth;
        const float min_weight = settings_.trace.min_weight;
        Shaded out;
        auto send_reflected = [&](float share) {
            const vec3 r = glm::reflect(ray.direction, s.normal);
            ++c.reflection_rays;
            out.next[out.count++] = {{offset_ray_origin(s.point, s.error, s.normal, r), r},
                                     weight * share,
                                     share,
                                     false};
        };
        if (m.transparency == 0.0f) {
            const vec3 local = local_light(s, c, found);
            if (k == 0.0f) {
                out.own = local;
                return out;
            }
            out.own = (1.0f - k) * local;
            if (deeper && weight * k >= min_weight) send_reflected(k);
            return out;
        }
        const Split split =
            split_at(media, s.object, m, s.entering, ray.direction, s.normal, settings_.fresnel);
        ++c.fresnel_terms;
        if (!split.transmitted) ++c.total_internal_reflections;
        const float tau = m.transparency;
        const float reflected_share = (1.0f - tau) * k + tau * split.reflectance;
        const float transmitted_share = tau * (1.0f - split.reflectance);
        out.own = vec3(0.0f);
        if (tau < 1.0f) out.own = (1.0f - tau) * (1.0f - k) * local_light(s, c, found);
        if (deeper && reflected_share > 0.0f && weight * reflected_share >= min_weight)
            send_reflected(reflected_share);
        if (split.transmitted && deeper && transmitted_share > 0.0f &&
            weight * transmitted_share >= min_weight) {
            const vec3 t = *split.transmitted;
            ++c.refraction_rays[static_cast<std::size_t>(depth + 1)];
            out.next[out.count++] = {{offset_ray_origin(s.point, s.error, s.normal, t), t},
                                     weight * transmitted_share,
                                     transmitted_share,
                                     true};
            out.beyond = media.crossed(s.object, m.refractive_index, s.entering, m.absorption);
        }
        return out;
    }

    // Chapter 09's local_light: direct_light_through_glass in a scene with glass, else chapter
    // 06's direct_light; only the shadow query is Embree's (through_to_light).
    vec3 local_light(const Surface& s, Counters& c, std::vector<int>& found) const
    {
        vec3 light = ambient_term(s.material);
        const vec3 origin = shadow_origin(s);
        for (const PointLight& l : scene_.lights) {
            ShadowRay shadow;
            if (!shadow_ray_toward(s, origin, l, shadow)) continue;
            ++c.shadow_rays;
            const vec3 through = through_to_light(shadow, c, found);
            if (through == vec3(0.0f)) continue;
            // through is exactly 1 with nothing in the way: the same sum as direct_light's
            light += through * diffuse_and_specular(s.material, l.intensity, shadow.ray.direction,
                                                    s.normal, s.to_eye);
        }
        return light;
    }

    // The context of a shadow ray through glass: Embree passes the filter callback a pointer to
    // its first member, which leads back to the rest.
    struct ShadowSearch {
        RTCIntersectContext context;
        const EmbreeGlassRenderer* renderer;
        std::vector<int>* found;
    };

    // Every hit Embree finds along a shadow ray: its object noted once (a sphere's near and far
    // sides both come here); a transparent one turned down so the search goes on, an opaque one
    // kept, which ends it: the light is blocked whatever else is on the way.
    static void note_blocker(const RTCFilterFunctionNArguments* args)
    {
        const auto* search = reinterpret_cast<const ShadowSearch*>(args->context);
        const Scene& scene = search->renderer->scene_;
        for (unsigned i = 0; i < args->N; ++i) {
            if (args->valid[i] != -1) continue;
            const int object = search->renderer->embree_.object(
                RTCHitN_geomID(args->hit, args->N, i), RTCHitN_primID(args->hit, args->N, i));
            std::vector<int>& found = *search->found;
            if (std::find(found.begin(), found.end(), object) == found.end())
                found.push_back(object);
            if (scene.objects[static_cast<std::size_t>(object)].material.transparency > 0.0f)
                args->valid[i] = 0;
        }
    }

    // What reaches the light along a shadow ray: chapter 09's transmittance (with glass) or
    // chapter 06's occluded (without). Transmittance multiplies every object's share_through,
    // and an object off the ray gives exactly 1, so it needs only the objects on it: one
    // rtcOccluded1 whose filter (note_blocker) lists them, rather than an rtcIntersect1 per
    // object stepping past each hit (two per glass sphere, its near and far side). Then
    // chapter 09's share_through for each, in scene order as chapter 09 multiplies them, so the
    // product is its own to the bit; share_through tests the object again, and has the last
    // word on whether it is in the way. An opaque blocker ends Embree's search early: if
    // share_through then finds it off the ray (a graze within rounding), objects beyond it are
    // missed, a pixel's difference at most.
    vec3 through_to_light(const ShadowRay& shadow, Counters& c, std::vector<int>& found) const
    {
        ShadowSearch search{{}, this, &found};
        rtcInitIntersectContext(&search.context);
        if (settings_.glass_shadows) search.context.filter = note_blocker;
        RTCRay r{};
        set_ray(r, shadow.ray, shadow.distance);
        found.clear();
        rtcOccluded1(embree_.get(), &search.context, &r);
        if (!settings_.glass_shadows) {          // chapter 06's: the first blocker is enough
            const bool blocked = r.tfar < 0.0f;  // -inf: occluded
            c.hits += blocked;
            return vec3(blocked ? 0.0f : 1.0f);
        }
        std::sort(found.begin(), found.end());
        vec3 through(1.0f);
        for (int object : found) {
            const Object& o = scene_.objects[static_cast<std::size_t>(object)];
            through *= std::visit(
                [&](const auto& shape) {
                    return share_through(shape, o.material, shadow.ray, shadow.distance);
                },
                o.shape);
            if (through == vec3(0.0f)) break;
        }
        c.hits += through != vec3(1.0f);
        return through;
    }

    // Breadth first over a block of rows: embree_glass_block.hpp, which callers include.
    void trace_block16(int first_row, int end_row, Image& image, Counters& c) const;

    const Scene& scene_;
    Camera camera_;
    DirectionTable table_;
    SrgbTable srgb_;
    EmbreeScene embree_;
    GlassSettings settings_;
};

}  // namespace raystep::bench
