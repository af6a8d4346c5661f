// The same scenes and chapter 07's shading (common/shading/surface.hpp,
// common/shading/phong.hpp, the reflection rule of chapter 07's trace()) with Intel Embree 3 finding
// the hits: rays one at a time (rtcIntersect1 / rtcOccluded1) or sixteen at a time
// (rtcIntersect16 / rtcOccluded16), shading lane by lane. And the primary rays' closest hits
// alone, for the bench's intersection-only rows.
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "chapters/07_reflections/reflections.hpp"
#include "chapters/10_fast/bench/embree_scene.hpp"
#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/shading/phong.hpp"
#include "common/shading/shadows.hpp"
#include "common/shading/surface.hpp"

namespace raystep::bench {

class EmbreeRenderer {
public:
    EmbreeRenderer(const Scene& scene, const Camera& camera, int max_depth)
        : scene_(scene), camera_(camera), table_(camera), embree_(scene)
    {
        trace_ = trace_settings_for(scene_, max_depth);
    }

    // rtcIntersect1 / rtcOccluded1, one ray at a time, recursive like chapter 07.
    void render1(Image& image, Counters& counters, int threads, bool pin) const
    {
        parallel_rows(camera_.height, threads, pin, counters, [&](int y, Counters& c) {
            for (int x = 0; x < camera_.width; ++x) {
                ++c.primary_rays;
                image.set(x, y, srgb_.display(trace1({camera_.eye, table_.at(x, y)}, 0, 1.0f, c)));
            }
        });
    }

    // rtcIntersect16 / rtcOccluded16: 16 pixels of a row per packet, level by level.
    void render16(Image& image, Counters& counters, int threads, bool pin) const
    {
        parallel_rows(camera_.height, threads, pin, counters, [&](int y, Counters& c) {
            for (int x0 = 0; x0 < camera_.width; x0 += 16) trace16(x0, y, image, c);
        });
    }

    // The primary rays' closest hits, nothing else: rtcIntersect1, or rtcIntersect16 when `packets`.
    void primary_hits(Counters& counters, int threads, bool pin, bool packets) const
    {
        parallel_rows(camera_.height, threads, pin, counters, [&](int y, Counters& c) {
            RTCIntersectContext context;
            for (int x0 = 0; x0 < camera_.width; x0 += 16) {
                const int lanes = std::min(16, camera_.width - x0);
                c.primary_rays += static_cast<std::uint64_t>(lanes);
                if (!packets) {
                    for (int l = 0; l < lanes; ++l) {
                        rtcInitIntersectContext(&context);
                        RTCRayHit rh{};
                        set_ray(rh.ray, {camera_.eye, table_.at(x0 + l, y)}, INFINITY);
                        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                        rtcIntersect1(embree_.get(), &context, &rh);
                        c.hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
                    }
                    continue;
                }
                alignas(64) RTCRayHit16 rh;
                alignas(64) int valid[16];
                for (int l = 0; l < 16; ++l) {
                    valid[l] = l < lanes ? -1 : 0;
                    set_lane(rh.ray, l, {camera_.eye, table_.at(std::min(x0 + l, camera_.width - 1), y)}, INFINITY);
                    rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
                }
                rtcInitIntersectContext(&context);
                context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
                rtcIntersect16(valid, embree_.get(), &context, &rh);
                for (int l = 0; l < lanes; ++l) c.hits += rh.hit.geomID[l] != RTC_INVALID_GEOMETRY_ID;
            }
        });
    }

private:
    static constexpr int kLevels = kMaxDepthLimit + 1;

    // A sphere hit as chapter 07 sees it: the one surface record (common/shading/surface.hpp).
    Surface surface(const Ray& ray, float t, unsigned sphere) const
    {
        return surface_at(scene_, ray, Hit{t, static_cast<int>(sphere)});
    }

    bool reflects(float k, float weight, int depth) const
    {
        return k > 0.0f && depth < trace_.max_depth && weight * k >= trace_.min_weight;
    }

    static vec3 kept(const vec3& local, float k) { return k == 0.0f ? local : (1.0f - k) * local; }

