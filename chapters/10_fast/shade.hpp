// Shading for 16 lanes at once, in the steps chapters 06 and 07 take for one ray
// (common/shapes/sphere.hpp and plane.hpp, common/shading/surface.hpp and shadows.hpp, chapter 07's trace()):
// the hit point moved back onto its surface with a bound on its rounding error (pbrt-v4,
// section 6.8), the normal facing the ray, the ambient term, and for every light in front of
// the surface a shadow ray started just outside that bound and, when it is open, the diffuse
// and specular terms. With every approximation off, each lane gets chapter 07's bits.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <variant>
#include <vector>

#include "chapters/10_fast/highlights.hpp"
#include "chapters/10_fast/hit_search.hpp"
#include "common/scene/scene.hpp"
#include "common/shading/phong.hpp"
#include "common/shading/surface.hpp"

namespace raystep::fast {

// Three choices in shading, each measured in docs/10-fast.md (pixels changed, time saved).
struct ShadingShortcuts {
    // Exact: x^shininess for 16 lanes at once, by the same squarings as chapter 07's power(),
    // in every lane whose shininess is a whole number below 256 (the others lane by lane with
    // std::pow, as chapter 07 does).
    bool whole_power = true;
    // A shortcut: with whole_power, a whole shininess from 256 up to kSquaredBelow squared too,
    // where chapter 07 calls std::pow (highlights.hpp: within about n roundings of it).
    bool squarings_past_255 = true;
    bool rsqrt = true;  // a shortcut: 1/sqrt by estimate and Newton step, not sqrt and divisions

    // The whole shininess values below this are squared, the rest go to std::pow.
    float squared_below() const { return whole_power && squarings_past_255 ? kSquaredBelow : 256.0f; }
};

// A hit surface seen by 16 lanes: the point and its error bound, the normal facing the ray,
// and the material there (lanes that missed hold object 0's values, and are masked out).
struct Surface {
    V3 point, error, normal, colour;
    V3 above;  // the point pushed off the surface on the normal's side (offset_origin)
    floatv ambient, diffuse, specular, shininess, reflectivity;
    intv object;  // which object each lane hit (object 0 for a lane that missed)
};

class Shader {
public:
    Shader(const Scene& scene, ShadingShortcuts shortcuts) : scene_(scene), shortcuts_(shortcuts)
    {
        // Squarings only where chapter 07's power() squares too, so that the bits are its bits;
        // when every material has one whole shininess, its squarings are known in advance.
        auto whole = [&](const Object& o) { return squares_to(o.material.shininess, shortcuts_.squared_below()); };
        auto same = [&](const Object& o) { return o.material.shininess == scene.objects.front().material.shininess; };
        const auto& objects = scene.objects;
        if (shortcuts_.whole_power && !objects.empty() && std::all_of(objects.begin(), objects.end(), whole) &&
            std::all_of(objects.begin(), objects.end(), same))
            one_shininess_ = static_cast<int>(objects.front().material.shininess);
        build_fields();
    }

    const Scene& scene() const { return scene_; }

    inline Surface surface_at(const Packet& p, maskv hit, floatv t, intv object) const;

    // common/shapes' enters() for 16 lanes: whether each ray going along d, at `point` on its
    // object, goes in: (point - centre) . d < 0 on a sphere, normal . d < 0 on a plane.
    maskv entering(const V3& point, const V3& d, intv object) const
    {
        const V3 centre{field(Field::cx, object), field(Field::cy, object), field(Field::cz, object)};
        const V3 normal{field(Field::nx, object), field(Field::ny, object), field(Field::nz, object)};
        const maskv plane = simd::gt(field(Field::is_plane, object), 0.5f);
        return simd::lt(simd::select(plane, dot(normal, d), dot(point - centre, d)), 0.0f);
    }

