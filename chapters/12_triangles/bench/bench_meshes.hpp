// The mesh bench's meshes, by name: Wuson (assimp-testmodels' WusonOBJ.obj), icosphereN
// (level N, 20 * 4^N triangles) and terrainN (N x N squares, 2 N^2 triangles), each placed in
// front of the eye with the light its shadow rays go to.
#pragma once

#include <string>

#include "chapters/12_triangles/triangle_scene.hpp"
#include "common/scene/obj_file.hpp"
#include "common/shapes/mesh_shapes.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/errors.hpp"
#include "common/shell/report.hpp"

namespace raystep::bench {

inline const std::string kWuson = "/usr/share/assimp/models/OBJ/WusonOBJ.obj";

struct BenchMesh {
    std::string name;
    Mesh mesh;
    vec3 light;            // where the shadow rays go
    double made_ms = 0.0;  // read or generated
};

// Up (y points down) and to the left, in front of the eye; the terrain's low over the hills,
// so that they cast shadows on each other.
inline const vec3 kLight{-1500.0f, -800.0f, -200.0f};
inline const vec3 kLowLight{-3000.0f, -200.0f, 1000.0f};

// "icosphere8" -> 8, for a name starting with `prefix` and a whole number in [min, max] after it.
inline bool numbered(const std::string& name, const std::string& prefix, int min, int max, int& n)
{
    if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size()) return false;
    n = parse_int("--meshes: " + prefix, name.substr(prefix.size()), min, max);
    return true;
}

// The kind of mesh a name asks for, and its number (a level, or squares along a side); a
// name that is none of them is refused before any work.
enum class MeshKind { wuson, icosphere, terrain };

inline MeshKind kind_of(const std::string& name, int& n)
{
    if (name == "wuson") return MeshKind::wuson;
    if (numbered(name, "icosphere", 0, 9, n)) return MeshKind::icosphere;
    if (numbered(name, "terrain", 1, 2048, n)) return MeshKind::terrain;
    throw UsageError("--meshes: unknown mesh '" + name + "' (wuson, icosphere0 to icosphere9, terrain1 to terrain2048)");
}

// Each mesh in front of the eye, (0, 0, -600), looking along +z: the model and the icosphere
// in the middle of the picture, the terrain's hills (y points down: +y is below the eye) from
// under the eye to the horizon.
inline BenchMesh mesh_named(const std::string& name)
{
    Stopwatch watch;
    BenchMesh m{name, {}, kLight, 0.0};
    int n = 0;
    switch (kind_of(name, n)) {
    case MeshKind::wuson:
        try {
            m.mesh = placed_in_box(turned_upright(read_obj_file(kWuson).mesh, 2.4), {0.0f, 0.0f, 0.0f}, 700.0f);
        } catch (const SceneError& e) {
            throw UsageError(e.what());
        }
        break;
    case MeshKind::icosphere: m.mesh = icosphere(n, dvec3(0.0), 350.0); break;
    case MeshKind::terrain:
        m.mesh = terrain(n, dvec3(0.0, 700.0, 1000.0), 3000.0, 600.0);
        m.light = kLowLight;
        break;
    }
    m.made_ms = watch.elapsed_ms();
    return m;
}

}  // namespace raystep::bench
