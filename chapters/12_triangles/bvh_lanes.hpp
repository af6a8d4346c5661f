// Introduced in chapter 12 (triangles).
// What the build of bvh.hpp's tree (bvh_build.hpp) carries and merges, four floats at a time:
// the primitives, their boxes in SIMD lanes, and the slice a centre falls in. A file of its own
// for the build's length; bvh_build.hpp includes it, and the times in its comments are measured
// as that file's are. Include bvh.hpp, not this file.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace raystep::triangles {
namespace detail {

// A primitive as the build carries it: its centre, its box, and which one it is. The build
// moves these themselves, not indices into the caller's boxes, so that each pass over a node
// reads its primitives one after another in memory; and it makes one pass to bin a node on all
// three axes, one to partition it, which also gathers both children's bounds. The plain build
// made six, through an index. By itself this was no faster (1400 -> 1500 ms): the passes were
// not where the time went (the sweep and the memory were, below), and these 40 bytes a
// primitive are more memory than the 16 of a centre and an index. The centre is computed once,
// as before, so every pass bins exactly the same float.
struct Primitive {
    vec3 centre;  // first: read as four lanes (below), its fourth is box.lo.x, a float like it
    BoundingBox box;
    int index;
};

// Four floats in one SSE register (GCC's and clang's vector extensions, as in chapter 10's
// simd.hpp): a corner's x, y, z and the float after it in the Primitive, carried along and
// never read. One min instruction then merges a corner, where glm's vec3 took three.
typedef float Lanes __attribute__((vector_size(16)));
inline Lanes lanes_of(const Primitive& p, std::size_t offset)  // the 16 bytes from `offset` on
{
    Lanes v;
    std::memcpy(&v, reinterpret_cast<const char*>(&p) + offset, sizeof v);
    return v;
}
inline Lanes lo_of(const Primitive& p) { return lanes_of(p, offsetof(Primitive, box)); }
inline Lanes hi_of(const Primitive& p) { return lanes_of(p, offsetof(Primitive, box.hi)); }
inline Lanes centre_of(const Primitive& p) { return lanes_of(p, offsetof(Primitive, centre)); }
inline Lanes lanes_of(const vec3& v) { return Lanes{v.x, v.y, v.z, 0.0f}; }

// The slice a centre falls in, of the kBins slices that start at lo, each 1 / scale wide, on the
// three axes at once (1075 -> 1016 ms). f > 0 ? f : 0 sends NaN (0 * inf, for a spread so small
// that scale overflowed) to slice 0, where lo belongs; slice kBins - 1 takes f >= kBins - 1.
typedef std::int32_t IntLanes __attribute__((vector_size(16)));
inline IntLanes slices_of(Lanes c, Lanes lo, Lanes scale)
{
    const Lanes f = (c - lo) * scale, zero{}, last = zero + static_cast<float>(Bvh::kBins - 1);
    const Lanes positive = f > zero ? f : zero;
    return __builtin_convertvector(positive < last ? positive : last, IntLanes);
}

// A box in lanes, merged with glm's min and max lane by lane (min(a, b) = b < a ? b : a, max(a,
// b) = a < b ? b : a), so that of two equal corners, 0 and -0, the first is kept, as
// merged(BoundingBox, ...) keeps it: the same bits. (1170 -> 1075 ms.)
struct LaneBox {
    Lanes lo = Lanes{} + HUGE_VALF, hi = Lanes{} - HUGE_VALF;  // empty, like BoundingBox{}
    BoundingBox bounding_box() const
    {
        return {vec3(lo[0], lo[1], lo[2]), vec3(hi[0], hi[1], hi[2])};
    }
};
inline LaneBox merged(const LaneBox& a, Lanes lo, Lanes hi)
{
    return {lo < a.lo ? lo : a.lo, a.hi < hi ? hi : a.hi};
}
inline LaneBox merged(const LaneBox& a, const LaneBox& b) { return merged(a, b.lo, b.hi); }

// What a node needs to know of its primitives: their box (the node's) and their centres' box
// (the spread the slices divide).
struct Bounds { LaneBox box, spread; };
inline Bounds merged(const Bounds& b, const Primitive& p)
{
    const Lanes c = centre_of(p);
    return {merged(b.box, lo_of(p), hi_of(p)), merged(b.spread, c, c)};
}

}  // namespace detail
}  // namespace raystep::triangles
