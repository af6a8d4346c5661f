// The hit search for packets: the closest hit of each ray, and whether anything blocks a
// shadow ray, over the scene's spheres (structure of arrays: one array per coordinate, so a
// sphere's fields are one broadcast each) and planes; by brute force or through a BVH.
// Counted as chapter 07 counts: a closest-hit query tests every object (or every object in the
// boxes it enters) and counts a hit when it finds one; a shadow query stops at its first
// blocker, and a blocked shadow ray counts as a hit.
#pragma once

#include <bit>
#include <cstdint>
#include <variant>
#include <vector>

#include "chapters/10_fast/bvh.hpp"
#include "chapters/10_fast/cones.hpp"
#include "chapters/10_fast/packet.hpp"
#include "common/scene/counters.hpp"
#include "common/scene/scene.hpp"

namespace raystep::fast {

inline std::uint64_t lanes_in(maskv m) { return static_cast<std::uint64_t>(std::popcount(simd::movemask(m))); }

//! region soa
struct SphereSoA {
    std::vector<float> cx, cy, cz, r2;  // centre and squared radius
    std::vector<float> ex, ey, ez, eff; // the eye minus the centre, and its squared length
    std::vector<SphereSeen> seen;       // the sphere as the eye sees it (cones.hpp)
    std::vector<int> index;             // which object of the scene (a BVH stores them in leaf order)

    void push(const Sphere& s, int i, const vec3& eye)
    {
        cx.push_back(s.centre.x);
        cy.push_back(s.centre.y);
        cz.push_back(s.centre.z);
        r2.push_back(s.radius * s.radius);
        const vec3 f = eye - s.centre;
        ex.push_back(f.x);
        ey.push_back(f.y);
        ez.push_back(f.z);
        eff.push_back((f.x * f.x + f.y * f.y) + f.z * f.z);
        seen.push_back(seen_from(eye, s.centre, s.radius));
        index.push_back(i);
    }
    int size() const { return static_cast<int>(cx.size()); }
};
//! endregion

class HitSearch {
public:
    // Objects keep the scene's numbers (Hit::object): the spheres in structure-of-arrays form
    // (in the BVH's leaf order when there is one), the planes each with its number.
    HitSearch(const Scene& scene, const vec3& eye, bool use_bvh)
    {
        std::vector<Sphere> spheres;
        std::vector<int> numbers;  // spheres[i] is the scene's object numbers[i]
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            const Shape& shape = scene.objects[i].shape;
            if (const Sphere* s = std::get_if<Sphere>(&shape)) {
                spheres.push_back(*s);
                numbers.push_back(static_cast<int>(i));
            } else if (const Plane* p = std::get_if<Plane>(&shape)) {
                planes_.push_back({*p, static_cast<std::int32_t>(i)});
            } else {
                throw SceneError("the fast path draws spheres and planes, not " +
                                 object_name(scene, static_cast<int>(i)) + " (triangles are chapter 12's)");
            }
        }
        if (use_bvh) bvh_ = build_bvh(spheres);
        const std::vector<int>& order = use_bvh ? bvh_.order : identity(spheres.size());
        for (int i : order)
            soa_.push(spheres[static_cast<std::size_t>(i)], numbers[static_cast<std::size_t>(i)], eye);
    }

    // A new eye for primary rays: every sphere's eye terms again, in the same order (the BVH
    // does not depend on the eye).
    void set_eye(const Scene& scene, const vec3& eye)
    {
        SphereSoA moved;
        for (int i : soa_.index)
            moved.push(std::get<Sphere>(scene.objects[static_cast<std::size_t>(i)].shape), i, eye);
        soa_ = std::move(moved);
    }

    // Where a test of sphere k starts: from the eye's terms (primary rays) or the rays' origins.
    Offset offset(const Packet& p, std::size_t k, bool from_eye) const
    {
        if (from_eye)
            return {simd::splat(soa_.ex[k]), simd::splat(soa_.ey[k]), simd::splat(soa_.ez[k]), simd::splat(soa_.eff[k])};
        return offset_from(p, soa_.cx[k], soa_.cy[k], soa_.cz[k]);
    }

