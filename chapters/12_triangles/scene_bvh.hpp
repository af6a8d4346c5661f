// Chapter 12: the scene's closest hit and shadow query through a bounding volume hierarchy
// (bvh.hpp). A model is thousands of triangles, and chapter 02's loop tests every object for
// every ray; the tree lets a ray test only the few whose boxes it passes through. What has a
// box goes into the tree (spheres and triangles); a plane has none (it is infinite), so the few
// planes are tested one by one beside it, as before.
//
// The answers are chapter 02's: the same nearest hit, and on a tie the object that comes
// first in the scene (the loop keeps only strictly nearer hits), so the picture is the one the
// plain loop draws (tests/unit/chapters/12_triangles/test_scene_bvh.cpp compares them).
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include "chapters/12_triangles/box.hpp"
#include "chapters/12_triangles/bvh.hpp"
#include "common/scene/counters.hpp"
#include "common/scene/scene.hpp"
#include "common/shapes/triangle.hpp"

namespace raystep {

// The tree's own work, beside the scene's counters: boxes tested.
struct TreeCounters {
    std::uint64_t nodes_visited = 0;
};

class SceneBvh {
public:
    explicit SceneBvh(const Scene& scene) : scene_(scene)
    {
        std::vector<triangles::BoundingBox> boxes;
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            const Shape& shape = scene.objects[i].shape;
            if (std::holds_alternative<Plane>(shape)) {
                planes_.push_back(static_cast<int>(i));
                continue;
            }
            boxes.push_back(std::visit([](const auto& s) { return box_of_bounded(s); }, shape));
            bounded_.push_back(static_cast<int>(i));
        }
        bvh_ = triangles::build_bvh(boxes);
    }

    const triangles::Bvh& tree() const { return bvh_; }
    std::size_t bounded_objects() const { return bounded_.size(); }

    //! region closest_through_bvh
    std::optional<Hit> closest_hit(const Ray& ray, Counters& counters, TreeCounters& tree,
                                   float tmin = 0.0f) const
    {
        const RayForms forms(ray);
        triangles::TraversalCounters walked;
        float closest_t = INFINITY;
        int closest = -1;
        const std::optional<triangles::BvhHit> hit = triangles::closest(
            bvh_, forms.box, INFINITY, walked,
            [&](int k, float /*bound*/) { return test(forms, bounded_[std::size_t(k)], tmin); });
        if (hit) {
            closest_t = hit->t;
            closest = bounded_[static_cast<std::size_t>(hit->primitive)];
        }
        for (const int i : planes_) {  // a tie goes to the object that comes first
            ++walked.primitives_tested;
            const std::optional<float> t = test(forms, i, tmin);
            if (t && (*t < closest_t || (*t == closest_t && i < closest))) {
                closest_t = *t;
                closest = i;
            }
        }
        count(walked, counters, tree);
        if (closest < 0) return std::nullopt;
        ++counters.hits;
        return Hit{closest_t, closest};
    }
    //! endregion

    // Is anything closer than `distance` along the ray (a shadow ray toward its light)?
    bool occluded(const Ray& ray, float distance, Counters& counters, TreeCounters& tree) const
    {
        const RayForms forms(ray);
        triangles::TraversalCounters walked;
        bool blocked = false;
        for (const int i : planes_) {  // few, and often the blocker: first
            ++walked.primitives_tested;
            const std::optional<float> t = test(forms, i, 0.0f);
            if (t && *t < distance) {
                blocked = true;
                break;
            }
        }
        if (!blocked)
            blocked = triangles::any(bvh_, forms.box, distance, walked, [&](int k, float /*bound*/) {
                return test(forms, bounded_[static_cast<std::size_t>(k)], 0.0f);
            });
        count(walked, counters, tree);
        counters.hits += blocked;
        return blocked;
    }

private:
    // What the tests need of a ray, worked out once for every object it meets: its reciprocal
    // for the boxes, its shear for the watertight triangle test, its length squared for spheres.
    struct RayForms {
        explicit RayForms(const Ray& r)
            : ray(r), box(triangles::make_box_ray(r)),
              sheared(make_watertight_ray(r.origin, r.direction)), a(glm::dot(r.direction, r.direction))
        {
        }
        Ray ray;
        triangles::BoxRay box;
        WatertightRay sheared;
        float a;
    };

    static triangles::BoundingBox box_of_bounded(const Triangle& t) { return triangles::box_of(t); }
    static triangles::BoundingBox box_of_bounded(const Sphere& s) { return triangles::box_of(s); }
    static triangles::BoundingBox box_of_bounded(const Plane&) { return {}; }  // never: planes stay out

    std::optional<float> test(const RayForms& forms, int object, float tmin) const
    {
        const Shape& shape = scene_.objects[static_cast<std::size_t>(object)].shape;
        if (const Triangle* tri = std::get_if<Triangle>(&shape)) {
            const std::optional<TriangleHit> hit = intersect_watertight(*tri, forms.sheared, tmin);
            if (!hit) return std::nullopt;
            return hit->t;
        }
        return std::visit([&](const auto& s) { return intersect(s, forms.ray, forms.a, tmin); }, shape);
    }

    void count(const triangles::TraversalCounters& walked, Counters& counters, TreeCounters& tree) const
    {
        counters.intersection_tests += static_cast<std::uint64_t>(walked.primitives_tested);
        tree.nodes_visited += static_cast<std::uint64_t>(walked.nodes_visited);
    }

    const Scene& scene_;
    triangles::Bvh bvh_;
    std::vector<int> bounded_;  // the tree's primitive k is the scene's object bounded_[k]
    std::vector<int> planes_;
};

}  // namespace raystep
