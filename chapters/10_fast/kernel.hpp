// What chapter 10 may leave out or shorten, chosen once per frame: the render settings a
// caller picks, and the kernel they and the scene select.
#pragma once

#include <string>

#include "chapters/09_refraction/glass_shadows.hpp"
#include "chapters/10_fast/shade.hpp"
#include "common/scene/scene.hpp"

namespace raystep::fast {

// Measured with `10_fast --crossover` (docs/10-fast.md, "Brute force or a BVH"): above this
// many spheres the BVH is used.
inline constexpr int kBvhCrossover = 20;

enum class Accel { automatic, brute, bvh };

struct Settings {
    int max_depth = 4;            // reflection rays after the primary ray, at most
    int threads = 0;              // 0: every core
    bool pin = false;             // pin thread i to CPU i (the bench does)
    // Rows a thread takes at a time. Consecutive rows read the direction table in order, which
    // the hardware prefetches; rows one at a time break its stream at every row (measured in
    // docs/10-fast.md, "Threads").
    int rows_per_task = 8;
    // Rows in a band of glass traced breadth first (glass_wavefront.hpp): a band's queues and
    // tree grow with it, about 4 MB a thread at 4 rows and 8 MB at 8, and at 4 rows they stay
    // nearer the core (two threads drew the glass scene about 2 % faster than at 8).
    int band_rows = 4;
    Accel accel = Accel::automatic;
    // Exact tricks: the image stays chapter 07's, bit for bit.
    bool skip_sqrt = true;        // no square root or division for a sphere no lane can hit
    bool direction_table = true;  // primary directions read, not computed
    bool eye_terms = true;        // primary rays: each sphere's eye - centre terms computed once
    bool cones = true;            // primary rays: spheres outside a packet's cone not tested (cones.hpp)
    bool packed_pixels = true;    // 16 pixels' bytes written at once, not one Image::set each
    bool sky_bytes = true;        // a packet that sees only the background: bytes worked out once
    // Shortcuts: a pixel here and there may differ from chapter 07's by a level.
    bool divide_once = true;      // multiply by 1/(d.d) per ray rather than divide per sphere
    ShadingShortcuts shading;
    // Glass: the rays of a band of rows regrouped depth by depth into full packets
    // (glass_wavefront.hpp); off, each glass lane's subtree goes to chapter 09's code alone.
    bool glass_in_packets = true;

    // Every shortcut off: chapter 07's image, bit for bit.
    static Settings exact()
    {
        Settings s;
        s.divide_once = false;
        s.shading.squarings_past_255 = false;
        s.shading.rsqrt = false;
        return s;
    }
};

// The choices that change the kernel's code: each is a template parameter of the renderer, so
// the inner loops test none of them; except `glass`, a flag tested once per packet and level.
struct Kernel {
    bool bvh = false;
    bool skip_sqrt = true;
    bool divide_once = true;
    bool glass = false;          // transparent objects
    bool glass_packets = false;  // ... traced breadth first in regrouped packets, else lane by lane
};

//! region choose_kernel
inline Kernel choose_kernel(const Scene& scene, const Settings& settings)
{
    Kernel k;
    k.bvh = settings.accel == Accel::bvh ||
            (settings.accel == Accel::automatic && count_of<Sphere>(scene) > kBvhCrossover);
    k.skip_sqrt = settings.skip_sqrt;
    k.divide_once = settings.divide_once;
    k.glass = has_transparent_objects(scene);
    k.glass_packets = k.glass && settings.glass_in_packets;
    return k;
}
//! endregion

inline std::string describe(const Kernel& k)
{
    std::string s = k.bvh ? "BVH" : "brute force";
    if (!k.skip_sqrt) s += ", sqrt always";
    if (!k.divide_once) s += ", exact divisions";
    if (k.glass) s += k.glass_packets ? ", glass in regrouped packets" : ", glass lanes scalar";
    return s;
}

// How many rays a packet holds in this build: 16 with AVX-512, 8 with AVX2, 4 below. The reports
// say it because some of their counts depend on it (the tests a packet's cone leaves out, the
// pixels rsqrt moves), so the same command prints other counts on another machine.
inline std::string lanes_text() { return std::to_string(simd::kLanes) + " lanes"; }

}  // namespace raystep::fast
