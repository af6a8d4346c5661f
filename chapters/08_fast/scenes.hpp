// The scenes chapter 08 renders: the bench scene of issue 5 (exact, so any peer can render the
// same work) and the scaling scenes, N seeded random spheres on the same ground.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "common/light.hpp"
#include "common/material.hpp"
#include "common/sphere.hpp"
#include "common/validate.hpp"
#include "common/vec.hpp"

namespace raystep {

struct SphereScene {
    std::vector<Sphere> spheres;
    std::vector<Material> materials;  // materials[i] belongs to spheres[i]
    std::vector<PointLight> lights;
    vec3 background{0.10f, 0.14f, 0.28f};
    int max_depth = 4;  // reflection rays after the primary ray, at most
};

inline void validate(const SphereScene& scene)
{
    if (scene.spheres.size() != scene.materials.size())
        throw UsageError("scene: one material per sphere");
    for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
        validate(scene.spheres[i], "sphere " + std::to_string(i));
        validate(scene.materials[i], "sphere " + std::to_string(i));
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        validate(scene.lights[i], "light " + std::to_string(i));
    require_non_negative(scene.background, "background");
}

namespace bench_ground {
inline constexpr double kRadius = 5000.0, kX = 0.0, kY = 5150.0, kZ = 300.0;
inline const vec3 kCenter{float(kX), float(kY), float(kZ)};
// Where a sphere of radius r resting on the ground above (x, z) has its centre: r above the
// ground's top, y = 5150 - sqrt(5000^2 - x^2 - (z - 300)^2) (y points down). Computed in
// double and rounded once, as chapter 07's common/bench_scene.hpp does.
inline vec3 resting_centre(double x, double z, double r)
{
    const double top = kY - std::sqrt(kRadius * kRadius - (x - kX) * (x - kX) - (z - kZ) * (z - kZ));
    return {float(x), float(top - r), float(z)};
}
}  // namespace bench_ground

inline Material bench_material(vec3 colour, float reflectivity)
{
    Material m;
    m.colour = colour;
    m.ambient = 0.1f;
    m.diffuse = 0.9f;
    m.specular = 0.6f;
    m.shininess = 32.0f;
    m.reflectivity = reflectivity;
    return m;
}

// Ground and lights every chapter-08 scene shares.
inline SphereScene bench_base()
{
    SphereScene s;
    s.spheres.push_back({bench_ground::kCenter, float(bench_ground::kRadius)});
    s.materials.push_back(bench_material({0.55f, 0.55f, 0.50f}, 0.3f));
    s.lights.push_back({{-500.0f, -600.0f, -300.0f}, vec3(0.8f)});
    s.lights.push_back({{400.0f, -500.0f, 100.0f}, {0.5f, 0.5f, 0.45f}});
    return s;
}

//! region bench_scene
inline SphereScene bench_spheres()
{
    SphereScene s = bench_base();
    auto resting = [&](double x, double z, double r, vec3 colour, float reflectivity) {
        s.spheres.push_back({bench_ground::resting_centre(x, z, r), float(r)});
        s.materials.push_back(bench_material(colour, reflectivity));
    };
    resting(0.0, 100.0, 150.0, {0.9f, 0.2f, 0.2f}, 0.5f);
    resting(-330.0, 0.0, 100.0, {0.2f, 0.8f, 0.3f}, 0.3f);
    resting(320.0, -50.0, 110.0, {0.2f, 0.3f, 0.9f}, 0.4f);
    resting(-120.0, -250.0, 50.0, {0.9f, 0.8f, 0.2f}, 0.0f);
    s.spheres.push_back({{120.0f, -250.0f, 450.0f}, 180.0f});
    s.materials.push_back(bench_material({0.9f, 0.9f, 0.9f}, 0.5f));
    return s;
}
//! endregion

// A tiny seeded generator (SplitMix64, Steele, Lea and Flood, OOPSLA 2014) with our own
// float conversion: std::uniform_real_distribution is not the same on every library, and
// the scaling scenes must be.
class SceneRandom {
public:
    explicit SceneRandom(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next()
    {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    // Uniform in [lo, hi), from the top 24 bits (exact in float).
    float uniform(float lo, float hi)
    {
        const float u = static_cast<float>(next() >> 40) * (1.0f / 16777216.0f);
        return lo + (hi - lo) * u;
    }

private:
    std::uint64_t state_;
};

// N spheres resting on the bench ground, spread over the part of it the camera sees (farther
// rows wider), radii shrinking as N grows so the ground stays visible; one in four is a
// mirror of reflectivity 0.4. The same N always gives the same scene.
inline SphereScene random_scene(int count, std::uint64_t seed = 2001)
{
    SphereScene s = bench_base();
    SceneRandom random(seed + static_cast<std::uint64_t>(count));
    const float scale = std::sqrt(50.0f / static_cast<float>(count));
    for (int i = 0; i < count; ++i) {
        const float z = random.uniform(-300.0f, 2700.0f);
        const float half_width = 500.0f + 0.8f * (z + 600.0f);
        const float x = random.uniform(-half_width, half_width);
        const float r = scale * random.uniform(20.0f, 70.0f);
        const vec3 colour{random.uniform(0.15f, 0.95f), random.uniform(0.15f, 0.95f),
                          random.uniform(0.15f, 0.95f)};
        const float reflectivity = random.next() % 4 == 0 ? 0.4f : 0.0f;
        s.spheres.push_back({bench_ground::resting_centre(x, z, r), r});
        s.materials.push_back(bench_material(colour, reflectivity));
    }
    return s;
}

inline const std::vector<std::string>& scene_names()
{
    static const std::vector<std::string> names{"bench", "random50", "random500", "random5000"};
    return names;
}

inline SphereScene scene_by_name(const std::string& name)
{
    if (name == "bench") return bench_spheres();
    if (name == "random50") return random_scene(50);
    if (name == "random500") return random_scene(500);
    if (name == "random5000") return random_scene(5000);
    throw UsageError("--scene: unknown scene '" + name + "'");
}

}  // namespace raystep
