// Chapter 10's renderer: packets of kLanes pixels of one row (16 or 8, simd.hpp), each traced level by level (the
// primary rays, then the reflection rays of the lanes still going), rows spread over workers,
// and the kernel's template parameters chosen from the scene and settings once per frame. A
// scene with glass goes by bands of rows instead, breadth first (glass_wavefront.hpp).
// docs/10-fast.md walks through this file and the ones it includes.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "chapters/07_reflections/reflections.hpp"
#include "chapters/10_fast/directions.hpp"
#include "chapters/10_fast/glass_lanes.hpp"
#include "chapters/10_fast/glass_wavefront.hpp"
#include "chapters/10_fast/hit_search.hpp"
#include "chapters/10_fast/kernel.hpp"
#include "chapters/10_fast/pixels.hpp"
#include "chapters/10_fast/primary_rays.hpp"
#include "chapters/10_fast/shade.hpp"
#include "chapters/10_fast/workers.hpp"
#include "common/camera/camera.hpp"
#include "common/image/image.hpp"
#include "common/scene/counters.hpp"

namespace raystep::fast {

// Calls f(std::true_type{}) or f(std::false_type{}): a run-time flag made a template argument.
template <typename F>
void with_flag(bool flag, F&& f)
{
    if (flag) f(std::true_type{});
    else f(std::false_type{});
}

class Renderer {
public:
    Renderer(const Scene& scene, const Camera& camera, Settings settings = {})
        : pixels_(settings.packed_pixels), scene_(scene), camera_(camera), settings_(settings), kernel_(choose_kernel(scene, settings)),
          trace_(trace_settings_for(scene_, std::clamp(settings.max_depth, 0, kMaxDepthLimit))),
          primary_(camera, settings.direction_table, settings.cones),
          search_(scene_, camera.eye, kernel_.bvh), shader_(scene_, settings.shading),
          glass_shader_(scene_, {settings.shading.whole_power, settings.shading.squarings_past_255, false}),
          glass_(scene_, std::clamp(settings.max_depth, 0, kMaxDepthLimit)),
          wavefront_(scene_, search_, shader_, settings.shading.rsqrt ? glass_shader_ : shader_, glass_, trace_),
          workers_(settings.threads > 0 ? settings.threads : default_threads(), settings.pin),
          scratch_(static_cast<std::size_t>(workers_.count()))
    {
        if (settings.sky_bytes) sky_ = pixels_.uniform(scene_.background);
    }
    Renderer(const Renderer&) = delete;  // the parts below hold references to scene_
    Renderer& operator=(const Renderer&) = delete;

    const Kernel& kernel() const { return kernel_; }

    // A moving camera (chapter 11): the eye and the turn from camera space to the world
    // (primary_rays.hpp). The spheres' eye terms are refreshed only when the eye moved; the
    // BVH, built over the spheres alone, stays as it is.
    void set_view(const vec3& eye, const glm::mat3& turn)
    {
        if (primary_.set_view(eye, turn)) search_.set_eye(scene_, eye);
    }

    // New camera-space directions (a jittered table: chapter 11's progressive refinement).
    void set_camera_table(DirectionTableSoA table) { primary_.set_table(std::move(table)); }

    static int default_threads() { return Workers::cpus(); }

    //! region dispatch
    // One frame; with `lanes`, how full the packets of the glass path were (added to it).
    void render(Image& image, Counters& counters, LaneTally* lanes = nullptr) const
    {
        with_flag(kernel_.bvh, [&](auto bvh) {
            with_flag(kernel_.skip_sqrt, [&](auto skip) {
                with_flag(kernel_.divide_once, [&](auto once) {
                    constexpr bool kBvh = decltype(bvh)::value, kSkip = decltype(skip)::value;
                    constexpr bool kOnce = decltype(once)::value;
                    if (kernel_.glass_packets) run_bands<kBvh, kSkip, kOnce>(image, counters, lanes);
                    else run<kBvh, kSkip, kOnce>(image, counters);
                });
            });
        });
    }
    //! endregion

