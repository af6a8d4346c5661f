// A packet of rays (mesh_packets.hpp walks the mesh tree with one) and its rays set up in lanes:
// make_box_ray and make_watertight_ray (box.hpp, triangle.hpp) for every lane at once, the
// same operations in the same order, so the same bits as the scalar forms. The watertight
// shear permutes the axes by each ray's largest one, and a walk uses one permutation for all
// its lanes, which keeps their arithmetic identical: a packet whose rays differ there is split
// into sets of lanes that share one (choose_shear, for_each_shear).
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

#include "chapters/10_fast/lanes3.hpp"
#include "common/shapes/triangle.hpp"

namespace raystep::triangles {

using fast::V3;
using simd::floatv;
using simd::intv;
using simd::kLanes;
using simd::maskv;

// Up to kLanes rays; the lanes without a ray are not live.
struct RayPacket {
    vec3 origin[kLanes], direction[kLanes];
    float tmax[kLanes];
    std::uint32_t live = 0;  // one bit per lane
};

struct PacketHits {
    float t[kLanes];
    int triangle[kLanes];  // the mesh's index; -1: no hit
};

namespace detail {

// A packet's rays in lanes: the box test's origin and reciprocal, and the watertight shear of
// the lanes that share one permutation of the axes (choose_shear).
struct PacketRays {
    V3 origin, direction, reciprocal;
    maskv backwards[3];  // the reciprocal's sign bit, per axis: which face is met first
    enum Way : std::uint8_t { kForwards, kBackwards, kBothWays };
    Way one_way[3] = {kBothWays, kBothWays, kBothWays};  // per axis: the live lanes' one way, if one
    int kx = 0, ky = 1, kz = 2;  // one permutation (make_watertight_ray's), chosen by choose_shear
    V3 permuted_origin{};  // the origin's components in the order kx, ky, kz
    floatv sx{}, sy{}, sz{};
};

// kLanes floats from memory, one vector.
inline floatv packet_lanes(const float* v) { floatv x; std::memcpy(&x, v, sizeof x); return x; }

// Component k of a vector of lanes (by name: indexing from &v.x past x is undefined).
inline const floatv& component(const V3& v, int k) { return k == 0 ? v.x : (k == 1 ? v.y : v.z); }

// make_box_ray (box.hpp) for every lane at once: the same divisions, lane by lane, so the same
// bits. The lanes without a ray get the direction (0, 0, 1), which divides safely.
inline PacketRays packet_rays(const RayPacket& p)
{
    PacketRays r;
    alignas(64) float o[3][kLanes], d[3][kLanes];
    for (int l = 0; l < kLanes; ++l)
        for (int k = 0; k < 3; ++k) o[k][l] = p.origin[l][k], d[k][l] = p.direction[l][k];
    const maskv live = simd::from_bitmask(p.live);
    const floatv zero = simd::splat(0.0f), one = simd::splat(1.0f);
    r.origin = {simd::select(live, packet_lanes(o[0]), zero), simd::select(live, packet_lanes(o[1]), zero),
                simd::select(live, packet_lanes(o[2]), zero)};
    r.direction = {simd::select(live, packet_lanes(d[0]), zero), simd::select(live, packet_lanes(d[1]), zero),
                   simd::select(live, packet_lanes(d[2]), one)};
    r.reciprocal = {one / r.direction.x, one / r.direction.y, one / r.direction.z};
    for (int k = 0; k < 3; ++k) {
        r.backwards[k] = simd::lt(simd::bits(component(r.reciprocal, k)), 0);
        const std::uint32_t backwards = simd::movemask(r.backwards[k]) & p.live;
        r.one_way[k] = backwards == 0 ? PacketRays::kForwards
                       : backwards == p.live ? PacketRays::kBackwards : PacketRays::kBothWays;
    }
    return r;
}

// make_watertight_ray (triangle.hpp) for the lanes of `lanes` that would choose the same
// permutation as the first of them (the same largest axis, the same sign along it) and have a
// valid shear: those lanes are returned, and r holds their shear, the same bits as the scalar
// one's. The triangle test runs one permutation for all its lanes, so that every lane does the
// same arithmetic; a packet whose rays straddle a diagonal |x| = |z| (5 % of a 640x480 frame's
// packets) is walked once per permutation. 0 when the first lane has no valid shear.
inline std::uint32_t choose_shear(PacketRays& r, const RayPacket& p, std::uint32_t lanes)
{
    const int first = std::countr_zero(lanes);
    const ShearAxes k = shear_axes(p.direction[first]);
    r.kx = k.kx, r.ky = k.ky, r.kz = k.kz;
    r.permuted_origin = {component(r.origin, r.kx), component(r.origin, r.ky), component(r.origin, r.kz)};
    const V3& dir = r.direction;
    const V3 m = fast::abs(dir);
    const maskv x_over_y = simd::ge(m.x, m.y);  // make_watertight_ray's comparisons
    const maskv same_axis = r.kz == 0   ? x_over_y & simd::ge(m.x, m.z)
                            : r.kz == 1 ? ~x_over_y & simd::ge(m.y, m.z)
                                        : ~((x_over_y & simd::ge(m.x, m.z)) | (~x_over_y & simd::ge(m.y, m.z)));
    const floatv dz = component(dir, r.kz);
    const maskv same_sign = k.kx == (k.kz + 1) % 3 ? ~simd::lt(dz, 0.0f) : simd::lt(dz, 0.0f);
    const floatv one = simd::splat(1.0f);
    r.sx = component(dir, r.kx) / dz, r.sy = component(dir, r.ky) / dz, r.sz = one / dz;
    const maskv valid = simd::gt(fast::abs(dz), 0.0f) & simd::is_finite(dz) & simd::is_finite(r.sx) &
                        simd::is_finite(r.sy) & simd::is_finite(r.sz);
    const std::uint32_t same = simd::movemask(same_axis & same_sign & valid) & lanes;
    return (same >> first) & 1u ? same : 0;  // the first lane's own shear is invalid: none
}

// Every live lane of p, in sets that share one shear: group(lanes) with r set up for them
// (choose_shear), and one_ray(lane) for a lane with no valid shear, which the scalar test
// decides.
template <typename Group, typename OneRay>
void for_each_shear(const RayPacket& p, PacketRays& r, Group&& group, OneRay&& one_ray)
{
    for (std::uint32_t left = p.live; left != 0;) {
        const std::uint32_t lanes = choose_shear(r, p, left);
        if (lanes == 0) {
            one_ray(std::countr_zero(left));
            left &= left - 1;
            continue;
        }
        group(lanes);
        left &= ~lanes;
    }
}

}  // namespace detail

}  // namespace raystep::triangles
