// Where a packet's primary rays come from: the eye, and the directions of kLanes pixels of a
// row, read from the camera-space direction table (or worked out, without it) and turned with
// a camera that has turned (chapter 11); and the cone round them (cones.hpp).
#pragma once

#include <cstddef>
#include <cstring>
#include <vector>

#include "chapters/10_fast/cones.hpp"
#include "chapters/10_fast/directions.hpp"
#include "chapters/10_fast/packet.hpp"
#include "common/camera/camera.hpp"

namespace raystep::fast {

class PrimaryRays {
public:
    PrimaryRays(const Camera& camera, bool use_table, bool use_cones)
        : camera_(camera), use_table_(use_table), use_cones_(use_cones && use_table), table_(camera),
          cones_(packet_cones(table_, camera.width, camera.height)), eye_(camera.eye)
    {
        set_view(camera.eye, camera.turn);  // a camera that looks elsewhere (a scene file's) is turned from the start
    }

    const vec3& eye() const { return eye_; }

    // A moving camera: the eye and the turn from camera space (the constructor's camera looks
    // along +z) to the world. The table stays in camera space: a packet turns its directions
    // as it loads them, if the camera has turned at all (turn_lanes). True when the eye moved.
    bool set_view(const vec3& eye, const glm::mat3& turn)
    {
        turn_ = turn;
        turned_ = turn != glm::mat3(1.0f);
        const bool moved = eye != eye_;
        eye_ = eye;
        return moved;
    }

    // New camera-space directions (a jittered table: chapter 11's progressive refinement),
    // and the cones round its packets.
    void set_table(DirectionTableSoA table)
    {
        table_ = std::move(table);
        cones_ = packet_cones(table_, camera_.width, camera_.height);
    }

    // Packet (x0, y)'s cone in the world, or none: the table's own while the camera has not
    // turned, else turned with the camera into `turned` (a turn keeps every angle). A pointer
    // rather than a copy: a copy per packet, read straight back, cost about 2 % of a frame.
    RAYSTEP_HOT const Cone* cone(int x0, int y, Cone& turned) const
    {
        if (!use_cones_) return nullptr;
        const Cone& c = cones_[static_cast<std::size_t>(y * ((camera_.width + kLanes - 1) / kLanes) + x0 / kLanes)];
        if (!turned_) return &c;
        turned = c;
        turned.axis = turn_ * c.axis;
        return &turned;
    }

    // The rays of pixels x0 .. x0+kLanes-1 of row y, from the eye (lanes past the row's end
    // hold a harmless direction, and are never live).
    RAYSTEP_HOT Packet packet(int x0, int y) const
    {
        Packet p;  // not zeroed first: a call to memset per packet took 3 % of a frame
        if (use_table_) {
            const std::size_t at = static_cast<std::size_t>(y * table_.stride + x0);
            std::memcpy(&p.dx, &table_.x[at], sizeof p.dx);  // padded rows: always kLanes entries
            std::memcpy(&p.dy, &table_.y[at], sizeof p.dy);
            std::memcpy(&p.dz, &table_.z[at], sizeof p.dz);
            if (turned_) turn_lanes(turn_, p.dx, p.dy, p.dz);  // in registers, as they are loaded
        } else {
            for (int l = 0; l < kLanes; ++l) {
                // turn_ * v is v itself, bit for bit, while the camera has not turned.
                const vec3 d = x0 + l < camera_.width ? glm::normalize(turn_ * camera_.through_pixel(x0 + l, y))
                                                      : vec3(0, 0, 1);
                p.dx[l] = d.x;
                p.dy[l] = d.y;
                p.dz[l] = d.z;
            }
        }
        p.ox = simd::splat(eye_.x);
        p.oy = simd::splat(eye_.y);
        p.oz = simd::splat(eye_.z);
        // a, inv_a, valid and the inverse directions are left for finish(), which every level calls.
        // cppcheck-suppress uninitvar
        // cppcheck-suppress uninitStructMember
        return p;
    }

private:
    const Camera camera_;
    bool use_table_;                  // directions read from the table, not worked out
    bool use_cones_;                  // cones handed out (they are the table's)
    DirectionTableSoA table_;         // the directions in camera space
    std::vector<Cone> cones_;         // round each packet's camera-space directions
    glm::mat3 turn_{1.0f};            // camera space to world (identity: the constructor's camera)
    bool turned_ = false;             // turn_ is not the identity
    vec3 eye_;
};

}  // namespace raystep::fast
