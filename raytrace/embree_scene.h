// The Embree 3 side of the ground truth: an RAII device and a scene holding the Scene's triangles, one Embree
// geometry per Mesh attached with geomID == mesh index, so a hit names its Mesh directly.
//
// Errors: Embree reports errors through a device callback, possibly from its build threads. The callback only
// records the first error; every function here checks after its Embree calls and throws EmbreeError, so no
// exception ever crosses Embree's C interface.
//
// Build settings (see BvhOptions): RTC_SCENE_FLAG_ROBUST and RTC_BUILD_QUALITY_MEDIUM by default.
//  - Robust: Embree's default triangle test lets rays slip through shared edges and vertices. On a grid whose
//    edges pass through pixel centres (a subdivided floor seen square-on, common in the chapter's figures) the
//    default mode misses 2-3% of the pixels, robust mode none (tests/raytrace); a background pixel in the truth
//    would be a false "error" of the rasterizer. Throughput cost: within the bench's noise (bench/).
//  - MEDIUM (Embree's default binned SAH builder) rather than HIGH: HIGH builds 3x slower (1M triangles, 2 cores:
//    ~0.5 s vs ~0.17 s) for no measurable gain in primary-ray throughput, and with ROBUST set it builds as fast
//    as MEDIUM. Both gave the same hits with 1 and 2 build threads on a 1M-triangle sphere (Embree issue #20
//    once reported HIGH as thread-count dependent); the truth must be the same bits for any thread count.
#pragma once

#include "core/scene.h"

#include <embree3/rtcore.h>
#include <glm/vec3.hpp>

#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

namespace rt {

struct EmbreeError : std::runtime_error {
    RTCError code;
    EmbreeError(RTCError code_, const std::string& message);
};

const char* to_string(RTCError code);

// An Embree device. Not copyable or movable (the error callback holds its address).
class EmbreeDevice {
public:
    // config: Embree's device configuration string ("" for defaults, e.g. "threads=1,verbose=1").
    explicit EmbreeDevice(const char* config = "");
    ~EmbreeDevice();
    EmbreeDevice(const EmbreeDevice&) = delete;
    EmbreeDevice& operator=(const EmbreeDevice&) = delete;

    RTCDevice handle() const { return device_; }

    // Throws EmbreeError for the first error recorded since the last check; `step` names what was being done.
    void check(const char* step) const;

private:
    static void on_error(void* self, RTCError code, const char* message);

    RTCDevice device_ = nullptr;
    mutable std::mutex mutex_;
    mutable RTCError error_ = RTC_ERROR_NONE;
    mutable std::string message_;
};

struct BvhOptions {
    RTCBuildQuality quality = RTC_BUILD_QUALITY_MEDIUM;
    bool robust = true;  // RTC_SCENE_FLAG_ROBUST
};

// The committed Embree scene of a Scene's meshes. Vertex and index data are copied into Embree-owned buffers
// (Embree reads vertices with 16-byte loads and needs padding a std::vector<glm::vec3> does not have).
// Meshes without triangles and meshes for the raster only (Mesh::use) are not attached; their geomIDs stay unused.
class EmbreeScene {
public:
    explicit EmbreeScene(const Scene& scene, const BvhOptions& options = {});
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    RTCScene handle() const { return scene_.get(); }
    const EmbreeDevice& device() const { return device_; }
    std::size_t triangle_count() const { return triangles_; }

private:
    struct SceneRelease {
        void operator()(RTCScene scene) const { rtcReleaseScene(scene); }
    };

    void attach_mesh(const Mesh& mesh, unsigned mesh_index);

    EmbreeDevice device_;  // declared first: released last
    std::unique_ptr<RTCSceneTy, SceneRelease> scene_;
    std::size_t triangles_ = 0;
};

// The closest hit of one ray. t is in units of the traced (float) direction; Embree's barycentrics give
// vertex 0 the weight 1 - u - v, vertex 1 the weight u, vertex 2 the weight v.
struct RayHit {
    static constexpr std::uint32_t no_hit = std::numeric_limits<std::uint32_t>::max();  // RTC_INVALID_GEOMETRY_ID
    float t = 0.0f;
    float u = 0.0f;
    float v = 0.0f;
    std::uint32_t mesh = no_hit;  // index into Scene::meshes (Embree's geomID)
    std::uint32_t triangle = 0;   // triangle index within the mesh (Embree's primID)

    bool hit() const { return mesh != no_hit; }
};

// Traces one ray (rtcIntersect1) in [t_near, t_far]; for tests and for rays that come one at a time.
RayHit intersect1(const EmbreeScene& scene, glm::vec3 origin, glm::vec3 direction, float t_near, float t_far);

} // namespace rt