    // The primary rays' closest hits and nothing else (no shading, no pixels): the kernel's
    // share of a frame, for the bench's intersection-only rows.
    void render_hits(Counters& counters) const
    {
        with_flag(kernel_.bvh, [&](auto bvh) {
            over_packets(counters, [&](int x0, int y, Counters& c) {
                const int lanes = std::min(kLanes, camera_.width - x0);
                c.primary_rays += static_cast<std::uint64_t>(lanes);
                Packet p = primary_.packet(x0, y);
                p.template finish<decltype(bvh)::value>();
                floatv t;
                intv object;
                Cone turned;
                search_.closest<decltype(bvh)::value, true, true>(p, simd::from_bitmask((1u << lanes) - 1u),
                                                                   settings_.eye_terms, t, object, c,
                                                                   primary_.cone(x0, y, turned));
            });
        });
    }

private:
    static constexpr int kLevels = kMaxDepthLimit + 1;  // the primary ray and every reflection

    template <bool kBvh, bool kSkip, bool kOnce>
    void run(Image& image, Counters& counters) const
    {
        over_packets(counters, [&](int x0, int y, Counters& c) {
            trace_packet<kBvh, kSkip, kOnce>(x0, y, image, c);
        });
    }

    // With glass in packets: bands of settings_.band_rows rows, each traced breadth first
    // in its thread's own scratch memory (kept from frame to frame).
    template <bool kBvh, bool kSkip, bool kOnce>
    void run_bands(Image& image, Counters& counters, LaneTally* lanes) const
    {
        std::atomic<int> next_row{0};
        std::vector<Counters> per_thread(static_cast<std::size_t>(workers_.count()));
        const int block = std::max(1, settings_.band_rows);
        workers_.run([&](int id) {
            Counters c;
            BandScratch& w = scratch_[static_cast<std::size_t>(id)];
            w.tally = {};
            for (int first = next_row.fetch_add(block); first < camera_.height; first = next_row.fetch_add(block))
                wavefront_.trace_band<kBvh, kSkip, kOnce>(primary_, settings_.eye_terms, pixels_, camera_.width, first,
                                                          std::min(first + block, camera_.height), image, c, w);
            per_thread[static_cast<std::size_t>(id)] = c;
        });
        for (const Counters& c : per_thread) counters += c;
        if (lanes != nullptr)
            for (const BandScratch& w : scratch_) *lanes += w.tally;
    }

    // packet(x0, y, counters) for every packet of the frame, rows handed out to the workers
    // a block of settings_.rows_per_task at a time; a pixel's colour depends only on its ray, so
    // the image is the same whichever thread draws which row.
    template <typename Packet16>
    void over_packets(Counters& counters, Packet16&& packet) const
    {
        std::atomic<int> next_row{0};
        std::vector<Counters> per_thread(static_cast<std::size_t>(workers_.count()));
        const int block = std::max(1, settings_.rows_per_task);
        //! region rows
        workers_.run([&](int id) {
            Counters c;  // on this thread's stack: threads never write to one cache line
            for (int first = next_row.fetch_add(block); first < camera_.height; first = next_row.fetch_add(block))
                for (int y = first; y < std::min(first + block, camera_.height); ++y)
                    for (int x0 = 0; x0 < camera_.width; x0 += kLanes) packet(x0, y, c);
            per_thread[static_cast<std::size_t>(id)] = c;
        });
        //! endregion
        for (const Counters& c : per_thread) counters += c;
    }

