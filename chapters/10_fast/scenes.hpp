// The scenes chapter 10 renders: chapter 07's gallery, chapter 09's gallery with glass, the bench
// scene (chapters/07_reflections/scenes.hpp) and the scaling scenes, N seeded random spheres standing on
// the bench scene's ground.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "chapters/07_reflections/reflections.hpp"
#include "chapters/07_reflections/scenes.hpp"
#include "chapters/09_refraction/scenes.hpp"
#include "common/maths/random.hpp"
#include "common/scene/scene.hpp"

namespace raystep {

// N spheres resting on the bench ground, spread over the part of it the camera sees (farther
// rows wider), radii shrinking as N grows so the ground stays visible; one in four is a
// mirror of reflectivity 0.4; the bench's Phong weights. The same N always gives the same scene.
inline Scene random_scene(int count, std::uint64_t seed = 2001)
{
    const Scene bench = bench_scene();
    Scene s = bench;  // the ground (sphere 0), the lights, the background
    s.objects.resize(1);
    const Sphere ground = std::get<Sphere>(s.objects[0].shape);
    Random random(seed + static_cast<std::uint64_t>(count));  // common/maths/random.hpp
    const float scale = std::sqrt(50.0f / static_cast<float>(count));
    for (int i = 0; i < count; ++i) {
        const float z = random.uniform_float(-300.0f, 2700.0f);
        const float half_width = 500.0f + 0.8f * (z + 600.0f);
        const float x = random.uniform_float(-half_width, half_width);
        const float r = scale * random.uniform_float(20.0f, 70.0f);
        Material m = bench.objects[0].material;
        m.colour = {random.uniform_float(0.15f, 0.95f), random.uniform_float(0.15f, 0.95f),
                    random.uniform_float(0.15f, 0.95f)};
        m.reflectivity = random.next() % 4 == 0 ? 0.4f : 0.0f;
        s.add(resting_on_sphere(ground, x, z, r), m);
    }
    return s;
}

inline const std::vector<std::string>& scene_names()
{
    static const std::vector<std::string> names{"chapter07", "bench", "random50", "random500",
                                                "random5000", "glass"};
    return names;
}

inline Scene scene_by_name(const std::string& name)
{
    if (name == "chapter07") return gallery_scene();  // 07_reflections' default
    if (name == "glass") return glass_gallery_scene();  // 09_refraction's default
    if (name == "bench") return bench_scene();
    if (name == "random50") return random_scene(50);
    if (name == "random500") return random_scene(500);
    if (name == "random5000") return random_scene(5000);
    throw SettingError("unknown scene '" + name + "'");
}

// The depth a scene is drawn to: chapter 07's default, 4 (kBenchMaxDepth), and for the glass
// scene chapter 09's, the most there is: its weight cut-off ends nearly every glass path sooner.
inline int max_depth_for(const std::string& name)
{
    return name == "glass" ? kMaxDepthLimit : kBenchMaxDepth;
}

}  // namespace raystep
