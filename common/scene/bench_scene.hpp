// The benchmark scene, shared by chapter 07 (which renders it with --scene bench)
// and chapter 10 (which renders it fast and compares with chapter 07). Five spheres on a huge
// ground sphere (four resting on it, one floating), two lights, reflections to depth 4, the
// seed's camera at 640x480.
// Every value here is part of the benchmark's definition: change none of them.
#pragma once

#include "common/scene/placement.hpp"
#include "common/scene/scene.hpp"

namespace raystep {

inline constexpr int kBenchMaxDepth = 4;  // reflection rays up to depth 4

inline Scene bench_scene()
{
    Scene scene;
    scene.background = vec3(0.10f, 0.14f, 0.28f);
    // The Phong weights of every object; only the colour and the reflectivity vary.
    auto material = [](vec3 colour, float reflectivity) {
        return make_material(colour, 0.9f, 0.6f, 32.0f, reflectivity);
    };
    const Sphere ground{{0.0f, 5150.0f, 300.0f}, 5000.0f};
    scene.add_sphere(ground, material({0.55f, 0.55f, 0.50f}, 0.3f));
    auto resting = [&](double x, double z, double r, vec3 colour, float reflectivity) {
        scene.add_sphere(resting_on_sphere(ground, x, z, r), material(colour, reflectivity));
    };
    resting(0.0, 100.0, 150.0, {0.9f, 0.2f, 0.2f}, 0.5f);
    resting(-330.0, 0.0, 100.0, {0.2f, 0.8f, 0.3f}, 0.3f);
    resting(320.0, -50.0, 110.0, {0.2f, 0.3f, 0.9f}, 0.4f);
    resting(-120.0, -250.0, 50.0, {0.9f, 0.8f, 0.2f}, 0.0f);
    scene.add_sphere({{120.0f, -250.0f, 450.0f}, 180.0f}, material({0.9f, 0.9f, 0.9f}, 0.5f));
    scene.lights.push_back({{-500.0f, -600.0f, -300.0f}, vec3(0.8f)});
    scene.lights.push_back({{400.0f, -500.0f, 100.0f}, vec3(0.5f, 0.5f, 0.45f)});
    return scene;
}

}  // namespace raystep
