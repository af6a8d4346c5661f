// Chapter 08: the fast path. Sixteen rays at a time against spheres stored as structure of
// arrays, the robust intersection in SIMD, the square root skipped when no lane can hit, the
// direction table for primary rays, rows spread over std::threads, and a kernel chosen from
// the scene (shadows only with lights, reflections only with mirrors, a BVH only above the
// crossover). Shading is the scalar contract code (shading.hpp), lane by lane, so an image
// matches chapter 07's (chapter07.hpp). docs/08-fast.md walks through this file.
#pragma once

#include <pthread.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "chapters/08_fast/bvh.hpp"
#include "chapters/08_fast/scenes.hpp"
#include "chapters/08_fast/shading.hpp"
#include "chapters/08_fast/simd.hpp"
#include "common/image/srgb_table.hpp"
#include "common/camera/camera.hpp"
#include "common/scene/counters.hpp"
#include "common/image/image.hpp"

namespace raystep::fast {

using simd::floatv;
using simd::kLanes;
using simd::maskv;

// Measured with `08_fast --crossover` (docs/08-fast.md, "Brute force or a BVH"): brute force
// wins up to 9 spheres, the two are even at 17, the BVH wins from 25; above this many it is used.
inline constexpr int kBvhCrossover = 20;

// ---- The scene as the kernels read it: structure of arrays.
//! region soa
struct SphereSoA {
    std::vector<float> cx, cy, cz, radius;
    std::vector<int> index;  // which scene sphere (the BVH stores them in leaf order)

    void push(const Sphere& s, int i)
    {
        cx.push_back(s.center.x);
        cy.push_back(s.center.y);
        cz.push_back(s.center.z);
        radius.push_back(s.radius);
        index.push_back(i);
    }
    int size() const { return static_cast<int>(cx.size()); }
};
//! endregion

// ---- Sixteen rays.
struct Packet {
    floatv ox, oy, oz, dx, dy, dz;
    floatv a;          // d.d, per ray
    maskv valid;       // the ray has a usable direction (robust intersection's first test)
    floatv ix, iy, iz; // 1/d, with zero components nudged (box tests)

