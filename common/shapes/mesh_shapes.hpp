// Introduced in chapter 12 (triangles).
// Triangle meshes made by a program: two closed ones, an icosphere (an icosahedron whose faces
// are split into four, again and again, with the new corners pushed out onto the sphere) and a
// cube, and an open one, a terrain (a height field over a square grid), as large as asked.
// Each corner is stored once and the triangles refer to it by index, so two triangles that
// share an edge share its two corners bit for bit: the meshes have no cracks of their own, and
// a ray that slips between two triangles shows a crack in the intersection test, not the mesh.
// Every triangle runs counter-clockwise seen from outside, so its geometric normal points out.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "common/maths/vec.hpp"
#include "common/shapes/mesh.hpp"

namespace raystep {

// The corners are built on the unit sphere in double, then scaled, moved and rounded to float
// once each: a corner's float value is decided in one place and every triangle uses it.
inline std::vector<vec3> placed(const std::vector<dvec3>& unit, const dvec3& centre, double size)
{
    std::vector<vec3> out;
    out.reserve(unit.size());
    for (const dvec3& p : unit) out.push_back(vec3(centre + size * p));
    return out;
}

// The twelve corners of an icosahedron are the cyclic permutations of (0, +-1, +-phi): three
// golden rectangles at right angles. Its twenty faces, counter-clockwise from outside.
inline void icosahedron(std::vector<dvec3>& corners, std::vector<std::array<int, 3>>& faces)
{
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    corners = {{-1, phi, 0}, {1, phi, 0},  {-1, -phi, 0}, {1, -phi, 0},
               {0, -1, phi}, {0, 1, phi},  {0, -1, -phi}, {0, 1, -phi},
               {phi, 0, -1}, {phi, 0, 1},  {-phi, 0, -1}, {-phi, 0, 1}};
    for (dvec3& c : corners) c = glm::normalize(c);
    faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
             {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
             {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
             {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
}

// The corner halfway along the edge (i, j), pushed onto the unit sphere: made once per edge
// (the map remembers it), so the two triangles on either side of the edge share it.
inline int midpoint(std::vector<dvec3>& corners, std::map<std::pair<int, int>, int>& made, int i,
                    int j)
{
    const std::pair<int, int> edge = i < j ? std::pair(i, j) : std::pair(j, i);
    const auto found = made.find(edge);
    if (found != made.end()) return found->second;
    const dvec3 m = glm::normalize(corners[static_cast<std::size_t>(i)] +
                                   corners[static_cast<std::size_t>(j)]);
    corners.push_back(m);
    const int index = static_cast<int>(corners.size()) - 1;
    made.emplace(edge, index);
    return index;
}

// Each face (a, b, c) becomes four: one at each corner and one in the middle, all keeping the
// counter-clockwise order.
inline std::vector<std::array<int, 3>> subdivide(std::vector<dvec3>& corners,
                                                 const std::vector<std::array<int, 3>>& faces)
{
    std::map<std::pair<int, int>, int> made;
    std::vector<std::array<int, 3>> out;
    out.reserve(4 * faces.size());
    for (const std::array<int, 3>& f : faces) {
        const int ab = midpoint(corners, made, f[0], f[1]);
        const int bc = midpoint(corners, made, f[1], f[2]);
        const int ca = midpoint(corners, made, f[2], f[0]);
        out.push_back({f[0], ab, ca});
        out.push_back({f[1], bc, ab});
        out.push_back({f[2], ca, bc});
        out.push_back({ab, bc, ca});
    }
    return out;
}

// An icosphere of `level` subdivisions: 10 * 4^level + 2 corners and 20 * 4^level triangles,
// all corners at `radius` from `centre` (before rounding to float).
inline Mesh icosphere(int level, const dvec3& centre = dvec3(0.0), double radius = 1.0)
{
    std::vector<dvec3> corners;
    std::vector<std::array<int, 3>> faces;
    icosahedron(corners, faces);
    for (int i = 0; i < level; ++i) faces = subdivide(corners, faces);
    Mesh mesh;
    mesh.vertices = placed(corners, centre, radius);
    mesh.triangles = std::move(faces);
    return mesh;
}

// An axis-aligned cube of half-width `half`: eight corners, each face two triangles that share
// its diagonal from corner 0 of the face to corner 2.
inline Mesh cube(const dvec3& centre = dvec3(0.0), double half = 1.0)
{
    // Corner i has x = +1 if bit 0 of i is set, y if bit 1, z if bit 2 (else -1).
    std::vector<dvec3> corners;
    corners.reserve(8);
    for (int i = 0; i < 8; ++i)
        corners.emplace_back((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    // Each face's four corners, counter-clockwise seen from outside.
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6},   // -z, +z
                             {0, 1, 5, 4}, {2, 6, 7, 3},   // -y, +y
                             {0, 4, 6, 2}, {1, 3, 7, 5}};  // -x, +x
    std::vector<std::array<int, 3>> triangles;
    for (const auto& f : faces) {
        triangles.push_back({f[0], f[1], f[2]});
        triangles.push_back({f[0], f[2], f[3]});
    }
    Mesh mesh;
    mesh.vertices = placed(corners, centre, half);
    mesh.triangles = std::move(triangles);
    return mesh;
}

// ---- A terrain: heights over a square grid of cells x cells squares, each two triangles.
// The heights are value noise (Perlin, "An image synthesizer", SIGGRAPH 1985, in its simplest
// form): a pseudo-random height at every point of a coarse lattice, blended smoothly between
// them, at six scales, each half the size and half the height of the one before. Deterministic:
// the same mesh on every machine, and no table to store.

// A number in [0, 1) for the lattice point (i, j) at octave o: an integer hash (the "lowbias32"
// mixing function of C. Wellons, 2018), nothing more random than the picture needs.
inline double lattice_height(std::int64_t i, std::int64_t j, int octave)
{
    std::uint32_t h = static_cast<std::uint32_t>(i) * 0x9E3779B1u ^ static_cast<std::uint32_t>(j) * 0x85EBCA77u ^
                      static_cast<std::uint32_t>(octave) * 0xC2B2AE3Du;
    h ^= h >> 16;
    h *= 0x7FEB352Du;
    h ^= h >> 15;
    h *= 0x846CA68Bu;
    h ^= h >> 16;
    return h / 4294967296.0;
}

// The height at (u, v) in [0, 1]^2, in [0, 1]: the octaves' blended lattice heights, weighted
// 1, 1/2, 1/4, ... and divided by the weights' sum.
inline double terrain_height(double u, double v)
{
    double sum = 0.0, weights = 0.0, weight = 1.0, cells = 4.0;
    for (int octave = 0; octave < 6; ++octave, weight *= 0.5, cells *= 2.0) {
        const double x = u * cells, y = v * cells;
        const double fx = std::floor(x), fy = std::floor(y);
        const auto i = static_cast<std::int64_t>(fx), j = static_cast<std::int64_t>(fy);
        auto smooth = [](double f) { return f * f * (3.0 - 2.0 * f); };  // flat at both ends
        const double sx = smooth(x - fx), sy = smooth(y - fy);
        const double below = lattice_height(i, j, octave) + sx * (lattice_height(i + 1, j, octave) - lattice_height(i, j, octave));
        const double above = lattice_height(i, j + 1, octave) +
                             sx * (lattice_height(i + 1, j + 1, octave) - lattice_height(i, j + 1, octave));
        sum += weight * (below + sy * (above - below));
        weights += weight;
    }
    return sum / weights;
}

// A terrain of 2 * cells^2 triangles over the square of side `size` centred on `centre`, in its
// xz plane, heights from 0 to `height` above it. Above is -y, as in every scene here (y points
// down: common/scene/scene.hpp), and every triangle's geometric normal points up, to -y. cells from 1 to 4096 (33.5 million triangles).
inline Mesh terrain(int cells, const dvec3& centre = dvec3(0.0), double size = 1.0, double height = 0.25)
{
    if (cells < 1 || cells > 4096) throw std::invalid_argument("terrain: cells must be 1 to 4096");
    const int side = cells + 1;  // corners along one edge
    std::vector<dvec3> corners;
    corners.reserve(static_cast<std::size_t>(side) * side);
    for (int row = 0; row < side; ++row)
        for (int column = 0; column < side; ++column) {
            const double u = static_cast<double>(column) / cells, v = static_cast<double>(row) / cells;
            corners.emplace_back((u - 0.5) * size, -height * terrain_height(u, v), (v - 0.5) * size);
        }
    std::vector<std::array<int, 3>> triangles;
    triangles.reserve(2 * static_cast<std::size_t>(cells) * cells);
    for (int row = 0; row < cells; ++row)
        for (int column = 0; column < cells; ++column) {
            const int near_left = row * side + column, near_right = near_left + 1;
            const int far_left = near_left + side, far_right = far_left + 1;
            // "Far" is toward +z, "right" toward +x: (dx, 0, dz) x (0, 0, dz) = (0, -dx dz, 0),
            // so both triangles' normals point up (-y).
            triangles.push_back({near_left, far_right, far_left});
            triangles.push_back({near_left, near_right, far_right});
        }
    Mesh mesh;
    mesh.vertices = placed(corners, centre, 1.0);
    mesh.triangles = std::move(triangles);
    return mesh;
}

}  // namespace raystep
