// The same scenes and the same shading (chapters/08_fast/shading.hpp) with Intel Embree 3
// finding the hits: spheres as RTC_GEOMETRY_TYPE_SPHERE_POINT, rays one at a time
// (rtcIntersect1 / rtcOccluded1) or sixteen at a time (rtcIntersect16 / rtcOccluded16).
// Only the bench uses it; the tutorial itself does not depend on Embree.
#pragma once

#include <embree3/rtcore.h>
#include <pthread.h>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

#include "chapters/08_fast/scenes.hpp"
#include "chapters/08_fast/shading.hpp"
#include "common/image/srgb_table.hpp"
#include "common/camera/camera.hpp"
#include "common/scene/counters.hpp"
#include "common/camera/direction_table.hpp"
#include "common/image/image.hpp"

namespace raystep::bench {

// Rows handed out one at a time to `threads` threads (pinned to CPU i when `pin`), each with
// its own counters, summed at the end.
template <typename Row>
void parallel_rows(int height, int threads, bool pin, Counters& counters, Row&& row)
{
    std::atomic<int> next{0};
    std::vector<Counters> per(static_cast<std::size_t>(threads));
    auto work = [&](int id) {
        if (pin) {
            cpu_set_t set;
            CPU_ZERO(&set);
            const unsigned cpus = std::max(1u, std::thread::hardware_concurrency());
            CPU_SET(static_cast<unsigned>(id) % cpus, &set);
            pthread_setaffinity_np(pthread_self(), sizeof set, &set);
        }
        Counters c;  // on this thread's stack: no false sharing between threads
        for (int y = next.fetch_add(1); y < height; y = next.fetch_add(1)) row(y, c);
        per[static_cast<std::size_t>(id)] = c;
    };
    if (threads <= 1) {
        work(0);
    } else {
        std::vector<std::thread> pool;
        for (int i = 0; i < threads; ++i) pool.emplace_back(work, i);
        for (auto& t : pool) t.join();
    }
    for (const Counters& c : per) {
        counters.primary_rays += c.primary_rays;
        counters.shadow_rays += c.shadow_rays;
        counters.reflection_rays += c.reflection_rays;
        counters.intersection_tests += c.intersection_tests;
        counters.hits += c.hits;
    }
}

class EmbreeRenderer {
public:
    EmbreeRenderer(const SphereScene& scene, const Camera& camera)
        : scene_(scene), camera_(camera), table_(camera)
    {
        if (!scene.planes.empty())
            throw UsageError("the Embree renderer of the bench draws spheres only, not planes");
        device_ = rtcNewDevice(nullptr);
        if (!device_) throw std::runtime_error("Embree: rtcNewDevice failed");
        rtc_scene_ = rtcNewScene(device_);
        RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* points = static_cast<float*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float),
            scene.spheres.size()));
        for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
            points[4 * i + 0] = scene.spheres[i].center.x;
            points[4 * i + 1] = scene.spheres[i].center.y;
            points[4 * i + 2] = scene.spheres[i].center.z;
            points[4 * i + 3] = scene.spheres[i].radius;
        }
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(rtc_scene_, geometry);
        rtcReleaseGeometry(geometry);
        rtcCommitScene(rtc_scene_);
        if (rtcGetDeviceError(device_) != RTC_ERROR_NONE)
            throw std::runtime_error("Embree: building the scene failed");
    }
    ~EmbreeRenderer()
    {
        rtcReleaseScene(rtc_scene_);
        rtcReleaseDevice(device_);
    }
    EmbreeRenderer(const EmbreeRenderer&) = delete;
    EmbreeRenderer& operator=(const EmbreeRenderer&) = delete;

    // rtcIntersect1 / rtcOccluded1, one ray at a time, recursive like chapter 07.
    void render1(Image& image, Counters& counters, int threads, bool pin) const
    {
        parallel_rows(camera_.height, threads, pin, counters, [&](int y, Counters& c) {
            for (int x = 0; x < camera_.width; ++x) {
                ++c.primary_rays;
                const vec3 colour = trace1({camera_.eye, table_.at(x, y)}, 0, 1.0f, c);
                image.set(x, y, srgb_.display(colour));
            }
        });
    }

    // rtcIntersect16 / rtcOccluded16: 16 pixels of a row per packet, shading lane by lane.
    void render16(Image& image, Counters& counters, int threads, bool pin) const
    {
        parallel_rows(camera_.height, threads, pin, counters, [&](int y, Counters& c) {
            for (int x0 = 0; x0 < camera_.width; x0 += 16) trace16(x0, y, image, c);
        });
    }