    // d.d and the validity test always; the inverse directions only for a BVH's boxes.
    template <bool kBoxes = true>
    void finish()
    {
        a = (dx * dx + dy * dy) + dz * dz;  // glm::dot's order, so the bits match
        valid = (a > 0.0f) & simd::is_finite(a);
        if constexpr (kBoxes) {
            const floatv tiny = simd::splat(1e-30f);
            ix = 1.0f / simd::select(dx == 0.0f, tiny, dx);
            iy = 1.0f / simd::select(dy == 0.0f, tiny, dy);
            iz = 1.0f / simd::select(dz == 0.0f, tiny, dz);
        }
    }
};

struct LaneHits {
    maskv hit;
    floatv t;
};

// Sixteen 3-vectors, and the few GLM operations the shading uses, each in GLM's own order
// (glm::dot is (x + y) + z, normalize is v * (1 / sqrt(v.v)), reflect is i - n (n.i) 2), so
// every lane gets the bits the scalar contract code gets.
struct V3 {
    floatv x, y, z;
};
inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(const V3& a, const V3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline V3 operator*(const V3& a, floatv k) { return {a.x * k, a.y * k, a.z * k}; }
inline V3 operator*(floatv k, const V3& a) { return {k * a.x, k * a.y, k * a.z}; }
inline V3 operator-(const V3& a) { return {-a.x, -a.y, -a.z}; }
inline floatv dot(const V3& a, const V3& b) { return (a.x * b.x + a.y * b.y) + a.z * b.z; }
inline V3 splat(const vec3& v) { return {simd::splat(v.x), simd::splat(v.y), simd::splat(v.z)}; }
inline V3 select(maskv m, const V3& a, const V3& b)
{
    return {simd::select(m, a.x, b.x), simd::select(m, a.y, b.y), simd::select(m, a.z, b.z)};
}
inline floatv abs(floatv v) { return simd::from_bits(simd::bits(v) & simd::splat_mask(0x7fffffff)); }
inline V3 abs(const V3& v) { return {abs(v.x), abs(v.y), abs(v.z)}; }

// shading::next_float_up / next_float_down, lane by lane.
inline floatv next_float_up(floatv v)
{
    const floatv v0 = simd::select(v == 0.0f, simd::splat(0.0f), v);
    const maskv b = simd::bits(v0);
    const floatv up = simd::from_bits(simd::select(v0 >= 0.0f, simd::add_to_bits(b, 1), simd::add_to_bits(b, -1)));
    return simd::select(v == INFINITY, v, up);
}
inline floatv next_float_down(floatv v)
{
    const floatv v0 = simd::select(v == 0.0f, simd::splat(-0.0f), v);
    const maskv b = simd::bits(v0);
    const floatv down = simd::from_bits(simd::select(v0 <= 0.0f, simd::add_to_bits(b, 1), simd::add_to_bits(b, -1)));
    return simd::select(v == -INFINITY, v, down);
}

inline V3 normalize(const V3& v) { return v * (1.0f / simd::sqrt(dot(v, v))); }
inline V3 reflect(const V3& i, const V3& n) { return i - n * dot(n, i) * simd::splat(2.0f); }

// shading::offset_origin for 16 lanes.
inline V3 offset_origin(const V3& p, const V3& error, const V3& n, const V3& w)
{
    const floatv d = dot(abs(n), error);
    V3 offset = d * n;
    offset = select(dot(w, n) < 0.0f, -offset, offset);
    const V3 o = p + offset;
    auto step = [](floatv coordinate, floatv off) {
        return simd::select(off > 0.0f, next_float_up(coordinate),
                            simd::select(off < 0.0f, next_float_down(coordinate), coordinate));
    };
    return {step(o.x, offset.x), step(o.y, offset.y), step(o.z, offset.z)};
}

// The robust intersection (common/shapes/sphere_robust.hpp) for 16 rays and one sphere, the same
// operations in the same order, so each lane's t has the scalar function's bits.
//! region intersect_lanes
template <bool kSkipSqrt>
inline LaneHits intersect_lanes(const Packet& p, float cx, float cy, float cz, float radius,
                                maskv live)
{
    const floatv fx = p.ox - cx, fy = p.oy - cy, fz = p.oz - cz;
    const float r2 = radius * radius;
    if constexpr (kSkipSqrt) {
        // A cheap, conservative look first, without a division: the ray's squared distance
        // from the centre, |f x d|^2 / a, against r^2 with a margin far above both forms'
        // rounding (a few 2^-24 of |f|^2). No lane within reach: no division, no sqrt.
        const floatv ux = fy * p.dz - fz * p.dy, uy = fz * p.dx - fx * p.dz, uz = fx * p.dy - fy * p.dx;
        const floatv ff = (fx * fx + fy * fy) + fz * fz;
        const floatv reach = p.a * (r2 + 1e-5f * ff);
        if (!simd::any(live & p.valid & (((ux * ux + uy * uy) + uz * uz) <= reach)))
            return {simd::splat_mask(0), simd::splat(0.0f)};
    }
    const floatv b_half = (fx * p.dx + fy * p.dy) + fz * p.dz;
    const floatv s = b_half / p.a;
    const floatv px = fx - s * p.dx, py = fy - s * p.dy, pz = fz - s * p.dz;
    const floatv discriminant = p.a * (r2 - ((px * px + py * py) + pz * pz));
    const maskv can_hit = live & p.valid & (discriminant >= 0.0f);
    if (kSkipSqrt && !simd::any(can_hit)) return {can_hit, discriminant};  // no lane: no sqrt

    const floatv q = -(b_half + simd::copysign(simd::sqrt(discriminant), b_half));
    const floatv c = ((fx * fx + fy * fy) + fz * fz) - r2;
    const floatv t0 = c / q;
    const floatv t1 = q / p.a;
    const floatv t_near = simd::std_min(t0, t1), t_far = simd::std_max(t0, t1);
    const maskv near_ok = (t_near > 0.0f) & simd::is_finite(t_near);
    const maskv far_ok = (t_far > 0.0f) & simd::is_finite(t_far);
    return {can_hit & (q != 0.0f) & (near_ok | far_ok), simd::select(near_ok, t_near, t_far)};
}
//! endregion

// common/shapes/plane_intersect.hpp's intersect_plane for 16 rays and one plane, in its order.
inline LaneHits intersect_plane_lanes(const Packet& p, const Plane& plane, maskv live)
{
    const floatv denominator = (p.dx * plane.normal.x + p.dy * plane.normal.y) + p.dz * plane.normal.z;
    const floatv qx = plane.point.x - p.ox, qy = plane.point.y - p.oy, qz = plane.point.z - p.oz;
    const floatv t = ((qx * plane.normal.x + qy * plane.normal.y) + qz * plane.normal.z) / denominator;
    return {live & (denominator != 0.0f) & (t > 0.0f) & simd::is_finite(t), t};
}

// The slab test for a node's box: which live lanes enter it before `t_max`.
inline maskv enters_box(const Packet& p, const BvhNode& n, floatv t_max, maskv live)
{
    const floatv x0 = (n.lo.x - p.ox) * p.ix, x1 = (n.hi.x - p.ox) * p.ix;
    const floatv y0 = (n.lo.y - p.oy) * p.iy, y1 = (n.hi.y - p.oy) * p.iy;
    const floatv z0 = (n.lo.z - p.oz) * p.iz, z1 = (n.hi.z - p.oz) * p.iz;
    using simd::std_max, simd::std_min;
    const floatv t_in = std_max(std_max(std_min(x0, x1), std_min(y0, y1)), std_min(z0, z1));
    const floatv t_out = std_min(std_min(std_max(x0, x1), std_max(y0, y1)), std_max(z0, z1));
    return live & (t_in <= t_out) & (t_out >= 0.0f) & (t_in <= t_max);
}

// ---- What a kernel leaves out, decided from the scene before rendering.
struct Kernel {
    bool shadows = true;      // the scene has lights
    bool reflections = true;  // some material shading::reflects, and max_depth > 0
    bool bvh = false;         // more spheres than kBvhCrossover
    bool skip_sqrt = true;    // for the docs' step table: off shows what the skip gains

    std::string describe() const
    {
        std::string s = bvh ? "BVH" : "brute force";
        s += shadows ? ", shadows" : ", no shadows";
        s += reflections ? ", reflections" : ", no reflections";
        if (!skip_sqrt) s += ", sqrt always";
        return s;
    }
};

enum class Accel { automatic, brute, bvh };

//! region choose_kernel
inline Kernel choose_kernel(const SphereScene& scene, Accel accel = Accel::automatic)
{
    Kernel k;
    k.shadows = !scene.lights.empty();
    auto mirror = [](const Material& m) { return m.reflectivity > 0.0f; };
    k.reflections = scene.max_depth > 0 &&
                    (std::any_of(scene.materials.begin(), scene.materials.end(), mirror) ||
                     std::any_of(scene.plane_materials.begin(), scene.plane_materials.end(), mirror));
    k.bvh = accel == Accel::bvh ||
            (accel == Accel::automatic && static_cast<int>(scene.spheres.size()) > kBvhCrossover);
    return k;
}
//! endregion

struct Settings {
    int threads = 0;  // 0: every core
    bool pin = false; // pin thread i to CPU i (the bench does)
    Accel accel = Accel::automatic;
    bool skip_sqrt = true;
    bool direction_table = true;  // off: normalize each primary direction on the spot
    bool simd_shading = true;     // off: shade lane by lane with the scalar contract code
};

// The direction table (common/camera/direction_table.hpp) as structure of arrays, each row padded to
// a whole number of packets: three loads give a packet its 16 directions.
struct DirectionTableSoA {
    int width = 0, height = 0, stride = 0;
    std::vector<float> x, y, z;

    explicit DirectionTableSoA(const Camera& camera)
        : width(camera.width), height(camera.height),
          stride((camera.width + kLanes - 1) / kLanes * kLanes)
    {
        const std::size_t n = static_cast<std::size_t>(stride) * static_cast<std::size_t>(height);
        x.assign(n, 0.0f);
        y.assign(n, 0.0f);
        z.assign(n, 1.0f);
        for (int j = 0; j < height; ++j)
            for (int i = 0; i < width; ++i) {
                const vec3 d = camera.direction(i, j);
                const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(stride) +
                                      static_cast<std::size_t>(i);
                x[k] = d.x;
                y[k] = d.y;
                z[k] = d.z;
            }
    }
    std::size_t bytes() const { return 3 * x.size() * sizeof(float); }
};

// ---- The renderer.
class Renderer {
public:
    Renderer(const SphereScene& scene, const Camera& camera, Settings settings = {})
        : scene_(scene), camera_(camera), settings_(settings), table_(camera),
          kernel_(choose_kernel(scene, settings.accel))
    {
        kernel_.skip_sqrt = settings.skip_sqrt;
        if (kernel_.bvh) {
            bvh_ = build_bvh(scene.spheres);
            for (int i : bvh_.order) soa_.push(scene.spheres[static_cast<std::size_t>(i)], i);
        } else {
            for (std::size_t i = 0; i < scene.spheres.size(); ++i)
                soa_.push(scene.spheres[i], static_cast<int>(i));
        }
        // Objects are spheres, then planes (chapter 07's numbering). Up to 16 objects, each
        // field fits one register and a permute fetches it.
        const std::size_t spheres = scene.spheres.size(), objects = spheres + scene.planes.size();
        field_stride_ = std::max<std::size_t>(objects, kLanes);
        lane_fields_.assign(static_cast<std::size_t>(Field::count) * field_stride_, 0.0f);
        for (std::size_t i = 0; i < objects; ++i) {
            const bool sphere = i < spheres;
            const Sphere sp = sphere ? scene.spheres[i] : Sphere{vec3(0.0f), 1.0f};
            const Plane pl = sphere ? Plane{vec3(0.0f), vec3(0.0f, -1.0f, 0.0f)} : scene.planes[i - spheres];
            const Material& m = sphere ? scene.materials[i] : scene.plane_materials[i - spheres];
            const float values[] = {sp.center.x, sp.center.y, sp.center.z, sp.radius,
                                    pl.normal.x, pl.normal.y, pl.normal.z, pl.point.x, pl.point.y, pl.point.z,
                                    m.colour.r, m.colour.g, m.colour.b, m.ambient, m.diffuse,
                                    m.specular, m.shininess, m.reflectivity};
            for (std::size_t f = 0; f < std::size(values); ++f)
                lane_fields_[f * field_stride_ + i] = values[f];
        }
        scene07_ = to_scene(scene);
    }

    const Kernel& kernel() const { return kernel_; }
    const Bvh& bvh() const { return bvh_; }
    std::size_t table_bytes() const { return table_.bytes(); }

    static int default_threads()
    {
        const unsigned n = std::thread::hardware_concurrency();
        return n == 0 ? 1 : static_cast<int>(n);
    }

    void render(Image& image, Counters& counters) const
    {
        // One function per kernel, chosen once per frame: the inner loops carry no test for
        // what the scene lacks.
        const int choice = (kernel_.shadows ? 1 : 0) | (kernel_.reflections ? 2 : 0) |
                           (kernel_.bvh ? 4 : 0) | (kernel_.skip_sqrt ? 8 : 0);
        switch (choice) {
#define RAYSTEP_KERNEL(n) \
    case n: run<((n) & 1) != 0, ((n) & 2) != 0, ((n) & 4) != 0, ((n) & 8) != 0>(image, counters); break;
            RAYSTEP_KERNEL(0) RAYSTEP_KERNEL(1) RAYSTEP_KERNEL(2) RAYSTEP_KERNEL(3)
            RAYSTEP_KERNEL(4) RAYSTEP_KERNEL(5) RAYSTEP_KERNEL(6) RAYSTEP_KERNEL(7)
            RAYSTEP_KERNEL(8) RAYSTEP_KERNEL(9) RAYSTEP_KERNEL(10) RAYSTEP_KERNEL(11)
            RAYSTEP_KERNEL(12) RAYSTEP_KERNEL(13) RAYSTEP_KERNEL(14) RAYSTEP_KERNEL(15)
#undef RAYSTEP_KERNEL
        }
    }

private:
    static constexpr int kMaxLevels = 16;  // primary + reflections kept per lane

    template <bool kShadows, bool kMirrors, bool kBvh, bool kSkip>
    void run(Image& image, Counters& counters) const
    {
        const int threads = settings_.threads > 0 ? settings_.threads : default_threads();
        std::atomic<int> next_row{0};
        std::vector<Counters> per_thread(static_cast<std::size_t>(threads));
        // Rows are handed out one at a time; a pixel's colour depends only on its ray, so the
        // image is the same whichever thread draws which row.
        //! region rows
        auto work = [&](int id) {
            if (settings_.pin) pin_to_cpu(id);
            Counters c;  // on this thread's stack: threads never write to one cache line
            for (int y = next_row.fetch_add(1); y < camera_.height; y = next_row.fetch_add(1))
                for (int x0 = 0; x0 < camera_.width; x0 += kLanes)
                    if (settings_.simd_shading)
                        shade_packet<kShadows, kMirrors, kBvh, kSkip>(x0, y, image, c);
                    else
                        trace_packet<kShadows, kMirrors, kBvh, kSkip>(x0, y, image, c);
            per_thread[static_cast<std::size_t>(id)] = c;
        };
        if (threads == 1) {
            work(0);
        } else {
            std::vector<std::thread> pool;
            pool.reserve(static_cast<std::size_t>(threads));
            for (int i = 0; i < threads; ++i) pool.emplace_back(work, i);
            for (std::thread& t : pool) t.join();
        }
        //! endregion
        for (const Counters& c : per_thread) {
            counters.primary_rays += c.primary_rays;
            counters.shadow_rays += c.shadow_rays;
            counters.reflection_rays += c.reflection_rays;
            counters.intersection_tests += c.intersection_tests;
            counters.hits += c.hits;
        }
    }

    static void pin_to_cpu(int id)
    {
        const int cpus = default_threads();
        cpu_set_t set;
        CPU_ZERO(&set);
        CPU_SET(static_cast<unsigned>(id % cpus), &set);
        pthread_setaffinity_np(pthread_self(), sizeof set, &set);  // best effort
    }

    // ---- The closest hit of each live lane: t and the scene index of the sphere (-1: none).
    //! region closest_lanes
    template <bool kBvh, bool kSkip>
    void closest(const Packet& p, maskv live, floatv& best_t, maskv& best_i, Counters& c) const
    {
        best_t = simd::splat(INFINITY);
        best_i = simd::splat_mask(-1);
        const int live_lanes = std::popcount(simd::movemask(live));
        if constexpr (!kBvh) {
            c.intersection_tests += static_cast<std::uint64_t>(live_lanes) *
                                    static_cast<std::uint64_t>(soa_.size());
            for (int i = 0; i < soa_.size(); ++i) {
                const std::size_t k = static_cast<std::size_t>(i);
                const LaneHits h = intersect_lanes<kSkip>(p, soa_.cx[k], soa_.cy[k], soa_.cz[k],
                                                          soa_.radius[k], live);
                const maskv better = h.hit & (h.t < best_t);  // the first of equal hits stays
                best_t = simd::select(better, h.t, best_t);
                best_i = simd::select(better, simd::splat_mask(i), best_i);
            }
        } else {
            traverse(p, live, best_t, c, [&](int k, const LaneHits& h) {
                // The lowest scene index wins a tie, as in index order: the BVH's image is the
                // brute force's, bit for bit.
                const maskv idx = simd::splat_mask(soa_.index[static_cast<std::size_t>(k)]);
                const maskv better =
                    h.hit & ((h.t < best_t) | ((h.t == best_t) & (idx < best_i)));
                best_t = simd::select(better, h.t, best_t);
                best_i = simd::select(better, idx, best_i);
                return true;
            });
        }
        // Planes after the spheres, as chapter 07 numbers them: a tie keeps the sphere.
        for (std::size_t j = 0; j < scene_.planes.size(); ++j) {
            c.intersection_tests += static_cast<std::uint64_t>(live_lanes);
            const LaneHits h = intersect_plane_lanes(p, scene_.planes[j], live);
            const maskv better = h.hit & (h.t < best_t);
            best_t = simd::select(better, h.t, best_t);
            best_i = simd::select(better, simd::splat_mask(static_cast<std::int32_t>(scene_.spheres.size() + j)), best_i);
        }
    }
    //! endregion

    // Depth-first through the BVH, nearer child first (by the first live lane's direction),
    // skipping every box no live lane enters before its current t_max. `leaf` gets each
    // tested sphere's lanes and returns false to stop.
    template <typename Leaf>
    void traverse(const Packet& p, maskv live, floatv& t_max, Counters& c, Leaf&& leaf) const
    {
        int stack[64];
        int top = 0;
        stack[top++] = 0;
        const int lane = std::countr_zero(simd::movemask(live));
        const float dir[3] = {p.dx[lane], p.dy[lane], p.dz[lane]};
        while (top > 0) {
            const BvhNode& n = bvh_.nodes[static_cast<std::size_t>(stack[--top])];
            const maskv in = enters_box(p, n, t_max, live);
            if (!simd::any(in)) continue;
            if (n.count > 0) {
                c.intersection_tests += static_cast<std::uint64_t>(std::popcount(simd::movemask(in))) *
                                        static_cast<std::uint64_t>(n.count);
                for (int k = n.first; k < n.first + n.count; ++k) {
                    const std::size_t j = static_cast<std::size_t>(k);
                    const LaneHits h =
                        intersect_lanes<true>(p, soa_.cx[j], soa_.cy[j], soa_.cz[j], soa_.radius[j], in);
                    if (!leaf(k, h)) return;
                }
                continue;
            }
            const int self = static_cast<int>(&n - bvh_.nodes.data());
            const int left = self + 1, right = n.first;
            if (dir[n.axis] >= 0.0f) {  // left holds the smaller coordinates: visit it first
                stack[top++] = right;
                stack[top++] = left;
            } else {
                stack[top++] = left;
                stack[top++] = right;
            }
        }
    }

    // Which live lanes have a sphere between their origin and `distance`.
    template <bool kBvh, bool kSkip>
    maskv occluded(const Packet& p, maskv live, floatv distance, Counters& c) const
    {
        maskv blocked = simd::splat_mask(0);
        if constexpr (!kBvh) {
            for (int i = 0; i < soa_.size(); ++i) {
                const maskv open = live & ~blocked;
                if (!simd::any(open)) break;
                c.intersection_tests += static_cast<std::uint64_t>(std::popcount(simd::movemask(open)));
                const std::size_t k = static_cast<std::size_t>(i);
                const LaneHits h = intersect_lanes<kSkip>(p, soa_.cx[k], soa_.cy[k], soa_.cz[k],
                                                          soa_.radius[k], open);
                blocked |= h.hit & (h.t < distance);
            }
        } else {
            floatv t_max = distance;
            traverse(p, live, t_max, c, [&](int, const LaneHits& h) {
                blocked |= h.hit & (h.t < distance);
                t_max = simd::select(blocked, simd::splat(-1.0f), t_max);  // done lanes enter no box
                return simd::any(live & ~blocked);
            });
        }
        for (const Plane& plane : scene_.planes) {
            const maskv open = live & ~blocked;
            if (!simd::any(open)) break;
            c.intersection_tests += static_cast<std::uint64_t>(std::popcount(simd::movemask(open)));
            const LaneHits h = intersect_plane_lanes(p, plane, open);
            blocked |= h.hit & (h.t < distance);
        }
        return blocked & live;
    }

    // ---- One packet of 16 pixels of row y, from x0: primary rays, then per level the
    // shadow rays and the reflection rays of the lanes still going, then the colours combined
    // from the deepest level up, exactly as the recursion combines them.
    //! region trace_packet
    template <bool kShadows, bool kMirrors, bool kBvh, bool kSkip>
    void trace_packet(int x0, int y, Image& image, Counters& c) const
    {
        Packet p;
        const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(table_.stride) +
                                static_cast<std::size_t>(x0);
        std::uint32_t going = 0;  // lanes whose ray is still being traced
        for (int l = 0; l < kLanes; ++l) {
            vec3 d(0.0f, 0.0f, 1.0f);
            if (x0 + l < camera_.width) {
                going |= 1u << l;
                d = settings_.direction_table
                        ? vec3(table_.x[row + static_cast<std::size_t>(l)],
                               table_.y[row + static_cast<std::size_t>(l)],
                               table_.z[row + static_cast<std::size_t>(l)])
                        : camera_.direction(x0 + l, y);
            }
            p.dx[l] = d.x;
            p.dy[l] = d.y;
            p.dz[l] = d.z;
        }
        p.ox = simd::splat(camera_.eye.x);
        p.oy = simd::splat(camera_.eye.y);
        p.oz = simd::splat(camera_.eye.z);
        c.primary_rays += static_cast<std::uint64_t>(std::popcount(going));

        vec3 local[kMaxLevels][kLanes];  // what each level keeps of its own light
        float mirror[kMaxLevels][kLanes];  // k where a reflection ray was traced, else 0
        int levels[kLanes] = {};
        float weight[kLanes];
        for (float& w : weight) w = 1.0f;
        const int max_depth = std::min(scene_.max_depth, kMaxLevels - 1);

        for (int depth = 0; going != 0; ++depth) {
            p.template finish<kBvh>();
            const maskv live = lanes_mask(going);
            floatv best_t;
            maskv best_i;
            closest<kBvh, kSkip>(p, live, best_t, best_i, c);

            shading::SurfacePoint s[kLanes];
            Material mat[kLanes];
            std::uint32_t hit = 0;
            for (std::uint32_t m = going; m != 0; m &= m - 1) {
                const int l = std::countr_zero(m);
                levels[l] = depth + 1;
                mirror[depth][l] = 0.0f;
                if (best_i[l] < 0) {
                    local[depth][l] = scene_.background;
                    continue;
                }
                hit |= 1u << l;
                s[l] = shading::surface_point(scene07_, best_i[l], lane_ray(p, l), best_t[l], mat[l]);
                local[depth][l] = ambient_term(mat[l]);
            }
            c.hits += static_cast<std::uint64_t>(std::popcount(hit));

            if constexpr (kShadows) {
                for (const PointLight& light : scene_.lights) {
                    Packet shadow;
                    floatv distance = simd::splat(0.0f);
                    vec3 to_light[kLanes];
                    std::uint32_t lit = 0;  // lanes that face the light: they get a shadow ray
                    for (int l = 0; l < kLanes; ++l) {
                        vec3 o(0.0f), d(0.0f, 0.0f, 1.0f);
                        if ((hit >> l) & 1u) {
                            const shading::ShadowQuery q = shading::shadow_query(s[l], light);
                            if (q.needs_ray) {
                                lit |= 1u << l;
                                o = shading::offset_origin(s[l], q.to_light);
                                d = q.to_light;
                                distance[l] = q.distance;
                                to_light[l] = q.to_light;
                            }
                        }
                        set_lane(shadow, l, o, d);
                    }
                    if (lit == 0) continue;
                    c.shadow_rays += static_cast<std::uint64_t>(std::popcount(lit));
                    shadow.template finish<kBvh>();
                    const std::uint32_t blocked =
                        simd::movemask(occluded<kBvh, kSkip>(shadow, lanes_mask(lit), distance, c));
                    for (std::uint32_t m = lit & ~blocked; m != 0; m &= m - 1) {
                        const int l = std::countr_zero(m);
                        local[depth][l] += diffuse_and_specular(mat[l], light.intensity, to_light[l],
                                                                s[l].normal, s[l].to_eye);
                    }
                }
            }

            for (std::uint32_t m = hit; m != 0; m &= m - 1) {
                const int l = std::countr_zero(m);
                const float k = mat[l].reflectivity;
                local[depth][l] = shading::kept_light(local[depth][l], k);
            }
            going = 0;
            if constexpr (kMirrors) {
                Packet next{};
                for (int l = 0; l < kLanes; ++l) {
                    vec3 o(0.0f), d(0.0f, 0.0f, 1.0f);
                    if ((hit >> l) & 1u) {
                        const float r = mat[l].reflectivity;
                        if (shading::reflects(r, weight[l], depth, max_depth)) {
                            going |= 1u << l;
                            mirror[depth][l] = r;
                            weight[l] *= r;
                            d = shading::reflected_direction(lane_ray(p, l), s[l]);
                            o = shading::offset_origin(s[l], d);
                        }
                    }
                    set_lane(next, l, o, d);
                }
                c.reflection_rays += static_cast<std::uint64_t>(std::popcount(going));
                p = next;
            }
        }

        for (int l = 0; l < kLanes && x0 + l < camera_.width; ++l) {
            vec3 colour = local[levels[l] - 1][l];
            for (int d = levels[l] - 2; d >= 0; --d)
                colour = shading::add_reflection(local[d][l], mirror[d][l], colour);
            image.set(x0 + l, y, srgb_.display(colour));
        }
    }
    //! endregion


    // ---- The same packet with the shading in SIMD as well: hit points, normals, shadow and
    // reflection rays and the Phong sums for 16 lanes at once; only pow stays per lane.
    //! region shade_packet
    template <bool kShadows, bool kMirrors, bool kBvh, bool kSkip>
    void shade_packet(int x0, int y, Image& image, Counters& c) const
    {
        Packet p;
        const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(table_.stride) +
                                static_cast<std::size_t>(x0);
        const int lanes = std::min(kLanes, camera_.width - x0);
        std::uint32_t going = lanes == kLanes ? 0xffffu : (1u << lanes) - 1u;
        if (settings_.direction_table) {
            std::memcpy(&p.dx, &table_.x[row], sizeof p.dx);  // padded rows: always 16 entries
            std::memcpy(&p.dy, &table_.y[row], sizeof p.dy);
            std::memcpy(&p.dz, &table_.z[row], sizeof p.dz);
        } else {
            for (int l = 0; l < kLanes; ++l) {
                const vec3 d = x0 + l < camera_.width ? camera_.direction(x0 + l, y) : vec3(0, 0, 1);
                p.dx[l] = d.x;
                p.dy[l] = d.y;
                p.dz[l] = d.z;
            }
        }
        p.ox = simd::splat(camera_.eye.x);
        p.oy = simd::splat(camera_.eye.y);
        p.oz = simd::splat(camera_.eye.z);
        c.primary_rays += static_cast<std::uint64_t>(std::popcount(going));

        V3 local[kMaxLevels]{};
        floatv mirror[kMaxLevels];
        maskv last_level = simd::splat_mask(0);  // per lane: the deepest level it reached
        floatv weight = simd::splat(1.0f);
        const int max_depth = std::min(scene_.max_depth, kMaxLevels - 1);
        const V3 background = splat(scene_.background);
        int depth = 0;
        for (; going != 0; ++depth) {
            p.template finish<kBvh>();
            const maskv live = lanes_mask(going);
            floatv best_t;
            maskv best_i;
            closest<kBvh, kSkip>(p, live, best_t, best_i, c);
            const maskv hit = live & (best_i >= 0);
            const std::uint32_t hit_bits = simd::movemask(hit);
            c.hits += static_cast<std::uint64_t>(std::popcount(hit_bits));
            last_level = simd::select(live, simd::splat_mask(depth), last_level);
            mirror[depth] = simd::splat(0.0f);

            // Gather each lane's sphere and material (lanes that missed read sphere 0).
            const maskv which = simd::select(hit, best_i, simd::splat_mask(0));
            auto field = [&](Field f) {
                const float* table = &lane_fields_[static_cast<std::size_t>(f) * field_stride_];
                return field_stride_ == kLanes ? simd::lookup16(table, which) : simd::gather(table, which);
            };
            const V3 centre{field(Field::cx), field(Field::cy), field(Field::cz)};
            const floatv radius = field(Field::radius);
            V3 colour{field(Field::r), field(Field::g), field(Field::b)};
            const floatv ambient = field(Field::ambient), diffuse = field(Field::diffuse);
            const floatv specular = field(Field::specular), shininess = field(Field::shininess);
            const floatv reflectivity = field(Field::reflectivity);
            const V3 d{p.dx, p.dy, p.dz};
            // common/shading/ray_offset.hpp's on_sphere for 16 lanes: back onto the sphere, with the
            // error bound; then the outward normal there.
            const V3 rough = V3{p.ox, p.oy, p.oz} + d * best_t;
            V3 offset_from_centre = select(hit, rough - centre, V3{simd::splat(1.0f), {}, {}});
            offset_from_centre = offset_from_centre * (radius / simd::sqrt(dot(offset_from_centre, offset_from_centre)));
            V3 point = centre + offset_from_centre;
            V3 error = simd::splat(raystep::gamma(5)) * abs(offset_from_centre) +
                       simd::splat(raystep::gamma(1)) * abs(point);
            V3 normal = normalize(point - centre);
            if (!scene_.planes.empty()) {
                // The lanes that hit a plane: their point, error, normal, and the checker's colour.
                const maskv plane_lanes = hit & (best_i >= static_cast<std::int32_t>(scene_.spheres.size()));
                if (simd::any(plane_lanes)) {
                    const V3 n{field(Field::nx), field(Field::ny), field(Field::nz)};
                    const V3 q{field(Field::px), field(Field::py), field(Field::pz)};
                    const V3 flat = rough - dot(rough - q, n) * n;
                    point = select(plane_lanes, flat, point);
                    error = select(plane_lanes, simd::splat(raystep::gamma(7)) * ((abs(flat) + abs(rough)) + abs(q)), error);
                    normal = select(plane_lanes, n, normal);
                    for (std::uint32_t m = simd::movemask(plane_lanes); m != 0; m &= m - 1) {
                        const int l = std::countr_zero(m);
                        const std::size_t j = static_cast<std::size_t>(best_i[l]) - scene_.spheres.size();
                        const vec3 checker = checker_colour(scene_.planes[j], scene_.plane_checkers[j],
                                                      scene_.plane_materials[j].colour,
                                                      {point.x[l], point.y[l], point.z[l]});
                        colour.x[l] = checker.x;
                        colour.y[l] = checker.y;
                        colour.z[l] = checker.z;
                    }
                }
            }
            normal = select(dot(normal, d) > 0.0f, -normal, normal);
            const V3 to_eye = -d;
            V3 light_sum = colour * ambient;

            if constexpr (kShadows) {
                for (const PointLight& light : scene_.lights) {
                    const V3 towards = splat(light.position) - point;
                    const floatv distance = simd::sqrt(dot(towards, towards));
                    const V3 to_light{towards.x / distance, towards.y / distance, towards.z / distance};
                    const floatv l_dot_n = dot(to_light, normal);
                    const std::uint32_t lit = simd::movemask(hit & (l_dot_n > 0.0f));
                    if (lit == 0) continue;
                    c.shadow_rays += static_cast<std::uint64_t>(std::popcount(lit));
                    const V3 origin = offset_origin(point, error, normal, to_light);
                    Packet shadow;
                    shadow.ox = origin.x; shadow.oy = origin.y; shadow.oz = origin.z;
                    shadow.dx = to_light.x; shadow.dy = to_light.y; shadow.dz = to_light.z;
                    shadow.template finish<kBvh>();
                    const maskv open =
                        lanes_mask(lit) & ~occluded<kBvh, kSkip>(shadow, lanes_mask(lit), distance, c);
                    if (!simd::any(open)) continue;
                    const V3 intensity = splat(light.intensity);
                    V3 add = (colour * intensity) * (diffuse * l_dot_n);
                    const floatv r_dot_e = dot(reflect(-to_light, normal), to_eye);
                    floatv power = simd::splat(0.0f);
                    const maskv shiny = open & (r_dot_e > 0.0f);
                    for (std::uint32_t m = simd::movemask(shiny); m != 0; m &= m - 1) {
                        const int l = std::countr_zero(m);
                        power[l] = raystep::power(r_dot_e[l], shininess[l]);  // as common/shading/phong.hpp
                    }
                    add = select(shiny, add + intensity * (specular * power), add);
                    light_sum = select(open, light_sum + add, light_sum);
                }
            }
            // shading::kept_light: a mirror keeps (1 - k) of its own light.
            light_sum = select(reflectivity == 0.0f, light_sum,
                               (simd::splat(1.0f) - reflectivity) * light_sum);
            local[depth] = select(hit, light_sum, background);

            going = 0;
            if constexpr (kMirrors) {
                // shading::reflects() for 16 lanes: r > 0, depth below the limit, path weight kept.
                const maskv more = hit & (reflectivity > 0.0f) &
                                   ((weight * reflectivity) >= shading::kMinPathWeight);
                going = depth < max_depth ? simd::movemask(more) : 0u;
                if (going != 0) {
                    const maskv go = lanes_mask(going);
                    mirror[depth] = simd::select(go, reflectivity, mirror[depth]);
                    weight = simd::select(go, weight * reflectivity, weight);
                    const V3 r = reflect(d, normal);
                    const V3 origin = offset_origin(point, error, normal, r);
                    p.ox = origin.x; p.oy = origin.y; p.oz = origin.z;
                    p.dx = r.x; p.dy = r.y; p.dz = r.z;
                    c.reflection_rays += static_cast<std::uint64_t>(std::popcount(going));
                }
            }
        }

        // From the deepest level up: what a level kept, plus k of what its reflection saw.
        V3 colour = local[depth - 1];
        for (int level = depth - 2; level >= 0; --level) {
            const maskv deeper = last_level > level;
            colour = select(deeper, local[level] + mirror[level] * colour, local[level]);
        }
        write_pixels(x0, y, lanes, colour, image);
    }
    //! endregion

    // SrgbTable::byte for 16 lanes: clamp, bucket, one comparison. A NaN lane (a bug
    // upstream) goes the scalar way, where Image::set refuses it.
    maskv srgb_bytes(floatv v) const
    {
        const floatv c = simd::select(v < 0.0f, simd::splat(0.0f), simd::select(v > 1.0f, simd::splat(1.0f), v));
        const maskv bucket = simd::to_int(c * static_cast<float>(SrgbTable::kBuckets));
        const maskv k = simd::gather(srgb_.first_table(), bucket);
        return k - (simd::gather(srgb_.step_table(), k + 1) <= c);  // a true mask is -1
    }

    void write_pixels(int x0, int y, int lanes, const V3& colour, Image& image) const
    {
        const bool nan = simd::any(simd::is_nan(colour.x) | simd::is_nan(colour.y) | simd::is_nan(colour.z));
        if (nan || srgb_.max_span() > 1) {
            for (int l = 0; l < lanes; ++l)
                image.set(x0 + l, y, srgb_.display({colour.x[l], colour.y[l], colour.z[l]}));
            return;
        }
        const maskv r = srgb_bytes(colour.x), g = srgb_bytes(colour.y), b = srgb_bytes(colour.z);
        for (int l = 0; l < lanes; ++l)
            image.set(x0 + l, y, {srgb_.display_of_byte(r[l]), srgb_.display_of_byte(g[l]),
                                  srgb_.display_of_byte(b[l])});
    }

    // What shading gathers per lane, one array per field, in scene order.
    enum class Field { cx, cy, cz, radius, nx, ny, nz, px, py, pz, r, g, b, ambient, diffuse, specular, shininess, reflectivity, count };

    static maskv lanes_mask(std::uint32_t bits)
    {
        return simd::from_bitmask(bits);
    }

    static Ray lane_ray(const Packet& p, int l)
    {
        return {{p.ox[l], p.oy[l], p.oz[l]}, {p.dx[l], p.dy[l], p.dz[l]}};
    }

    static void set_lane(Packet& p, int l, const vec3& o, const vec3& d)
    {
        p.ox[l] = o.x;
        p.oy[l] = o.y;
        p.oz[l] = o.z;
        p.dx[l] = d.x;
        p.dy[l] = d.y;
        p.dz[l] = d.z;
    }

    const SphereScene& scene_;
    Camera camera_;
    Settings settings_;
    DirectionTableSoA table_;
    Kernel kernel_;
    Bvh bvh_;
    SphereSoA soa_;
    SrgbTable srgb_;
    std::vector<float> lane_fields_;  // Field f of object i at f * field_stride_ + i
    Scene scene07_;                   // the same scene as chapter 07 holds it (per-lane shading)
    std::size_t field_stride_ = 0;
};

}  // namespace raystep::fast
