// The primary rays' directions for chapter 10's packets: the direction table
// (common/camera/camera.hpp) as structure of arrays, a packet's directions turned with
// a camera that has turned (chapter 11), and the cone round each packet's directions
// (cones.hpp).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "chapters/10_fast/cones.hpp"
#include "chapters/10_fast/simd.hpp"
#include "common/camera/camera.hpp"

namespace raystep::fast {

using simd::floatv;
using simd::kLanes;

// The direction table (common/camera/camera.hpp) as structure of arrays, each row padded to
// a whole number of packets: three loads give a packet its directions.
struct DirectionTableSoA {
    int stride = 0;
    std::vector<float> x, y, z;

    explicit DirectionTableSoA(const Camera& camera) : stride((camera.width + kLanes - 1) / kLanes * kLanes)
    {
        const std::size_t n = static_cast<std::size_t>(stride) * static_cast<std::size_t>(camera.height);
        x.assign(n, 0.0f);
        y.assign(n, 0.0f);
        z.assign(n, 1.0f);
        for (int j = 0; j < camera.height; ++j)
            for (int i = 0; i < camera.width; ++i) {
                const vec3 d = camera.direction(i, j);
                const std::size_t k = static_cast<std::size_t>(j * stride + i);
                x[k] = d.x;
                y[k] = d.y;
                z[k] = d.z;
            }
    }
};

// A camera that has turned: the kLanes directions a packet has just loaded from the camera-space
// table, each times `turn` (whose columns are the camera's right, down and forward axes in the
// world), in registers. GLM's order of operations, so each lane has the bits glm's turn * d
// gives. A rotation keeps lengths: unit directions stay unit, with no square root.
//! region turn_lanes
inline void turn_lanes(const glm::mat3& turn, floatv& x, floatv& y, floatv& z)
{
    const floatv dx = x, dy = y, dz = z;
    x = turn[0][0] * dx + turn[1][0] * dy + turn[2][0] * dz;
    y = turn[0][1] * dx + turn[1][1] * dy + turn[2][1] * dz;
    z = turn[0][2] * dx + turn[1][2] * dy + turn[2][2] * dz;
}
//! endregion

// The other way (chapter 11's lab times it): every direction of the camera-space table `from` times `turn`
// (whose columns are the camera's right, down and forward axes in the world), written into
// `to`. A rotation keeps lengths, so unit directions stay unit: nine products and six sums
// per direction, no square root. Entries first .. last-1 only, when given (a share of the
// work for one thread).
//! region turn_table
inline void turn_table(const DirectionTableSoA& from, const glm::mat3& turn, DirectionTableSoA& to,
                       std::size_t first = 0, std::size_t last = SIZE_MAX)
{
    for (std::size_t k = first; k < std::min(last, from.x.size()); ++k) {
        const vec3 d = turn * vec3(from.x[k], from.y[k], from.z[k]);
        to.x[k] = d.x;
        to.y[k] = d.y;
        to.z[k] = d.z;
    }
}
//! endregion

// The cone round each packet's directions of `table` (a width x height image), packets in
// row order: one per kLanes pixels of a row, the last of a row as wide as what is left.
inline std::vector<Cone> packet_cones(const DirectionTableSoA& table, int width, int height)
{
    std::vector<Cone> cones;
    for (int y = 0; y < height; ++y)
        for (int x0 = 0; x0 < width; x0 += kLanes) {
            const std::size_t at = static_cast<std::size_t>(y * table.stride + x0);
            cones.push_back(cone_round(&table.x[at], &table.y[at], &table.z[at], std::min(kLanes, width - x0)));
        }
    return cones;
}

}  // namespace raystep::fast