    // ---- kLanes pixels of row y from x0: per level the closest hits, their direct light and the
    // reflection rays of the lanes that go on; then the colours combined from the deepest level
    // up, as chapter 07's recursion combines them.
    //! region trace_packet
    template <bool kBvh, bool kSkip, bool kOnce>
    void trace_packet(int x0, int y, Image& image, Counters& c) const
    {
        const int lanes = std::min(kLanes, camera_.width - x0);
        std::uint32_t going = lanes == kLanes ? simd::kAllLanes : (1u << lanes) - 1u;  // lanes still traced
        c.primary_rays += static_cast<std::uint64_t>(lanes);
        Packet p = primary_.packet(x0, y);
        Cone turned;
        const Cone* cone = primary_.cone(x0, y, turned);
        V3 kept[kLevels];       // what each level keeps of its own light
        floatv mirror[kLevels]; // k where a reflection ray was traced, else 0
        intv last_level = simd::splat_int(0);
        floatv weight = simd::splat(1.0f);
        const V3 background = splat(scene_.background);
        int depth = 0;
        for (; going != 0; ++depth) {
            p.template finish<kBvh>();
            const maskv live = simd::from_bitmask(going);
            floatv t;
            intv object;
            search_.closest<kBvh, kSkip, kOnce>(p, live, depth == 0 && settings_.eye_terms, t, object, c,
                                                depth == 0 ? cone : nullptr);
            const maskv hit = live & simd::ge(object, 0);
            last_level = simd::select(live, simd::splat_int(depth), last_level);
            mirror[depth] = simd::splat(0.0f);
            kept[depth] = background;
            going = 0;
            if (!simd::any(hit)) {
                if (depth == 0 && sky_.usable) {  // nothing but the background: its bytes, copied
                    pixels_.write_uniform(x0, y, lanes, sky_, image);
                    return;
                }
                continue;
            }
            // Glass lanes: their whole colour here, by chapter 09's code (glass_lanes.hpp).
            const maskv on_glass = kernel_.glass ? glass_.transparent(hit, object) : simd::no_lanes();
            if (simd::any(on_glass)) glass_.finish(p, on_glass, depth, weight, kept[depth], c);
            const maskv opaque = hit & ~on_glass;
            if (!simd::any(opaque)) continue;

            const Surface s = shader_.surface_at(p, opaque, t, object);
            const V3 d{p.dx, p.dy, p.dz};
            maskv shadowed = simd::no_lanes();
            V3 light = shader_.direct_light<kBvh, kSkip, kOnce>(s, -d, opaque, search_, c,
                                                                kernel_.glass ? &shadowed : nullptr);
            if (simd::any(shadowed)) glass_.relight(p, shadowed, t, object, light, c);
            const floatv k = s.reflectivity;  // a mirror keeps (1 - k) of its own light
            kept[depth] = select(opaque, select(simd::eq(k, 0.0f), light, (1.0f - k) * light), kept[depth]);

            // Chapter 07's rule: a reflection ray while the depth and the path weight allow.
            const maskv more = opaque & simd::gt(k, 0.0f) & simd::ge(weight * k, trace_.min_weight);
            going = depth < trace_.max_depth ? simd::movemask(more) : 0u;
            if (going == 0) continue;
            const maskv go = simd::from_bitmask(going);
            mirror[depth] = simd::select(go, k, mirror[depth]);
            weight = simd::select(go, weight * k, weight);
            const V3 r = reflect(d, s.normal);
            // A grazing ray's reflection can round to the far side of the surface: only then
            // is its origin pushed the other way.
            const bool grazing = simd::any(go & simd::lt(dot(r, s.normal), 0.0f));
            const V3 origin = grazing ? offset_origin(s.point, s.error, s.normal, r) : s.above;
            p.ox = origin.x, p.oy = origin.y, p.oz = origin.z;
            p.dx = r.x, p.dy = r.y, p.dz = r.z;
            c.reflection_rays += lanes_in(go);
        }
        // From the deepest level up: what a level kept, plus k of what its reflection saw.
        // (A packet has at least one lane, so the loop ran and kept[0 .. depth-1] are set.)
        // cppcheck-suppress uninitvar
        V3 colour = kept[depth - 1];
        for (int level = depth - 2; level >= 0; --level)
            colour = select(simd::gt(last_level, level), kept[level] + mirror[level] * colour, kept[level]);
        pixels_.write(x0, y, lanes, colour, image);
    }
    //! endregion

    const PixelWriter pixels_;  // first: its table is 64-byte aligned, and later it would leave a gap
    const Scene scene_;
    const Camera camera_;
    const Settings settings_;
    const Kernel kernel_;
    const TraceSettings trace_;  // chapter 07's depth and path-weight limits
    PrimaryRays primary_;  // the eye, the camera-space directions, the turn and the cones
    HitSearch search_;
    const Shader shader_;
    const Shader glass_shader_;  // without the shading shortcuts: glass surfaces' points and normals
    const GlassLanes glass_;
    const GlassWavefront wavefront_;
    PixelWriter::Uniform sky_;  // the bytes of a packet that sees only the background
    mutable Workers workers_;  // started with the renderer, kept for every frame
    mutable std::vector<BandScratch> scratch_;  // one per worker: render() runs one frame at a time
};

// "16 lanes, 2 thread(s)": the packet width and the render threads (0: every core), as the
// reports of chapters 10 and 11 name them.
inline std::string lanes_and_threads_text(int threads)
{
    return lanes_text() + ", " + std::to_string(threads > 0 ? threads : Renderer::default_threads()) + " thread(s)";
}

}  // namespace raystep::fast
