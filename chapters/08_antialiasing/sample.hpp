// One sample of a pixel: the ray through an offset inside it (chapters/08_antialiasing/
// patterns.hpp), traced into a linear colour, with the floor's checker point-sampled (as in
// chapter 07) or filtered over the sample's footprint (chapters/08_antialiasing/checker_filter.hpp).
#pragma once

#include "chapters/08_antialiasing/checker_filter.hpp"
#include "chapters/08_antialiasing/patterns.hpp"
#include "chapters/08_antialiasing/radiance.hpp"
#include "common/camera/camera.hpp"
#include "common/scene/scene.hpp"

namespace raystep {

// Everything a sample needs to know about the picture.
struct View {
    const Scene& scene;
    Camera camera;
    TraceSettings settings;
    bool filter_checker = false;
};

//! region sample_ray
// The ray through offset (u, v) of pixel (x, y): the camera's direction to the pixel's
// corner plus the offset, normalized per sample (the seed's table of corner directions
// cannot simply be shifted: a unit vector plus an offset is no longer unit length).
inline vec3 through_offset(const Camera& camera, int x, int y, const Offset& offset)
{
    return camera.through_pixel(x, y) + vec3(offset.u, offset.v, 0.0f);
}

inline Ray sample_ray(const Camera& camera, int x, int y, const Offset& offset)
{
    return {camera.eye, camera.to_world(glm::normalize(through_offset(camera, x, y, offset)))};
}
//! endregion

//! region sample
// The linear colour of one sample; `spacing` is the width of the sample's share of the pixel
// (1 for one sample, 1/k for a k x k pattern), the footprint the filtered checker averages over.
inline vec3 sample(const View& view, int x, int y, const Offset& offset, float spacing, Counters& tally)
{
    const Ray ray = sample_ray(view.camera, x, y, offset);
    if (!view.filter_checker) return radiance(view.scene, view.settings, ray, tally);
    const std::optional<Hit> hit = first_hit(view.scene, ray, tally);
    if (!hit) {
        ++tally.primary_rays;
        ++tally.per_depth[0];
        return view.scene.background;
    }
    // The checker filtered over the footprint needs the plane it lies on; anything else keeps
    // its colour at the point.
    const Object& o = view.scene.objects[static_cast<std::size_t>(hit->object)];
    const Plane* plane = std::get_if<Plane>(&o.shape);
    const vec3 colour = plane ? filtered_checker(*plane, o.checker, o.material.colour, view.camera,
                                                 through_offset(view.camera, x, y, offset), spacing,
                                                 ray.at(hit->t))
                              : colour_at(o, ray.at(hit->t));
    return radiance_with_colour(view.scene, view.settings, ray, *hit, colour, tally);
}
//! endregion

}  // namespace raystep
