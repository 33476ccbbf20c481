#include "raytrace/embree_scene.h"

#include "core/error.h"

#include <algorithm>
#include <cstring>

namespace rt {

EmbreeError::EmbreeError(RTCError code_, const std::string& message)
    : std::runtime_error(message), code(code_) {}

const char* to_string(RTCError code) {
    switch (code) {
    case RTC_ERROR_NONE: return "RTC_ERROR_NONE";
    case RTC_ERROR_UNKNOWN: return "RTC_ERROR_UNKNOWN";
    case RTC_ERROR_INVALID_ARGUMENT: return "RTC_ERROR_INVALID_ARGUMENT";
    case RTC_ERROR_INVALID_OPERATION: return "RTC_ERROR_INVALID_OPERATION";
    case RTC_ERROR_OUT_OF_MEMORY: return "RTC_ERROR_OUT_OF_MEMORY";
    case RTC_ERROR_UNSUPPORTED_CPU: return "RTC_ERROR_UNSUPPORTED_CPU";
    case RTC_ERROR_CANCELLED: return "RTC_ERROR_CANCELLED";
    }
    return "RTC_ERROR_?";
}

// ---- device ----

EmbreeDevice::EmbreeDevice(const char* config) {
    device_ = rtcNewDevice(config);
    if (!device_) {
        RTCError code = rtcGetDeviceError(nullptr);
        throw EmbreeError(code, std::string("Embree: cannot create a device: ") + to_string(code));
    }
    rtcSetDeviceErrorFunction(device_, &EmbreeDevice::on_error, this);
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(device_); }

void EmbreeDevice::on_error(void* self, RTCError code, const char* message) {
    auto* device = static_cast<EmbreeDevice*>(self);
    std::lock_guard lock(device->mutex_);
    if (device->error_ != RTC_ERROR_NONE) return;  // keep the first error: later ones are usually its echoes
    device->error_ = code;
    device->message_ = message ? message : "";
}

void EmbreeDevice::check(const char* step) const {
    std::lock_guard lock(mutex_);
    RTCError api_code = rtcGetDeviceError(device_);  // also clears this thread's error code
    RTCError code = error_ != RTC_ERROR_NONE ? error_ : api_code;
    if (code == RTC_ERROR_NONE) return;
    std::string text = std::string("Embree error ") + to_string(code) + " while " + step;
    if (!message_.empty()) text += ": " + message_;
    error_ = RTC_ERROR_NONE;
    message_.clear();
    throw EmbreeError(code, text);
}

// ---- scene ----

namespace {

void check_mesh(const Scene& scene, const Mesh& mesh) {
    RT_CHECK(mesh.indices.size() % 3 == 0);
    RT_CHECK(mesh.normals.empty() || mesh.normals.size() == mesh.positions.size());
    RT_CHECK(mesh.uvs.empty() || mesh.uvs.size() == mesh.positions.size());
    RT_CHECK(mesh.material >= 0 && std::size_t(mesh.material) < scene.materials.size());
    auto max_index = std::max_element(mesh.indices.begin(), mesh.indices.end());
    RT_CHECK(max_index == mesh.indices.end() || *max_index < mesh.positions.size());
}

struct GeometryRelease {
    void operator()(RTCGeometry geom) const { rtcReleaseGeometry(geom); }
};

// Copies positions and indices into Embree-allocated (padded) buffers of `geom`.
void set_triangle_buffers(RTCGeometry geom, const Mesh& mesh, const EmbreeDevice& device) {
    std::size_t triangles = mesh.indices.size() / 3;
    void* vertices = rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                             3 * sizeof(float), mesh.positions.size());
    void* indices = rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                            3 * sizeof(unsigned), triangles);
    device.check("allocating geometry buffers");
    std::memcpy(vertices, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
    std::memcpy(indices, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t));
}

} // namespace

EmbreeScene::EmbreeScene(const Scene& scene, const BvhOptions& options) {
    for (const Mesh& mesh : scene.meshes) check_mesh(scene, mesh);
    scene_.reset(rtcNewScene(device_.handle()));
    device_.check("creating the scene");
    rtcSetSceneBuildQuality(handle(), options.quality);
    rtcSetSceneFlags(handle(), options.robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) attach_mesh(scene.meshes[i], unsigned(i));
    rtcCommitScene(handle());
    device_.check("building the BVH (rtcCommitScene)");
}

void EmbreeScene::attach_mesh(const Mesh& mesh, unsigned mesh_index) {
    if (mesh.indices.empty()) return;
    std::unique_ptr<RTCGeometryTy, GeometryRelease> geom(rtcNewGeometry(device_.handle(), RTC_GEOMETRY_TYPE_TRIANGLE));
    device_.check("creating a triangle geometry");
    set_triangle_buffers(geom.get(), mesh, device_);
    rtcCommitGeometry(geom.get());
    rtcAttachGeometryByID(handle(), geom.get(), mesh_index);  // the scene takes its own reference
    device_.check("attaching a mesh");
    triangles_ += mesh.indices.size() / 3;
}

// ---- single rays ----

RayHit intersect1(const EmbreeScene& scene, glm::vec3 origin, glm::vec3 direction, float t_near, float t_far) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = origin.x, rh.ray.org_y = origin.y, rh.ray.org_z = origin.z;
    rh.ray.dir_x = direction.x, rh.ray.dir_y = direction.y, rh.ray.dir_z = direction.z;
    rh.ray.tnear = t_near;
    rh.ray.tfar = t_far;
    rh.ray.mask = ~0u;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene.handle(), &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {};
    return {rh.ray.tfar, rh.hit.u, rh.hit.v, rh.hit.geomID, rh.hit.primID};
}

} // namespace rt
