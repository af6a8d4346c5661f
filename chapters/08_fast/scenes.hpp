// The scenes chapter 08 renders: the bench scene of issue 5 (common/scene/bench_scene.hpp) and the
// scaling scenes, N seeded random spheres on the same ground, as spheres in a flat list.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "chapters/07_reflections/scenes.hpp"
#include "common/scene/bench_scene.hpp"
#include "common/shell/errors.hpp"
#include "common/scene/light.hpp"
#include "common/scene/material.hpp"
#include "common/maths/random.hpp"
#include "common/shapes/sphere.hpp"
#include "common/scene/scene.hpp"
#include "common/scene/validate.hpp"
#include "common/maths/vec.hpp"

namespace raystep {

struct SphereScene {
    std::vector<Sphere> spheres;
    std::vector<Material> materials;  // materials[i] belongs to spheres[i]
    std::vector<Plane> planes;        // chapter 07's gallery has a floor; tested after spheres
    std::vector<Material> plane_materials;
    std::vector<Checker> plane_checkers;
    std::vector<PointLight> lights;
    vec3 background{0.10f, 0.14f, 0.28f};
    int max_depth = 4;  // reflection rays after the primary ray, at most
};

// Chapter 07's scene type, and back.
inline SphereScene from_scene(const Scene& scene, int max_depth)
{
    SphereScene s;
    s.spheres = scene.spheres;
    s.materials = scene.sphere_materials;
    s.planes = scene.planes;
    s.plane_materials = scene.plane_materials;
    s.plane_checkers = scene.plane_checkers;
    s.lights = scene.lights;
    s.background = scene.background;
    s.max_depth = max_depth;
    return s;
}

inline Scene to_scene(const SphereScene& s)
{
    Scene scene;
    for (std::size_t i = 0; i < s.spheres.size(); ++i) scene.add_sphere(s.spheres[i], s.materials[i]);
    for (std::size_t i = 0; i < s.planes.size(); ++i)
        scene.add_plane(s.planes[i], s.plane_materials[i], s.plane_checkers[i]);
    scene.lights = s.lights;
    scene.background = s.background;
    return scene;
}

// Every value checked before anything is drawn (common/scene/scene.hpp's checks).
inline void validate(const SphereScene& s) { validate(to_scene(s)); }

// The bench scene of issue 5: chapter 07's common/scene/bench_scene.hpp, the single definition.
inline SphereScene bench_spheres() { return from_scene(bench_scene(), kBenchMaxDepth); }

// Where a sphere of radius r resting on the bench ground above (x, z) has its centre, as
// common/scene/bench_scene.hpp places its spheres: in double, rounded once.
inline vec3 resting_centre(const Sphere& ground, double x, double z, double r)
{
    const double R = ground.radius, cx = ground.center.x, cy = ground.center.y, cz = ground.center.z;
    const double top = cy - std::sqrt(R * R - (x - cx) * (x - cx) - (z - cz) * (z - cz));
    return {float(x), float(top - r), float(z)};
}

inline Material bench_material(vec3 colour, float reflectivity)
{
    Material m = bench_scene().sphere_materials[0];  // the bench's Phong weights
    m.colour = colour;
    m.reflectivity = reflectivity;
    return m;
}

// N spheres resting on the bench ground, spread over the part of it the camera sees (farther
// rows wider), radii shrinking as N grows so the ground stays visible; one in four is a
// mirror of reflectivity 0.4. The same N always gives the same scene.
inline SphereScene random_scene(int count, std::uint64_t seed = 2001)
{
    SphereScene s = bench_spheres();  // the ground (sphere 0), the lights, the background
    s.spheres.resize(1);
    s.materials.resize(1);
    const Sphere ground = s.spheres[0];
    Random random(seed + static_cast<std::uint64_t>(count));  // common/maths/random.hpp
    const float scale = std::sqrt(50.0f / static_cast<float>(count));
    for (int i = 0; i < count; ++i) {
        const float z = random.uniform_float(-300.0f, 2700.0f);
        const float half_width = 500.0f + 0.8f * (z + 600.0f);
        const float x = random.uniform_float(-half_width, half_width);
        const float r = scale * random.uniform_float(20.0f, 70.0f);
        const vec3 colour{random.uniform_float(0.15f, 0.95f), random.uniform_float(0.15f, 0.95f),
                          random.uniform_float(0.15f, 0.95f)};
        const float reflectivity = random.next() % 4 == 0 ? 0.4f : 0.0f;
        s.spheres.push_back({resting_centre(ground, x, z, r), r});
        s.materials.push_back(bench_material(colour, reflectivity));
    }
    return s;
}

inline const std::vector<std::string>& scene_names()
{
    static const std::vector<std::string> names{"chapter07", "bench", "random50", "random500",
                                                "random5000"};
    return names;
}

inline SphereScene scene_by_name(const std::string& name)
{
    if (name == "chapter07") return from_scene(gallery_scene(), 4);  // 07_reflections' default
    if (name == "bench") return bench_spheres();
    if (name == "random50") return random_scene(50);
    if (name == "random500") return random_scene(500);
    if (name == "random5000") return random_scene(5000);
    throw UsageError("--scene: unknown scene '" + name + "'");
}

}  // namespace raystep
