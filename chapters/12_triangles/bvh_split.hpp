// Introduced in chapter 12 (triangles).
// The search for a node's split (best_split): its primitives binned into slices on each axis,
// then the planes between slices swept for the lowest SAH cost. A file of its own for the
// build's length; bvh_build.hpp includes it, and the times in its comments are measured as that
// file's are. Include bvh.hpp, not this file.
#pragma once

#include <bit>
#include <cmath>

namespace raystep::triangles {
namespace detail {

inline float bin_scale(const BoundingBox& s, int axis)
{
    return Bvh::kBins / (s.hi[axis] - s.lo[axis]);
}

// A plane between slices: bin is the first slice on its right, left the count on its left.
// axis -1: no plane at all (the centres coincide).
struct Split { int axis = -1, bin = 0, left = 0; double cost = HUGE_VAL; };

// The primitives whose centres fall in one slice: the box around their boxes, and how many.
// No initial values, so that an array of bins costs nothing to make: each is emptied before
// use (empty_bin), and only the occupied ones are ever read.
struct Bin { Lanes lo, hi; int count; };
inline Bin empty_bin() { const LaneBox none; return {none.lo, none.hi, 0}; }
inline void add(Bin& bin, const Primitive& p)
{
    const LaneBox box = merged(LaneBox{bin.lo, bin.hi}, lo_of(p), hi_of(p));
    bin = {box.lo, box.hi, bin.count + 1};
}

// The slices along each axis, with a bit set in `occupied` for each that holds a primitive.
struct Bins {
    Bin slice[3][Bvh::kBins];
    unsigned occupied[3];
};

// The planes of one axis, left to right, against the best so far. Only the plane just right of
// an occupied slice is tried: a plane whose slice on its left is empty has the sides of the
// plane before it, bit for bit, so the same cost, and cannot be strictly cheaper. First from
// the right, keeping each such plane's right side as its area and count; then from the left.
// Skipping the empty slices took 1500 -> 1270 ms, keeping the right sides as areas, not boxes,
// 1170. The occupied slices are found from their bits (Bins), not by testing every count.
//
// A slice's box is only ever measured (half_area), so the order its boxes are merged in, which
// can decide the sign of a zero corner, cannot change a cost.
inline void sweep(const Bin (&bins)[Bvh::kBins], unsigned occupied, int axis, float area,
                  Split& best)
{
    constexpr int kLast = Bvh::kBins - 1;
    float right_area[Bvh::kBins];  // [b]: of the plane b, for b just right of an occupied slice
    int right_count[Bvh::kBins];
    LaneBox right;
    int count = 0;
    for (unsigned rest = occupied; rest != 0;) {  // the occupied slices, from the right
        const int b = static_cast<int>(std::bit_width(rest)) - 1;
        rest &= ~(1u << b);
        if (b < kLast) {
            right_area[b + 1] = half_area(right.bounding_box());
            right_count[b + 1] = count;
        }
        right = merged(right, bins[b].lo, bins[b].hi);
        count += bins[b].count;
    }
    LaneBox left;
    count = 0;
    for (unsigned rest = occupied & ~(1u << kLast); rest != 0; rest &= rest - 1) {  // from the left
        const int b = std::countr_zero(rest);
        left = merged(left, bins[b].lo, bins[b].hi);
        count += bins[b].count;
        const float left_area = half_area(left.bounding_box());
        const double cost = sah_cost(area, left_area, count, right_area[b + 1], right_count[b + 1]);
        if (cost < best.cost) best = {axis, b + 1, count, cost};
    }
}

// The slices' scales: 0 on an axis without spread, which puts everything in slice 0, and is
// never swept.
inline Lanes bin_scales(const BoundingBox& spread)
{
    vec3 scale(0.0f);
    for (int axis = 0; axis < 3; ++axis)
        if (spread.hi[axis] > spread.lo[axis]) scale[axis] = bin_scale(spread, axis);
    return lanes_of(scale);
}

// A node of up to kFew primitives (9 in 10 of the nodes split on the icosphere) is binned in
// the same slices, with the same sums, but emptying all 48 bins first and sweeping all 45
// planes were most of its time. So its slices are found first, and only the bins they name are
// emptied and swept. With the sweep over the occupied bits: best_split on the nodes of 2 to 15
// primitives 294 -> 179 million cycles, on all nodes 580 -> 451, the build 529 -> 468 ms. A
// threshold of 8 was about as fast, 32 about 10% slower (the build).
inline constexpr int kFew = 16;
inline Bins bins_of_few(const Primitive* p, int count, const BoundingBox& spread)
{
    const Lanes lo = lanes_of(spread.lo), scales = bin_scales(spread);
    Bins bins;
    IntLanes slice[kFew];
    for (int axis = 0; axis < 3; ++axis) bins.occupied[axis] = 0;
    for (int i = 0; i < count; ++i) {
        slice[i] = slices_of(centre_of(p[i]), lo, scales);
        for (int axis = 0; axis < 3; ++axis) {
            bins.occupied[axis] |= 1u << slice[i][axis];
            bins.slice[axis][slice[i][axis]] = empty_bin();
        }
    }
    for (int i = 0; i < count; ++i)
        for (int axis = 0; axis < 3; ++axis) add(bins.slice[axis][slice[i][axis]], p[i]);
    return bins;
}

// A larger node: every bin emptied, then one pass over the primitives, into two sets of bins
// in turn, added up at the end. Two primitives in a row often fall in the same slice, and with
// one set the second's merge waited for the first's to be stored; the sums are the same values
// (a count, a box only measured). One set against two, whole runs of 6 builds of the
// icosphere, 12 pairs: 0.97 of the time (0.91 to 1.03); a threshold of 256 primitives for the
// second set made no difference.
inline Bins bins_of_many(const Primitive* p, int count, const BoundingBox& spread)
{
    const Lanes lo = lanes_of(spread.lo), scales = bin_scales(spread);
    Bins bins, odd;
    for (auto& axis : bins.slice)
        for (Bin& bin : axis) bin = empty_bin();
    for (auto& axis : odd.slice)
        for (Bin& bin : axis) bin = empty_bin();
    auto drop = [&](Bins& into, const Primitive& q) {
        const IntLanes slice = slices_of(centre_of(q), lo, scales);
        for (int axis = 0; axis < 3; ++axis) add(into.slice[axis][slice[axis]], q);
    };
    int i = 0;
    for (; i + 1 < count; i += 2) {
        drop(bins, p[i]);
        drop(odd, p[i + 1]);
    }
    if (i < count) drop(bins, p[i]);
    for (int axis = 0; axis < 3; ++axis)
        for (int b = 0; b < Bvh::kBins; ++b) {
            Bin& bin = bins.slice[axis][b];
            const Bin& other = odd.slice[axis][b];
            const LaneBox box = merged(LaneBox{bin.lo, bin.hi}, other.lo, other.hi);
            bin = {box.lo, box.hi, bin.count + other.count};
        }
    for (int axis = 0; axis < 3; ++axis) {
        bins.occupied[axis] = 0;
        for (int b = 0; b < Bvh::kBins; ++b)
            if (bins.slice[axis][b].count > 0) bins.occupied[axis] |= 1u << b;
    }
    return bins;
}

// The cheapest plane between slices, over the axes along which the centres spread. Ties go to
// the lower axis, then the lower plane (only a strictly cheaper one replaces the best). No side
// is ever empty: the lowest centre is in slice 0, the highest in slice kBins - 1.
inline Split best_split(const Primitive* p, int count, const BoundingBox& spread, float area)
{
    const Bins bins =
        count <= kFew ? bins_of_few(p, count, spread) : bins_of_many(p, count, spread);
    Split best;
    for (int axis = 0; axis < 3; ++axis)
        if (spread.hi[axis] > spread.lo[axis])
            sweep(bins.slice[axis], bins.occupied[axis], axis, area, best);
    return best;
}

}  // namespace detail
}  // namespace raystep::triangles