    // The closest hit of each live lane: t and the object (chapter 07's numbering: spheres,
    // then planes; -1: none). Given the cone round a packet of primary rays, spheres outside
    // it are skipped untested (still counted, as chapter 07 counts every sphere it looks at).
    //! region closest_lanes
    template <bool kBvh, bool kSkip, bool kDivideOnce>
    void closest(const Packet& p, maskv live, bool from_eye, floatv& closest_t, intv& closest_object,
                 Counters& c, const Cone* cone = nullptr) const
    {
        // The best so far in locals, written out once: kept in the references, every sphere's
        // result would go to memory and back (a floatv reference may be one of p's fields).
        floatv best_t = simd::splat(INFINITY);
        intv best_i = simd::splat_int(-1);
        if constexpr (!kBvh) {
            c.intersection_tests += lanes_in(live) * static_cast<std::uint64_t>(soa_.size());
            for (int i = 0; i < soa_.size(); ++i) {
                const std::size_t k = static_cast<std::size_t>(i);
                if (cone != nullptr && !may_hit(*cone, soa_.seen[k])) continue;
                const LaneHits h = intersect_lanes<kSkip, kDivideOnce>(p, offset(p, k, from_eye), soa_.r2[k], live);
                const maskv better = h.hit & simd::lt(h.t, best_t);  // the first of equal hits stays
                best_t = simd::select(better, h.t, best_t);
                best_i = simd::select(better, simd::splat_int(soa_.index[k]), best_i);
            }
        } else {
            traverse(p, live, best_t, c, [&](std::size_t k, maskv in) {
                const LaneHits h = intersect_lanes<true, kDivideOnce>(p, offset(p, k, from_eye), soa_.r2[k], in);
                // The lowest scene index wins a tie, as in index order: the BVH's image is the
                // brute force's, bit for bit.
                const intv idx = simd::splat_int(soa_.index[k]);
                const maskv better =
                    h.hit & (simd::lt(h.t, best_t) | (simd::eq(h.t, best_t) & simd::lt(idx, best_i)));
                best_t = simd::select(better, h.t, best_t);
                best_i = simd::select(better, idx, best_i);
                return true;
            });
        }
        for (const NumberedPlane& plane : planes_) {
            c.intersection_tests += lanes_in(live);
            const LaneHits h = intersect_plane_lanes(p, plane.plane, live);
            const maskv better = h.hit & simd::lt(h.t, best_t);  // a tie keeps the sphere
            best_t = simd::select(better, h.t, best_t);
            best_i = simd::select(better, simd::splat_int(plane.object), best_i);
        }
        c.hits += lanes_in(live & simd::ge(best_i, 0));
        closest_t = best_t;
        closest_object = best_i;
    }
    //! endregion

    // Which live lanes have an object between their origin and `distance`. Inlined into every
    // kernel that calls it: out of line, its packet and masks pass through memory (on the bench
    // scene a call costs about 3 % of the frame).
    template <bool kBvh, bool kSkip, bool kDivideOnce>
    RAYSTEP_HOT maskv occluded(const Packet& p, maskv live, floatv distance, Counters& c) const
    {
        maskv blocked = simd::no_lanes();
        const floatv a_distance = p.a * distance;
        // Counted in a register and added once: an add to memory per sphere would chain every
        // test to the one before it.
        std::uint64_t tests = 0;
        if constexpr (!kBvh) {
            for (int i = 0; i < soa_.size(); ++i) {
                const maskv open = live & ~blocked;
                if (!simd::any(open)) break;
                tests += lanes_in(open);
                const std::size_t k = static_cast<std::size_t>(i);
                blocked |= blocks<kDivideOnce, kSkip>(p, k, a_distance, distance, open);
            }
        } else {
            floatv t_max = distance;
            traverse(p, live, t_max, c, [&](std::size_t k, maskv in) {
                blocked |= blocks<kDivideOnce>(p, k, a_distance, distance, in);
                t_max = simd::select(blocked, simd::splat(-1.0f), t_max);  // done lanes enter no box
                return simd::any(live & ~blocked);
            });
        }
        for (const NumberedPlane& plane : planes_) {
            const maskv open = live & ~blocked;
            if (!simd::any(open)) break;
            tests += lanes_in(open);
            const LaneHits h = intersect_plane_lanes(p, plane.plane, open);
            blocked |= h.hit & simd::lt(h.t, distance);
        }
        c.intersection_tests += tests;
        blocked &= live;
        c.hits += lanes_in(blocked);
        return blocked;
    }

private:
    // Which lanes sphere k blocks before `distance`: without t (blocks_lanes), or from t exactly.
    template <bool kDivideOnce, bool kSkip = true>
    RAYSTEP_HOT maskv blocks(const Packet& p, std::size_t k, floatv a_distance, floatv distance, maskv open) const
    {
        if constexpr (kDivideOnce) return blocks_lanes<kSkip>(p, offset(p, k, false), soa_.r2[k], a_distance, open);
        const LaneHits h = intersect_lanes<kSkip, false>(p, offset(p, k, false), soa_.r2[k], open);
        return h.hit & simd::lt(h.t, distance);
    }

    // Depth-first through the BVH, nearer child first (by the first live lane's direction),
    // skipping every box no live lane enters before its current t_max. `leaf` gets each
    // sphere of a leaf a lane enters, with those lanes, and returns false to stop.
    template <typename Leaf>
    RAYSTEP_HOT void traverse(const Packet& p, maskv live, floatv& t_max, Counters& c, Leaf&& leaf) const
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
                c.intersection_tests += lanes_in(in) * static_cast<std::uint64_t>(n.count);
                for (int i = n.first; i < n.first + n.count; ++i) {
                    const std::size_t k = static_cast<std::size_t>(i);
                    if (!leaf(k, in)) return;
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

    static std::vector<int> identity(std::size_t n)
    {
        std::vector<int> order(n);
        for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<int>(i);
        return order;
    }

    struct NumberedPlane {
        Plane plane;
        std::int32_t object;  // its number in the scene
    };

    SphereSoA soa_;
    Bvh bvh_;
    std::vector<NumberedPlane> planes_;
};

}  // namespace raystep::fast
