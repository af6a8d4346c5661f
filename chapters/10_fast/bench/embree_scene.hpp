// A scene's spheres as Intel Embree 3 holds them (RTC_GEOMETRY_TYPE_SPHERE_POINT), and its
// planes when asked for (embree_planes.hpp), the ray records Embree reads, and rows spread over
// threads. Only the bench uses Embree; the tutorial itself does not depend on it.
#pragma once

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <memory>
#include <stdexcept>
#include <utility>
#include <variant>
#include <vector>

#include "chapters/10_fast/bench/embree_planes.hpp"
#include "chapters/10_fast/hit_search.hpp"
#include "chapters/10_fast/kernel.hpp"
#include "chapters/10_fast/workers.hpp"
#include "common/scene/counters.hpp"
#include "common/scene/scene.hpp"
#include "common/shell/errors.hpp"

namespace raystep::bench {

struct EmbreeSceneOptions {
    // Planes too (the glass rows); else a plane is refused: the opaque rows read a hit's
    // primID as its object, which holds only when every object is a sphere.
    bool planes = false;
    // Let a ray's context carry a filter callback (the glass rows' shadow rays): Embree checks
    // for one at every hit only in a scene built to allow it.
    bool context_filter = false;
};

class EmbreeScene {
public:
    explicit EmbreeScene(const Scene& scene, EmbreeSceneOptions options = {})
    {
        std::vector<Sphere> spheres;
        for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
            const Shape& shape = scene.objects[static_cast<std::size_t>(i)].shape;
            if (const Sphere* s = std::get_if<Sphere>(&shape)) {
                spheres.push_back(*s);
                sphere_objects_.push_back(i);
            } else if (const Plane* p = std::get_if<Plane>(&shape); p && options.planes) {
                planes_.push_back(*p);
                plane_objects_.push_back(i);
            } else {
                throw UsageError("the Embree renderer of the bench draws spheres (and planes where asked), not " +
                                 object_name(scene, i));
            }
        }
        device_ = rtcNewDevice(nullptr);
        if (!device_) throw std::runtime_error("Embree: rtcNewDevice failed");
        scene_ = rtcNewScene(device_);
        if (options.context_filter) rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
        if (!spheres.empty()) sphere_geometry_ = attach_spheres(spheres);
        if (!planes_.empty()) plane_geometry_ = attach_planes(device_, scene_, planes_);
        rtcCommitScene(scene_);
        if (rtcGetDeviceError(device_) != RTC_ERROR_NONE)
            throw std::runtime_error("Embree: building the scene failed");
    }
    ~EmbreeScene()
    {
        rtcReleaseScene(scene_);
        rtcReleaseDevice(device_);
    }
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    RTCScene get() const { return scene_; }

    // The scene object a hit belongs to (its index in Scene::objects).
    int object(unsigned geometry, unsigned primitive) const
    {
        const std::vector<int>& objects = geometry == plane_geometry_ ? plane_objects_ : sphere_objects_;
        return objects[primitive];
    }

private:
    unsigned attach_spheres(const std::vector<Sphere>& spheres)
    {
        RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* points = static_cast<float*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), spheres.size()));
        for (std::size_t i = 0; i < spheres.size(); ++i) {
            points[4 * i + 0] = spheres[i].centre.x;
            points[4 * i + 1] = spheres[i].centre.y;
            points[4 * i + 2] = spheres[i].centre.z;
            points[4 * i + 3] = spheres[i].radius;
        }
        rtcCommitGeometry(geometry);
        const unsigned id = rtcAttachGeometry(scene_, geometry);
        rtcReleaseGeometry(geometry);
        return id;
    }

    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    std::vector<Plane> planes_;  // the plane geometry's user data: filled before it is attached
    std::vector<int> sphere_objects_, plane_objects_;  // each primitive's object
    unsigned sphere_geometry_ = RTC_INVALID_GEOMETRY_ID, plane_geometry_ = RTC_INVALID_GEOMETRY_ID;
};

inline void set_ray(RTCRay& r, const Ray& ray, float tfar)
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
void set_lane(Ray16& r, int l, const Ray& ray, float tfar)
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

// A lane the valid mask leaves out still holds a well-formed ray (one unit long, from the
// origin): Debian's Embree keeps its assertions, and on a CPU without AVX-512 it traces 16
// lanes as two halves of 8 and checks every ray, masked or not, so garbage there aborts.
template <typename Ray16>
void set_idle_lane(Ray16& r, int l)
{
    set_lane(r, l, Ray{vec3(0.0f), vec3(0.0f, 0.0f, 1.0f)}, 1.0f);
}

// The kept render threads for a thread count and pinning (chapters/10_fast/workers.hpp), made
// on first use and kept to the program's end: the Embree rows start no threads per frame,
// just as 10_fast's renderer does not.
inline fast::Workers& workers_for(int threads, bool pin)
{
    static std::map<std::pair<int, bool>, std::unique_ptr<fast::Workers>> kept;
    std::unique_ptr<fast::Workers>& w = kept[{threads, pin}];
    if (!w) w = std::make_unique<fast::Workers>(threads, pin);
    return *w;
}

// Rows handed out to `threads` threads (pinned to CPU i when `pin`) in blocks of consecutive
// rows, as 10_fast hands out its glass bands (Settings::band_rows), each thread with its own
// counters, summed at the end: block(first, end, counters) draws rows first to end - 1.
template <typename Block>
void parallel_blocks(int height, int threads, bool pin, Counters& counters, Block&& block)
{
    const int rows = std::max(1, fast::Settings{}.band_rows);
    std::atomic<int> next{0};
    std::vector<Counters> per(static_cast<std::size_t>(threads));
    workers_for(threads, pin).run([&](int id) {
        Counters c;  // on this thread's stack: no false sharing between threads
        for (int first = next.fetch_add(rows); first < height; first = next.fetch_add(rows))
            block(first, std::min(first + rows, height), c);
        per[static_cast<std::size_t>(id)] = c;
    });
    for (const Counters& c : per) counters += c;
}

// The same, a row at a time: row(y, counters).
template <typename Row>
void parallel_rows(int height, int threads, bool pin, Counters& counters, Row&& row)
{
    parallel_blocks(height, threads, pin, counters, [&](int first, int end, Counters& c) {
        for (int y = first; y < end; ++y) row(y, c);
    });
}

}  // namespace raystep::bench