private:
    static constexpr int kMaxLevels = 16;

    vec3 trace1(const Ray& ray, int depth, float weight, Counters& c) const
    {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        RTCRayHit rh{};
        set_ray(rh.ray, ray, INFINITY);
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(rtc_scene_, &context, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return scene_.background;
        ++c.hits;
        const std::size_t i = rh.hit.primID;
        const Material& m = scene_.materials[i];
        const shading::SurfacePoint s = shading::surface_point(ray, rh.ray.tfar, scene_.spheres[i]);
        vec3 local = ambient_term(m);
        for (const PointLight& light : scene_.lights) {
            const shading::ShadowQuery q = shading::shadow_query(s, light);
            if (!q.needs_ray) continue;
            ++c.shadow_rays;
            RTCRay shadow{};
            set_ray(shadow, {shading::offset_origin(s, q.to_light), q.to_light}, q.distance);
            rtcOccluded1(rtc_scene_, &context, &shadow);
            if (shadow.tfar < 0.0f) continue;  // -inf: occluded
            local += diffuse_and_specular(m, light.intensity, q.to_light, s.normal, s.to_eye);
        }
        const float k = m.reflectivity;
        const vec3 kept = shading::kept_light(local, k);
        if (!shading::reflects(k, weight, depth, scene_.max_depth)) return kept;
        ++c.reflection_rays;
        const vec3 r = shading::reflected_direction(ray, s);
        return shading::add_reflection(kept, k, trace1({shading::offset_origin(s, r), r}, depth + 1, weight * k, c));
    }

    void trace16(int x0, int y, Image& image, Counters& c) const
    {
        alignas(64) RTCRayHit16 rh;
        alignas(64) int valid[16];
        Ray rays[16];
        vec3 local[kMaxLevels][16];
        float mirror[kMaxLevels][16];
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
        const int max_depth = std::min(scene_.max_depth, kMaxLevels - 1);
        RTCIntersectContext context;
        for (int depth = 0;; ++depth) {
            bool any = false;
            for (int l = 0; l < 16; ++l) {
                valid[l] = going[l] ? -1 : 0;
                any |= going[l];
                if (going[l]) set_lane(rh.ray, l, rays[l], INFINITY);
                rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
            }
            if (!any) break;
            rtcInitIntersectContext(&context);
            if (depth == 0) context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
            rtcIntersect16(valid, rtc_scene_, &context, &rh);
            rtcInitIntersectContext(&context);

            shading::SurfacePoint s[16];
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
                const std::size_t i = rh.hit.primID[l];
                s[l] = shading::surface_point(rays[l], rh.ray.tfar[l], scene_.spheres[i]);
                local[depth][l] = ambient_term(scene_.materials[i]);
            }
            for (const PointLight& light : scene_.lights) {
                alignas(64) RTCRay16 shadow;
                shading::ShadowQuery q[16];
                bool any_lit = false;
                for (int l = 0; l < 16; ++l) {
                    valid[l] = 0;
                    if (!hit[l]) continue;
                    q[l] = shading::shadow_query(s[l], light);
                    if (!q[l].needs_ray) continue;
                    valid[l] = -1;
                    any_lit = true;
                    ++c.shadow_rays;
                    set_lane(shadow, l, {shading::offset_origin(s[l], q[l].to_light), q[l].to_light}, q[l].distance);
                }
                if (!any_lit) continue;
                rtcOccluded16(valid, rtc_scene_, &context, &shadow);
                for (int l = 0; l < 16; ++l) {
                    if (!valid[l] || shadow.tfar[l] < 0.0f) continue;
                    const Material& m = scene_.materials[rh.hit.primID[l]];
                    local[depth][l] += diffuse_and_specular(m, light.intensity, q[l].to_light,
                                                            s[l].normal, s[l].to_eye);
                }
            }
            for (int l = 0; l < 16; ++l) {
                const bool was = going[l];
                going[l] = false;
                if (!was || !hit[l]) continue;
                const float r = scene_.materials[rh.hit.primID[l]].reflectivity;
                local[depth][l] = shading::kept_light(local[depth][l], r);
                if (!shading::reflects(r, weight[l], depth, max_depth)) continue;
                going[l] = true;
                ++c.reflection_rays;
                mirror[depth][l] = r;
                weight[l] *= r;
                const vec3 w = shading::reflected_direction(rays[l], s[l]);
                rays[l] = {shading::offset_origin(s[l], w), w};
            }
        }
        for (int l = 0; l < 16 && x0 + l < camera_.width; ++l) {
            vec3 colour = local[levels[l] - 1][l];
            for (int d = levels[l] - 2; d >= 0; --d)
                colour = shading::add_reflection(local[d][l], mirror[d][l], colour);
            image.set(x0 + l, y, srgb_.display(colour));
        }
    }

    static void set_ray(RTCRay& r, const Ray& ray, float tfar)
    {
        r.org_x = ray.origin.x;
        r.org_y = ray.origin.y;
        r.org_z = ray.origin.z;
        r.tnear = 0.0f;
        r.dir_x = ray.direction.x;
        r.dir_y = ray.direction.y;
        r.dir_z = ray.direction.z;
        r.time = 0.0f;
        r.tfar = tfar;
        r.mask = 0xffffffffu;
        r.id = 0;
        r.flags = 0;
    }

    template <typename Ray16>
    static void set_lane(Ray16& r, int l, const Ray& ray, float tfar)
    {
        r.org_x[l] = ray.origin.x;
        r.org_y[l] = ray.origin.y;
        r.org_z[l] = ray.origin.z;
        r.tnear[l] = 0.0f;
        r.dir_x[l] = ray.direction.x;
        r.dir_y[l] = ray.direction.y;
        r.dir_z[l] = ray.direction.z;
        r.time[l] = 0.0f;
        r.tfar[l] = tfar;
        r.mask[l] = 0xffffffffu;
        r.id[l] = 0;
        r.flags[l] = 0;
    }

    const SphereScene& scene_;
    Camera camera_;
    DirectionTable table_;
    SrgbTable srgb_;
    RTCDevice device_ = nullptr;
    RTCScene rtc_scene_ = nullptr;
};

}  // namespace raystep::bench