    // The way from each `hit` lane to one light: the unit direction, the distance and the
    // cosine at the surface; `lit` are the lanes in front of the surface, which send a shadow ray.
    struct TowardsLight {
        V3 to_light;
        floatv distance, l_dot_n;
        maskv lit;
    };
    RAYSTEP_HOT TowardsLight towards(const Surface& s, const PointLight& light, maskv hit) const
    {
        const V3 towards = splat(light.position) - s.point;
        const floatv dd = dot(towards, towards);
        TowardsLight w;
        if (shortcuts_.rsqrt) {
            const floatv inverse = simd::rsqrt(dd);
            w.distance = dd * inverse;
            w.to_light = towards * inverse;
        } else {
            w.distance = simd::sqrt(dd);
            w.to_light = {towards.x / w.distance, towards.y / w.distance, towards.z / w.distance};
        }
        w.l_dot_n = dot(w.to_light, s.normal);
        w.lit = hit & simd::gt(w.l_dot_n, 0.0f);  // behind the surface: no light, no shadow ray
        return w;
    }

    // The light of each `hit` lane from the ambient term and every light whose shadow ray is
    // open; the lanes with a blocked shadow ray are added to *shadowed, when given (glass_lanes.hpp).
    // The opaque kernels' (breadth-first glass defers its lights: light_queues.hpp).
    template <bool kBvh, bool kSkip, bool kDivideOnce>
    RAYSTEP_HOT V3 direct_light(const Surface& s, const V3& to_eye, maskv hit, const HitSearch& search, Counters& c,
                                maskv* shadowed = nullptr) const
    {
        V3 sum = s.colour * s.ambient;
        for (const PointLight& light : scene_.lights) {
            const TowardsLight w = towards(s, light, hit);
            if (!simd::any(w.lit)) continue;
            c.shadow_rays += lanes_in(w.lit);
            // lit: to_light leaves on the normal's side of the point just above the surface
            const Packet shadow = packet_along<kBvh>(s.above, w.to_light);
            const maskv blocked = search.occluded<kBvh, kSkip, kDivideOnce>(shadow, w.lit, w.distance, c);
            if (shadowed != nullptr) *shadowed |= blocked;
            const maskv open = w.lit & ~blocked;
            if (!simd::any(open)) continue;
            sum = select(open, sum + arriving(s, light, w, to_eye, open), sum);
        }
        return sum;
    }

    // common/shading/phong.hpp's diffuse_and_specular for the `open` lanes: what the light
    // brings where nothing is in its way. In two parts, so that glass can wait for its shadow
    // rays before the highlight's power (light_queues.hpp): the diffuse term and r.e first.
    RAYSTEP_HOT V3 arriving(const Surface& s, const PointLight& light, const TowardsLight& w, const V3& to_eye,
                            maskv open) const
    {
        return plus_highlight(diffuse(s, light, w), light, highlight_cosine(s, w, to_eye), s.specular, s.shininess,
                              s.object, open);
    }
    RAYSTEP_HOT static V3 diffuse(const Surface& s, const PointLight& light, const TowardsLight& w)
    {
        return (s.colour * splat(light.intensity)) * (s.diffuse * w.l_dot_n);
    }
    // r.e: the cosine between the light's mirror direction and the way to the eye.
    RAYSTEP_HOT static floatv highlight_cosine(const Surface& s, const TowardsLight& w, const V3& to_eye)
    {
        return dot(reflect(-w.to_light, s.normal), to_eye);
    }
    // The diffuse term plus the highlight, specular * (r.e)^shininess, in the `open` lanes
    // where r.e > 0; without the two, those of each lane's object.
    RAYSTEP_HOT V3 plus_highlight(const V3& diffuse, const PointLight& light, floatv r_dot_e, floatv specular,
                                  floatv shininess, intv object, maskv open) const
    {
        const maskv shiny = open & simd::gt(r_dot_e, 0.0f);
        if (!simd::any(shiny)) return diffuse;
        const floatv highlight =
            highlight_power(r_dot_e, shininess, shiny, shortcuts_.whole_power, shortcuts_.squared_below(),
                            one_shininess_, [&] { return field(Field::underflow_cut, object); });
        return select(shiny, diffuse + splat(light.intensity) * (specular * highlight), diffuse);
    }
    RAYSTEP_HOT V3 plus_highlight(const V3& diffuse, const PointLight& light, floatv r_dot_e, intv object, maskv open) const
    {
        return plus_highlight(diffuse, light, r_dot_e, field(Field::specular, object), field(Field::shininess, object),
                              object, open);
    }

private:
    // What shading fetches per lane, one array per field, in the scene's object order.
    enum class Field { cx, cy, cz, radius, inverse_radius, nx, ny, nz, px, py, pz, r, g, b,
                       ambient, diffuse, specular, shininess, reflectivity, is_plane, underflow_cut, count };

