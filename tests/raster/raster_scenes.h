// Scenes for the rasterizer's tests, built in memory: one material, meshes in world space.
#pragma once

#include "core/scene.h"
#include "core/image.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace rt::test {

// A camera at (0, 0, 1) looking at the origin with a 90 degree square field of view: the plane z = 0 maps
// x, y in [-1, 1] onto the whole image, window = ((x + 1) / 2 W, (1 - y) / 2 H) (y down).
inline Scene flat_scene(int size) {
    Scene s;
    s.camera.eye = {0.0f, 0.0f, 1.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.up = {0.0f, 1.0f, 0.0f};
    s.camera.fov_y_deg = 90.0f;
    s.camera.near = 0.1f;
    s.camera.far = 10.0f;
    s.camera.width = size;
    s.camera.height = size;
    s.materials.push_back(Material{});
    return s;
}

// The point of the plane z = `z` seen at window position (px, py) of flat_scene (exact at z = 0).
inline glm::vec3 at_window(const Scene& s, double px, double py, float z = 0.0f) {
    double scale = 1.0 - double(z);  // distance from the eye
    return {float((2.0 * px / s.camera.width - 1.0) * scale), float((1.0 - 2.0 * py / s.camera.height) * scale), z};
}

// Appends a mesh of triangles (3 positions each), normal +z, uv = (x, y) unless given.
inline Mesh& add_mesh(Scene& s, const std::vector<glm::vec3>& positions, int object_id,
                      std::vector<glm::vec2> uvs = {}) {
    Mesh m;
    m.positions = positions;
    m.normals.assign(positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
    if (uvs.empty())
        for (const glm::vec3& p : positions) uvs.push_back({p.x, p.y});
    m.uvs = uvs;
    for (std::uint32_t i = 0; i < positions.size(); ++i) m.indices.push_back(i);
    m.object_id = object_id;
    s.meshes.push_back(m);
    return s.meshes.back();
}

inline int count_covered(const Image& image) {
    int n = 0;
    for (const auto& p : image.rgba) n += p.a == 1.0f ? 1 : 0;
    return n;
}

inline float aov(const Image& image, const char* name, int x, int y, int channel = 0) {
    const Aov& a = image.aovs.at(name);
    return a.data[image.index(x, y) * std::size_t(a.channels) + std::size_t(channel)];
}

} // namespace rt::test
