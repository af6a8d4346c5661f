// A scene's planes as an Intel Embree 3 user geometry. Embree has no infinite plane of its own,
// and two huge triangles would find the floor with an error that grows with their size; here
// Embree's traversal asks the plane's own test (intersect_plane, common/shapes/plane.hpp, the one
// chapters 04 to 09 use) whenever a ray reaches the plane's box, so a plane's hits are the
// tutorial's to the bit and only the ordering among objects is Embree's.
#pragma once

#include <embree3/rtcore.h>

#include <cmath>
#include <optional>
#include <vector>

#include "common/maths/vec.hpp"
#include "common/shapes/plane.hpp"

namespace raystep::bench {

// Embree drops a primitive whose box is not finite or reaches past ~1.8e18 (its FLT_LARGE), and
// its builder adds up box areas: a plane is bounded at 1e16 from the origin. A hit farther out
// is lost, where float steps are ~1e9 wide and a floor is a point on the horizon.
inline constexpr float kPlaneReach = 1e16f;

// The plane's box: the cube of kPlaneReach, flat along an axis the plane is perpendicular to,
// so rays that never come near a floor skip it.
inline void plane_bounds(const RTCBoundsFunctionArguments* args)
{
    const Plane& p = static_cast<const Plane*>(args->geometryUserPtr)[args->primID];
    float lower[3], upper[3];
    for (int a = 0; a < 3; ++a) {
        const bool across = p.normal[(a + 1) % 3] == 0.0f && p.normal[(a + 2) % 3] == 0.0f;
        lower[a] = across ? p.point[a] : -kPlaneReach;
        upper[a] = across ? p.point[a] : kPlaneReach;
    }
    RTCBounds& b = *args->bounds_o;
    b.lower_x = lower[0];
    b.lower_y = lower[1];
    b.lower_z = lower[2];
    b.upper_x = upper[0];
    b.upper_y = upper[1];
    b.upper_z = upper[2];
}

// Lane i's hit with the plane, between the ray's tnear and tfar; the plane test's own tmin
// is strict, as in the tutorial's closest-hit loop.
inline std::optional<float> plane_hit(const Plane& p, RTCRayN* ray, unsigned n, unsigned i)
{
    const vec3 origin(RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i));
    const vec3 direction(RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i),
                         RTCRayN_dir_z(ray, n, i));
    const std::optional<float> t =
        intersect_plane(origin, direction, p.point, p.normal, RTCRayN_tnear(ray, n, i));
    if (!t || !(*t < RTCRayN_tfar(ray, n, i))) return std::nullopt;
    return t;
}

// Lane i of a packet of n hits plane p: the hit record Embree's own shapes would write.
inline void write_plane_hit(RTCHitN* h, unsigned n, unsigned i, const Plane& p, unsigned geom,
                            unsigned prim, const RTCIntersectContext* context)
{
    RTCHitN_Ng_x(h, n, i) = p.normal.x;
    RTCHitN_Ng_y(h, n, i) = p.normal.y;
    RTCHitN_Ng_z(h, n, i) = p.normal.z;
    RTCHitN_u(h, n, i) = 0.0f;
    RTCHitN_v(h, n, i) = 0.0f;
    RTCHitN_primID(h, n, i) = prim;
    RTCHitN_geomID(h, n, i) = geom;
    for (unsigned l = 0; l < RTC_MAX_INSTANCE_LEVEL_COUNT; ++l)
        RTCHitN_instID(h, n, i, l) = context->instID[l];
}

// A user geometry must run the filter callbacks itself (Embree runs them only for its own
// shapes): the candidate hit in lane i, alone in the valid mask, with the ray's tfar set to the
// hit as Embree's own shapes present it. The filters keep it or clear lane i of `valid`.
struct PlaneCandidate {
    alignas(64) RTCHitNt<16> hit;  // read as a packet of n <= 16 lanes
    int valid[16] = {};
    RTCFilterFunctionNArguments filter{};

    PlaneCandidate(const Plane& p, void* user, RTCIntersectContext* context, RTCRayN* ray,
                   unsigned n, unsigned i, unsigned geom, unsigned prim)
    {
        write_plane_hit(reinterpret_cast<RTCHitN*>(&hit), n, i, p, geom, prim, context);
        valid[i] = -1;
        filter = {valid, user, context, ray, reinterpret_cast<RTCHitN*>(&hit), n};
    }
    bool kept(unsigned i) const { return valid[i] == -1; }
};

inline void plane_intersect(const RTCIntersectFunctionNArguments* args)
{
    const Plane& p = static_cast<const Plane*>(args->geometryUserPtr)[args->primID];
    const unsigned n = args->N;
    RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, n);
    for (unsigned i = 0; i < n; ++i) {
        if (args->valid[i] != -1) continue;
        const std::optional<float> t = plane_hit(p, ray, n, i);
        if (!t) continue;
        PlaneCandidate c(p, args->geometryUserPtr, args->context, ray, n, i, args->geomID,
                         args->primID);
        const float before = RTCRayN_tfar(ray, n, i);
        RTCRayN_tfar(ray, n, i) = *t;
        rtcFilterIntersection(args, &c.filter);
        if (c.kept(i))
            write_plane_hit(RTCRayHitN_HitN(args->rayhit, n), n, i, p, args->geomID, args->primID,
                            args->context);
        else
            RTCRayN_tfar(ray, n, i) = before;
    }
}

// An occlusion query that the filters let end here: tfar = -inf, Embree's "occluded".
inline void plane_occluded(const RTCOccludedFunctionNArguments* args)
{
    const Plane& p = static_cast<const Plane*>(args->geometryUserPtr)[args->primID];
    const unsigned n = args->N;
    for (unsigned i = 0; i < n; ++i) {
        if (args->valid[i] != -1) continue;
        const std::optional<float> t = plane_hit(p, args->ray, n, i);
        if (!t) continue;
        PlaneCandidate c(p, args->geometryUserPtr, args->context, args->ray, n, i, args->geomID,
                         args->primID);
        const float before = RTCRayN_tfar(args->ray, n, i);
        RTCRayN_tfar(args->ray, n, i) = *t;
        rtcFilterOcclusion(args, &c.filter);
        RTCRayN_tfar(args->ray, n, i) = c.kept(i) ? -INFINITY : before;
    }
}

// The planes (kept alive by the caller, which owns `planes`) attached to `scene` as one user
// geometry; its geometry id.
inline unsigned attach_planes(RTCDevice device, RTCScene scene, std::vector<Plane>& planes)
{
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(planes.size()));
    rtcSetGeometryUserData(geometry, planes.data());
    rtcSetGeometryBoundsFunction(geometry, plane_bounds, nullptr);
    rtcSetGeometryIntersectFunction(geometry, plane_intersect);
    rtcSetGeometryOccludedFunction(geometry, plane_occluded);
    rtcCommitGeometry(geometry);
    const unsigned id = rtcAttachGeometry(scene, geometry);
    rtcReleaseGeometry(geometry);
    return id;
}

}  // namespace raystep::bench
