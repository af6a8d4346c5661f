// A scene: spheres and planes, each with a material (common/scene/material.hpp), the point lights,
// and the colour of rays that miss everything. Chapters 04 to 07 draw scenes of this shape;
// each uses what it has learned so far (04 only the colours, 05 the lights, 07 reflectivity).
#pragma once

#include <string>
#include <vector>

#include "common/scene/checker.hpp"
#include "common/scene/light.hpp"
#include "common/scene/material.hpp"
#include "common/shapes/plane.hpp"
#include "common/shapes/sphere.hpp"
#include "common/scene/validate.hpp"

namespace raystep {

struct Scene {
    std::vector<Sphere> spheres;
    std::vector<Material> sphere_materials;  // one per sphere
    std::vector<Plane> planes;
    std::vector<Material> plane_materials;   // one per plane
    std::vector<Checker> plane_checkers;     // one per plane
    std::vector<PointLight> lights;
    vec3 background{0.0f};

    void add_sphere(const Sphere& s, const Material& m)
    {
        spheres.push_back(s);
        sphere_materials.push_back(m);
    }
    void add_plane(const Plane& p, const Material& m, const Checker& c = {})
    {
        planes.push_back(p);
        plane_materials.push_back(m);
        plane_checkers.push_back(c);
    }

    // Objects are numbered spheres first, then planes: Hit::object is such a number.
    int object_count() const { return static_cast<int>(spheres.size() + planes.size()); }
    bool is_sphere(int object) const { return object < static_cast<int>(spheres.size()); }
    std::size_t plane_index(int object) const
    {
        return static_cast<std::size_t>(object) - spheres.size();
    }
    const Material& material(int object) const
    {
        return is_sphere(object) ? sphere_materials[static_cast<std::size_t>(object)]
                                 : plane_materials[plane_index(object)];
    }

    // The surface colour at point p of the object: the material's, or a checker square's.
    vec3 colour_at(int object, const vec3& p) const
    {
        if (is_sphere(object)) return sphere_materials[static_cast<std::size_t>(object)].colour;
        const std::size_t i = plane_index(object);
        return checker_colour(planes[i], plane_checkers[i], plane_materials[i].colour, p);
    }
};

// Every value checked before anything is drawn: one bad number is one line on stderr (exit 2).
inline void validate(const Scene& scene)
{
    if (scene.sphere_materials.size() != scene.spheres.size() ||
        scene.plane_materials.size() != scene.planes.size() ||
        scene.plane_checkers.size() != scene.planes.size())
        throw UsageError("scene: every object needs exactly one material");
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
        const std::string name = "sphere " + std::to_string(i);
        validate(scene.spheres[i], name);
        validate(scene.sphere_materials[i], name);
    }
    for (std::size_t i = 0; i < scene.planes.size(); ++i) {
        const std::string name = "plane " + std::to_string(i);
        validate(scene.planes[i], name);
        validate(scene.plane_materials[i], name);
        require_non_negative(scene.plane_checkers[i].other_colour, name + ": checker colour");
        if (!(scene.plane_checkers[i].size >= 0.0f) || !std::isfinite(scene.plane_checkers[i].size))
            throw UsageError(name + ": checker size must be finite and not negative, got " +
                             Report::format(scene.plane_checkers[i].size, 6));
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        validate(scene.lights[i], "light " + std::to_string(i));
    require_non_negative(scene.background, "background");
}

}  // namespace raystep
