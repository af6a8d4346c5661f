// Chapter 09: refraction. Chapter 07's recursion with one branch more: a transparent surface
// splits its light between a reflected and a transmitted ray, in the shares Fresnel's
// equations give, and the transmitted ray goes on through the object, bent by Snell's law
// (snell.hpp), in the medium the ray has entered (media.hpp). Opaque surfaces are shaded
// exactly as chapter 07 shades them, and a scene with no transparent object takes none of the
// new branches: the same image as chapter 07's, with no refraction ray, medium or Fresnel
// term (the counters show it). docs/09-refraction.md walks through this file.
#pragma once

#include <optional>

#include "chapters/07_reflections/reflections.hpp"
#include "chapters/09_refraction/glass_shadows.hpp"
#include "chapters/09_refraction/media.hpp"
#include "chapters/09_refraction/snell.hpp"
#include "common/shading/surface.hpp"

namespace raystep {

struct GlassSettings {
    TraceSettings trace;  // chapter 07's depth limit and weight cut-off
    FresnelModel fresnel = FresnelModel::exact;
    bool glass_shadows = false;  // shadow rays through glass: on when the scene has glass
};

inline GlassSettings glass_settings_for(const Scene& scene, int max_depth)
{
    return {trace_settings_for(scene, max_depth), FresnelModel::exact, has_transparent_objects(scene)};
}

//! region split
// How a transparent surface divides its light, for a ray in direction d meeting it at the
// facing normal n. A ray leaving the object crosses into the medium around it.
struct Split {
    IndexPair indices;
    float reflectance;  // Fresnel's share reflected, 1 under total internal reflection
    std::optional<vec3> transmitted;
};

inline Split split_at(const Media& media, int object, const Material& m, bool enters,
                      const vec3& d, const vec3& n, FresnelModel model)
{
    const IndexPair ni = indices_at(media, object, m.refractive_index, enters);
    const float cos_i = -glm::dot(d, n);
    const std::optional<vec3> t = refract(d, n, ni.n1 / ni.n2);
    return {ni, t ? fresnel(model, ni.n1, ni.n2, cos_i) : 1.0f, t};
}
//! endregion

inline vec3 trace_glass(const Scene& scene, const Ray& ray, const Media& media, int depth, float weight,
                        const GlassSettings& settings, Counters& tally);

// The light from the lights at s: chapter 06's, or with shadows through glass.
inline vec3 local_light(const Scene& scene, const Surface& s, const GlassSettings& settings, Counters& counters)
{
    return settings.glass_shadows ? direct_light_through_glass(scene, s, counters)
                                  : direct_light(scene, s, counters);
}

// Chapter 07's shade, word for word, for an opaque surface (its recursion is trace_glass).
inline vec3 shade_opaque(const Scene& scene, const Ray& ray, const Surface& s, const Media& media,
                         int depth, float weight, const GlassSettings& settings, Counters& tally)
{
    const vec3 local = local_light(scene, s, settings, tally);
    const float k = s.material.reflectivity;
    if (k == 0.0f) return local;
    vec3 colour = (1.0f - k) * local;
    if (depth < settings.trace.max_depth && weight * k >= settings.trace.min_weight) {
        const vec3 r = glm::reflect(ray.direction, s.normal);
        ++tally.reflection_rays;
        const Ray reflected{offset_ray_origin(s.point, s.error, s.normal, r), r};
        colour += k * trace_glass(scene, reflected, media, depth + 1, weight * k, settings, tally);
    }
    return colour;
}

//! region shade_glass
// A transparent surface (transparency tau, reflectivity k): of its light, (1 - tau) is an
// opaque surface's, chapter 07's mix of local and mirror light; tau is Fresnel's mix of the
// reflected and the transmitted ray. The two reflections go in one ray:
//     colour = (1-tau)(1-k) local + ((1-tau) k + tau R) reflected + tau (1-R) transmitted
// The shares add up to 1, so a transparent surface sends no more light than the brightest
// of its parts, and chapter 07's weight cut-off still holds: each branch is traced only if its
// path weight (the product of the shares along the path) is above it.
inline vec3 shade_glass(const Scene& scene, const Ray& ray, const Surface& s, const Media& media,
                        int depth, float weight, const GlassSettings& settings, Counters& tally)
{
    const Material& m = s.material;
    const Split split = split_at(media, s.object, m, s.entering, ray.direction, s.normal, settings.fresnel);
    ++tally.fresnel_terms;
    if (!split.transmitted) ++tally.total_internal_reflections;

    const float tau = m.transparency, k = m.reflectivity;
    const float reflected_share = (1.0f - tau) * k + tau * split.reflectance;
    const float transmitted_share = tau * (1.0f - split.reflectance);
    vec3 colour(0.0f);
    if (tau < 1.0f) colour = (1.0f - tau) * (1.0f - k) * local_light(scene, s, settings, tally);
    const bool deeper = depth < settings.trace.max_depth;
    if (deeper && reflected_share > 0.0f && weight * reflected_share >= settings.trace.min_weight) {
        const vec3 r = glm::reflect(ray.direction, s.normal);
        ++tally.reflection_rays;
        const Ray reflected{offset_ray_origin(s.point, s.error, s.normal, r), r};
        colour += reflected_share *
                  trace_glass(scene, reflected, media, depth + 1, weight * reflected_share, settings, tally);
    }
    if (split.transmitted && deeper && transmitted_share > 0.0f &&
        weight * transmitted_share >= settings.trace.min_weight) {
        const vec3 t = *split.transmitted;
        ++tally.refraction_rays[static_cast<std::size_t>(depth + 1)];
        // The far side of the surface: offset_ray_origin pushes against n, since t . n < 0.
        const Ray transmitted{offset_ray_origin(s.point, s.error, s.normal, t), t};
        const Media beyond = media.crossed(s.object, m.refractive_index, s.entering, m.absorption);
        colour += transmitted_share *
                  trace_glass(scene, transmitted, beyond, depth + 1, weight * transmitted_share, settings, tally);
    }
    return colour;
}
//! endregion

//! region trace_glass
// The colour seen along `ray` from inside `media`: the closest hit's shade, dimmed by what
// the medium absorbs on the way there; or the background.
inline vec3 trace_glass(const Scene& scene, const Ray& ray, const Media& media, int depth, float weight,
                        const GlassSettings& settings, Counters& tally)
{
    ++tally.per_depth[static_cast<std::size_t>(depth)];
    const std::optional<Hit> hit = closest_hit(ray, scene, tally);
    if (!hit) return scene.background;
    const Surface s = surface_at(scene, ray, *hit);
    const vec3 colour = s.material.transparency == 0.0f
                            ? shade_opaque(scene, ray, s, media, depth, weight, settings, tally)
                            : shade_glass(scene, ray, s, media, depth, weight, settings, tally);
    if (media.absorption() == vec3(0.0f)) return colour;
    return colour * beer_lambert(media.absorption(), hit->t * glm::length(ray.direction));
}
//! endregion

}  // namespace raystep
