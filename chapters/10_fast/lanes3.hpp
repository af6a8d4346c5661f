// Sixteen 3-vectors, one floatv per coordinate, and the few vector operations the packet
// renderer needs, each in GLM's own order (glm::dot is (x + y) + z, normalize is
// v * (1 / sqrt(v.v)), reflect is i - n (n.i) 2), so an exact lane gets the bits the scalar
// code of chapters 06 and 07 gets.
#pragma once

#include <cmath>

#include "chapters/10_fast/simd_maths.hpp"
#include "common/maths/vec.hpp"

namespace raystep::fast {

using simd::floatv;
using simd::intv;
using simd::kLanes;
using simd::maskv;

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
inline floatv abs(floatv v) { return simd::from_bits(simd::bits(v) & simd::splat_int(0x7fffffff)); }
inline V3 abs(const V3& v) { return {abs(v.x), abs(v.y), abs(v.z)}; }

inline V3 normalize(const V3& v) { return v * (1.0f / simd::sqrt(dot(v, v))); }
inline V3 reflect(const V3& i, const V3& n) { return i - n * dot(n, i) * simd::splat(2.0f); }

// common/shading/surface.hpp's next_float_up(coordinate) where offset > 0, next_float_down where < 0,
// the coordinate itself where offset is 0, with the same bits as those two: a step of the bit
// pattern away from zero when the two signs agree and toward it when they differ; from +-0
// to the smallest float of the offset's sign; +-infinity stays when the step would leave it.
RAYSTEP_HOT floatv step_away(floatv coordinate, floatv offset)
{
    const intv b = simd::bits(coordinate), o = simd::bits(offset);
    const maskv same_sign = simd::ge(b ^ o, 0);
    const intv stepped = simd::add_bits(b, simd::select(same_sign, simd::splat_int(1), simd::splat_int(-1)));
    const intv from_zero = (o & simd::splat_int(static_cast<std::int32_t>(0x80000000u))) | 1;
    intv r = simd::select(simd::eq(coordinate, 0.0f), from_zero, stepped);
    r = simd::select(same_sign & ~simd::is_finite(coordinate), b, r);  // +inf up, -inf down
    return simd::select(simd::gt(offset, 0.0f) | simd::lt(offset, 0.0f), simd::from_bits(r), coordinate);
}

// common/shading/surface.hpp's offset_ray_origin for 16 lanes: the point p (within `error` of the
// surface) pushed along the normal n to the side the direction w leaves by, then one float
// step further in each coordinate the push moved.
RAYSTEP_HOT V3 offset_origin(const V3& p, const V3& error, const V3& n, const V3& w)
{
    const floatv d = dot(abs(n), error);
    V3 offset = d * n;
    offset = select(simd::lt(dot(w, n), 0.0f), -offset, offset);
    const V3 o = p + offset;
    return {step_away(o.x, offset.x), step_away(o.y, offset.y), step_away(o.z, offset.z)};
}

}  // namespace raystep::fast