    void build_fields();
    RAYSTEP_HOT floatv field(Field f, intv object) const
    {
        const float* table = &fields_[static_cast<std::size_t>(f) * stride_];
        // Up to 16 objects a field fits one register, and a permute fetches it (far cheaper
        // than a gather from memory).
        return simd::look_up(table, stride_, object);
    }
    void on_spheres(const V3& rough, intv object, Surface& s) const;
    void on_planes(const V3& rough, maskv plane_lanes, intv object, Surface& s) const;

    struct TexturedPlane {
        Plane plane;
        Checker checker;
        std::int32_t object;  // its number in the scene
    };

    const Scene& scene_;
    ShadingShortcuts shortcuts_;
    std::vector<TexturedPlane> planes_;
    std::vector<float> fields_;  // field f of object i at f * stride_ + i
    std::size_t stride_ = 0;
    int one_shininess_ = -1;  // the whole shininess every material shares, or -1
};

inline void Shader::build_fields()
{
    const std::size_t objects = scene_.objects.size();
    stride_ = std::max<std::size_t>(objects, 16);  // 16 entries: one lookup16 table
    fields_.assign(static_cast<std::size_t>(Field::count) * stride_, 0.0f);
    for (std::size_t i = 0; i < objects; ++i) {
        const Object& o = scene_.objects[i];
        const Sphere* sphere = std::get_if<Sphere>(&o.shape);
        const Plane* plane = std::get_if<Plane>(&o.shape);
        if (plane != nullptr) planes_.push_back({*plane, o.checker, static_cast<std::int32_t>(i)});
        // A plane's sphere fields, and a sphere's plane fields, are harmless stand-ins.
        const Sphere sp = sphere ? *sphere : Sphere{vec3(0.0f), 1.0f};
        const Plane pl = plane ? *plane : Plane{vec3(0.0f), vec3(0.0f, -1.0f, 0.0f)};
        const Material& m = o.material;
        const float values[] = {sp.centre.x, sp.centre.y, sp.centre.z, sp.radius, 1.0f / sp.radius,
                                pl.normal.x, pl.normal.y, pl.normal.z, pl.point.x, pl.point.y, pl.point.z,
                                m.colour.r, m.colour.g, m.colour.b, m.ambient, m.diffuse,
                                m.specular, m.shininess, m.reflectivity, plane ? 1.0f : 0.0f,
                                // where the power is squared, nothing is cut
                                squares_to(m.shininess, shortcuts_.squared_below()) ? 0.0f : simd::underflow_cut(m.shininess)};
        for (std::size_t f = 0; f < std::size(values); ++f) fields_[f * stride_ + i] = values[f];
    }
}

// common/shapes/sphere.hpp's surface_point for 16 lanes: back onto the sphere, with the error
// bound; then the unit outward normal there.
RAYSTEP_HOT void Shader::on_spheres(const V3& rough, intv object, Surface& s) const
{
    const V3 centre{field(Field::cx, object), field(Field::cy, object), field(Field::cz, object)};
    const floatv radius = field(Field::radius, object);
    V3 local = rough - centre;
    const floatv squared = dot(local, local);
    local = local * (shortcuts_.rsqrt ? radius * simd::rsqrt(squared) : radius / simd::sqrt(squared));
    s.point = centre + local;
    s.error = simd::splat(gamma(5)) * abs(local) + simd::splat(gamma(1)) * abs(s.point);
    // |local| is the radius, so local / radius is the unit normal, without a square root.
    s.normal = shortcuts_.rsqrt ? local * field(Field::inverse_radius, object) : normalize(s.point - centre);
}

// common/scene/scene.hpp's checker_colour for the lanes `on` a plane, in its order of
// operations (the surface coordinates of common/shapes/plane.hpp, then the square's two
// indices), and the other colour where their sum is odd. (For a
// whole number x, fmod(x, 2) != 0 is x - 2 floor(x / 2) != 0, every step exact; and both are
// true for an infinite or NaN x.)
inline void checker_lanes(const Plane& plane, const Checker& checker, const V3& point, maskv on, V3& colour)
{
    if (!(checker.size > 0.0f)) return;
    vec3 u, v;
    plane_axes(plane.normal, u, v);
    const V3 local = point - splat(plane.point);
    const floatv size = simd::splat(checker.size);
    const floatv a = simd::floor(dot(local, splat(u)) / size);
    const floatv b = simd::floor(dot(local, splat(v)) / size);
    const floatv sum = a + b;
    const maskv odd = simd::ne(sum - 2.0f * simd::floor(sum * 0.5f), 0.0f);
    colour = select(on & odd, splat(checker.other_colour), colour);
}

// on_plane for the lanes that hit a plane, and the checker's colour there, plane by plane.
inline void Shader::on_planes(const V3& rough, maskv plane_lanes, intv object, Surface& s) const
{
    const V3 n{field(Field::nx, object), field(Field::ny, object), field(Field::nz, object)};
    const V3 q{field(Field::px, object), field(Field::py, object), field(Field::pz, object)};
    const V3 flat = rough - dot(rough - q, n) * n;
    s.point = select(plane_lanes, flat, s.point);
    s.error = select(plane_lanes, simd::splat(gamma(7)) * ((abs(flat) + abs(rough)) + abs(q)), s.error);
    s.normal = select(plane_lanes, n, s.normal);
    for (const TexturedPlane& plane : planes_) {
        const maskv on = plane_lanes & simd::eq(object, plane.object);
        if (simd::any(on)) checker_lanes(plane.plane, plane.checker, s.point, on, s.colour);
    }
}

RAYSTEP_HOT Surface Shader::surface_at(const Packet& p, maskv hit, floatv t, intv object_or_none) const
{
    const intv object = simd::select(hit, object_or_none, simd::splat_int(0));
    const V3 d{p.dx, p.dy, p.dz};
    const V3 rough = V3{p.ox, p.oy, p.oz} + d * t;
    Surface s;
    s.object = object;
    // Lanes that missed get a harmless point one unit off object 0's centre.
    const V3 centre{field(Field::cx, object), field(Field::cy, object), field(Field::cz, object)};
    on_spheres(select(hit, rough, centre + V3{simd::splat(1.0f), {}, {}}), object, s);
    s.colour = {field(Field::r, object), field(Field::g, object), field(Field::b, object)};
    s.ambient = field(Field::ambient, object);
    s.diffuse = field(Field::diffuse, object);
    s.specular = field(Field::specular, object);
    s.shininess = field(Field::shininess, object);
    s.reflectivity = field(Field::reflectivity, object);
    if (!planes_.empty()) {
        const maskv plane_lanes = hit & simd::gt(field(Field::is_plane, object), 0.5f);
        if (simd::any(plane_lanes)) on_planes(rough, plane_lanes, object, s);
    }
    s.normal = select(simd::gt(dot(s.normal, d), 0.0f), -s.normal, s.normal);  // facing the ray
    // Every shadow ray and nearly every reflection leaves on the normal's side, so the origin
    // they share is worked out once: offset_origin with w = n has the bits it has for any w
    // on that side.
    s.above = offset_origin(s.point, s.error, s.normal, s.normal);
    return s;
}

}  // namespace raystep::fast
