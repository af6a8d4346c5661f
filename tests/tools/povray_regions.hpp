// The regions povray_compare measures, from our own scene: which surface each pixel's ray meets
// (sky, floor, spheres, mirrors, glass), whether a light it faces is blocked (shadows), and
// where a rounding could change the answer (edges). A pixel is at an edge when a neighbour's
// rays meet a different sequence of surfaces, checker squares or lit and blocked lights, all
// along the reflected and transmitted rays the renderer follows: there, a hit point moved by
// float's roundings (ours) against double's (POV-Ray's) can land on the other side of a
// silhouette, a square's border or a shadow's, and that pixel takes another colour altogether.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "chapters/09_refraction/glass_shadows.hpp"
#include "chapters/09_refraction/refraction.hpp"
#include "common/camera/camera.hpp"
#include "common/scene/scene_files.hpp"
#include "common/scene/scene.hpp"
#include "common/shading/shadows.hpp"
#include "common/shading/surface.hpp"

namespace raystep::regions {

enum class Region { sky, floor, shadows, spheres, mirrors, glass, edges };
inline constexpr std::size_t kRegions = 7;
inline constexpr std::array<const char*, kRegions> kNames{"sky", "floor", "shadows", "spheres",
                                                          "mirrors", "glass", "edges"};
inline constexpr std::size_t index(Region r) { return static_cast<std::size_t>(r); }

// A running hash (FNV-1a) of what a pixel's rays meet.
struct Path {
    std::uint64_t hash = 1469598103934665603ull;
    void add(std::int64_t v)
    {
        hash ^= static_cast<std::uint64_t>(v);
        hash *= 1099511628211ull;
    }
};

class Classifier {
public:
    Classifier(const Scene& scene, const PovSettings& drawn) : scene_(scene), drawn_(drawn) {}

    // The region of the pixel seen along `ray` before edges are marked, its path's hash, and
    // the object the ray meets first (-1: none).
    Region classify(const Ray& ray, Path& path, int& object)
    {
        Region region = Region::sky;
        object = -1;
        follow(ray, Media{}, 0, 1.0f, path, &region, &object);
        return region;
    }

private:
    // What lights reach surface s: per light, behind it (0), lit (1), blocked (2) or dimmed by
    // glass (3). Whether any light is blocked or dimmed comes back too.
    bool add_lights(const Surface& s, Path& path)
    {
        bool shadowed = false;
        if (drawn_.lighting != PovLighting::shadowed) return false;
        const vec3 origin = shadow_origin(s);
        for (const PointLight& l : scene_.lights) {
            ShadowRay shadow;
            int state = 0;
            if (shadow_ray_toward(s, origin, l, shadow)) {
                const vec3 through = drawn_.glass ? transmittance(shadow.ray, shadow.distance, scene_, counters_)
                                                  : vec3(occluded(shadow.ray, shadow.distance, scene_, counters_) ? 0.0f : 1.0f);
                state = through == vec3(1.0f) ? 1 : through == vec3(0.0f) ? 2 : 3;
            }
            shadowed = shadowed || state >= 2;
            path.add(state);
        }
        return shadowed;
    }

    void follow(const Ray& ray, const Media& media, int depth, float weight, Path& path, Region* region = nullptr,
                int* object = nullptr)
    {
        const std::optional<Hit> hit = closest_hit(ray, scene_, counters_);
        path.add(hit ? hit->object : -1);
        if (!hit) return;
        if (object) *object = hit->object;
        const Surface s = surface_at(scene_, ray, *hit);
        const Object& o = scene_.objects[static_cast<std::size_t>(hit->object)];
        if (has_pattern(o.checker)) path.add(s.material.colour == o.checker.other_colour ? 1 : 0);
        const bool shadowed = add_lights(s, path);
        const bool is_glass = drawn_.glass && s.material.transparency > 0.0f;
        const float k = drawn_.reflections ? s.material.reflectivity : 0.0f;
        if (region) *region = region_of(o, is_glass, k, shadowed);
        float reflected = k, transmitted = 0.0f;
        std::optional<Split> split;
        if (is_glass) {
            split = split_at(media, s.object, s.material, s.entering, ray.direction, s.normal, FresnelModel::exact);
            const float tau = s.material.transparency;
            reflected = (1.0f - tau) * k + tau * split->reflectance;
            transmitted = split->transmitted ? tau * (1.0f - split->reflectance) : 0.0f;
        }
        const bool deeper = depth < drawn_.max_depth;
        if (deeper && reflected > 0.0f && weight * reflected >= drawn_.min_weight) {
            const vec3 r = glm::reflect(ray.direction, s.normal);
            follow({offset_ray_origin(s.point, s.error, s.normal, r), r}, media, depth + 1, weight * reflected, path);
        }
        if (deeper && transmitted > 0.0f && weight * transmitted >= drawn_.min_weight) {
            const vec3 t = *split->transmitted;
            const Media beyond =
                media.crossed(s.object, s.material.refractive_index, s.entering, s.material.absorption);
            follow({offset_ray_origin(s.point, s.error, s.normal, t), t}, beyond, depth + 1, weight * transmitted,
                   path);
        }
    }

    static Region region_of(const Object& o, bool is_glass, float k, bool shadowed)
    {
        if (std::holds_alternative<Plane>(o.shape)) return shadowed ? Region::shadows : Region::floor;
        if (is_glass) return Region::glass;
        if (k > 0.0f) return Region::mirrors;
        return shadowed ? Region::shadows : Region::spheres;
    }

    const Scene& scene_;
    PovSettings drawn_;
    Counters counters_;
};

// Every pixel's region, edges marked (a pixel whose path differs from a neighbour's), and the
// object its ray meets first.
struct RegionMap {
    std::vector<Region> region;
    std::vector<int> object;
};

inline RegionMap region_map(const Scene& scene, const Camera& camera, const PovSettings& drawn)
{
    Classifier classifier(scene, drawn);
    const std::size_t w = static_cast<std::size_t>(camera.width), h = static_cast<std::size_t>(camera.height);
    RegionMap map{std::vector<Region>(w * h), std::vector<int>(w * h)};
    std::vector<std::uint64_t> hash(w * h);
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            Path path;
            const std::size_t i = static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x);
            map.region[i] = classifier.classify({camera.eye, camera.direction(x, y)}, path, map.object[i]);
            hash[i] = path.hash;
        }
    const std::vector<Region> before = map.region;
    for (std::size_t y = 0; y < h; ++y)
        for (std::size_t x = 0; x < w; ++x) {
            const std::size_t i = y * w + x;
            const bool differs = (x > 0 && hash[i - 1] != hash[i]) || (x + 1 < w && hash[i + 1] != hash[i]) ||
                                 (y > 0 && hash[i - w] != hash[i]) || (y + 1 < h && hash[i + w] != hash[i]);
            // Glass is measured whole: through it, nearly every pixel is at some edge.
            if (differs && before[i] != Region::glass) map.region[i] = Region::edges;
        }
    return map;
}

}  // namespace raystep::regions
