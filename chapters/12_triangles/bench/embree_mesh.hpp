// A mesh as Intel Embree 3 holds it (RTC_GEOMETRY_TYPE_TRIANGLE over our index triples, shared,
// and a padded copy of our corners), built by a device of a given number of threads, with the
// bytes Embree allocated for it counted by its memory monitor. Only the bench uses Embree.
#pragma once

#include <embree3/rtcore.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <sys/types.h>
#include <vector>

#include "common/shapes/mesh.hpp"

namespace raystep::bench {

class EmbreeMesh {
public:
    // `threads`: the device's build threads ("threads=N" in its configuration). The traversal
    // runs in whichever thread calls rtcIntersect, so the bench's own threads trace.
    EmbreeMesh(const Mesh& mesh, int threads)
    {
        const std::string config = "threads=" + std::to_string(threads);
        device_ = rtcNewDevice(config.c_str());
        if (!device_) throw std::runtime_error("Embree: rtcNewDevice failed");
        rtcSetDeviceMemoryMonitorFunction(device_, &EmbreeMesh::count_bytes, this);
        scene_ = rtcNewScene(device_);
        RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
        // Embree may read 16 bytes from the last corner (its SSE loads): the vertex buffer
        // it is given holds one float of padding after it (Mesh does not), so copy the corners.
        vertices_.assign(mesh.vertices.size() * 3 + 1, 0.0f);
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
            for (int k = 0; k < 3; ++k) vertices_[3 * i + static_cast<std::size_t>(k)] = mesh.vertices[i][k];
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vertices_.data(), 0,
                                   3 * sizeof(float), mesh.vertices.size());
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, mesh.triangles.data(), 0,
                                   3 * sizeof(int), mesh.triangles.size());
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(scene_, geometry);
        rtcReleaseGeometry(geometry);
    }
    ~EmbreeMesh()
    {
        rtcReleaseScene(scene_);
        rtcReleaseDevice(device_);
    }
    EmbreeMesh(const EmbreeMesh&) = delete;
    EmbreeMesh& operator=(const EmbreeMesh&) = delete;

    // Builds Embree's tree: the step the bench times against ours.
    void commit()
    {
        rtcCommitScene(scene_);
        if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) throw std::runtime_error("Embree: building the mesh failed");
    }

    RTCScene get() const { return scene_; }
    // What Embree holds now, in bytes (its tree and its copy of the triangles: the buffers we
    // share with it are ours).
    double bytes() const { return static_cast<double>(bytes_.load()); }

private:
    static bool count_bytes(void* self, ssize_t bytes, bool /*post*/)
    {
        static_cast<EmbreeMesh*>(self)->bytes_ += bytes;
        return true;  // never refuse memory
    }

    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    std::vector<float> vertices_;
    std::atomic<long long> bytes_{0};
};

}  // namespace raystep::bench