    vec3 trace1(const Ray& ray, int depth, float weight, Counters& c) const
    {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        RTCRayHit rh{};
        set_ray(rh.ray, ray, INFINITY);
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(embree_.get(), &context, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return scene_.background;
        ++c.hits;
        const Surface s = surface(ray, rh.ray.tfar, rh.hit.primID);
        vec3 local = ambient_term(s.material);
        const vec3 origin = shadow_origin(s);
        for (const PointLight& light : scene_.lights) {
            ShadowRay shadow_r;
            if (!shadow_ray_toward(s, origin, light, shadow_r)) continue;
            ++c.shadow_rays;
            RTCRay shadow{};
            set_ray(shadow, shadow_r.ray, shadow_r.distance);
            rtcOccluded1(embree_.get(), &context, &shadow);
            if (shadow.tfar < 0.0f) {  // -inf: occluded
                ++c.hits;
                continue;
            }
            local += diffuse_and_specular(s.material, light.intensity, shadow_r.ray.direction, s.normal, s.to_eye);
        }
        const float k = s.material.reflectivity;
        if (!reflects(k, weight, depth)) return kept(local, k);
        ++c.reflection_rays;
        const vec3 r = glm::reflect(ray.direction, s.normal);
        return kept(local, k) + k * trace1({offset_ray_origin(s.point, s.error, s.normal, r), r}, depth + 1, weight * k, c);
    }

    void trace16(int x0, int y, Image& image, Counters& c) const;

    const Scene& scene_;
    Camera camera_;
    DirectionTable table_;
    SrgbTable srgb_;
    EmbreeScene embree_;
    TraceSettings trace_;
};

inline void EmbreeRenderer::trace16(int x0, int y, Image& image, Counters& c) const
{
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    Ray rays[16];
    vec3 local[kLevels][16];
    float mirror[kLevels][16];
    int levels[16] = {};
    float weight[16];
    bool going[16];
    for (int l = 0; l < 16; ++l) {
        weight[l] = 1.0f;
        going[l] = x0 + l < camera_.width;
        if (going[l]) {
            rays[l] = {camera_.eye, table_.at(x0 + l, y)};
            ++c.primary_rays;
        }
    }
    RTCIntersectContext context;
    for (int depth = 0;; ++depth) {
        bool any = false;
        for (int l = 0; l < 16; ++l) {
            valid[l] = going[l] ? -1 : 0;
            any |= going[l];
            if (going[l])
                set_lane(rh.ray, l, rays[l], INFINITY);
            else
                set_idle_lane(rh.ray, l);
            rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
        }
        if (!any) break;
        rtcInitIntersectContext(&context);
        if (depth == 0) context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        rtcIntersect16(valid, embree_.get(), &context, &rh);
        rtcInitIntersectContext(&context);

        Surface s[16];
        vec3 origin[16];  // each lane's shadow origin, one for every light
        bool hit[16] = {};
        for (int l = 0; l < 16; ++l) {
            if (!going[l]) continue;
            levels[l] = depth + 1;
            mirror[depth][l] = 0.0f;
            if (rh.hit.geomID[l] == RTC_INVALID_GEOMETRY_ID) {
                local[depth][l] = scene_.background;
                continue;
            }
            hit[l] = true;
            ++c.hits;
            s[l] = surface(rays[l], rh.ray.tfar[l], rh.hit.primID[l]);
            origin[l] = shadow_origin(s[l]);
            local[depth][l] = ambient_term(s[l].material);
        }
        for (const PointLight& light : scene_.lights) {
            alignas(64) RTCRay16 shadow;
            vec3 to_light[16];
            bool any_lit = false;
            for (int l = 0; l < 16; ++l) {
                valid[l] = 0;
                set_idle_lane(shadow, l);
                if (!hit[l]) continue;
                ShadowRay r;
                if (!shadow_ray_toward(s[l], origin[l], light, r)) continue;
                valid[l] = -1;
                any_lit = true;
                ++c.shadow_rays;
                to_light[l] = r.ray.direction;
                set_lane(shadow, l, r.ray, r.distance);
            }
            if (!any_lit) continue;
            rtcOccluded16(valid, embree_.get(), &context, &shadow);
            for (int l = 0; l < 16; ++l) {
                if (!valid[l]) continue;
                if (shadow.tfar[l] < 0.0f) {
                    ++c.hits;
                    continue;
                }
                local[depth][l] += diffuse_and_specular(s[l].material, light.intensity, to_light[l], s[l].normal,
                                                        s[l].to_eye);
            }
        }
        for (int l = 0; l < 16; ++l) {
            const bool was = going[l];
            going[l] = false;
            if (!was || !hit[l]) continue;
            const float k = s[l].material.reflectivity;
            local[depth][l] = kept(local[depth][l], k);
            if (!reflects(k, weight[l], depth)) continue;
            going[l] = true;
            ++c.reflection_rays;
            mirror[depth][l] = k;
            weight[l] *= k;
            const vec3 w = glm::reflect(rays[l].direction, s[l].normal);
            rays[l] = {offset_ray_origin(s[l].point, s[l].error, s[l].normal, w), w};
        }
    }
    for (int l = 0; l < 16 && x0 + l < camera_.width; ++l) {
        vec3 colour = local[levels[l] - 1][l];
        for (int d = levels[l] - 2; d >= 0; --d) colour = local[d][l] + mirror[d][l] * colour;
        image.set(x0 + l, y, srgb_.display(colour));
    }
}

}  // namespace raystep::bench
