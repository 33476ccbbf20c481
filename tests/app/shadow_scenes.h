// Scenes for the shadow-mapping tests (15.5.2), built in memory from core's shapes: a ground plane at y = 0 and
// casters above it, seen from an overhead camera, lit by one shadow-casting light.
#pragma once

#include "core/image.h"
#include "core/scene.h"
#include "core/shapes.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstddef>

namespace rt::test {

// A camera at `eye` looking down at `target` (up = -z), square image of `size` pixels, one grey material.
inline Scene overhead_scene(glm::vec3 eye, glm::vec3 target, float fov_deg, int size) {
    Scene s;
    s.camera.eye = eye;
    s.camera.target = target;
    s.camera.up = {0.0f, 0.0f, -1.0f};
    s.camera.fov_y_deg = fov_deg;
    s.camera.near = 0.1f;
    s.camera.far = 100.0f;
    s.camera.width = size;
    s.camera.height = size;
    s.ambient = glm::vec3(0.05f);
    s.materials.push_back(Material{});
    return s;
}

// Adds `mesh` moved by translate / rotate_deg as object `object_id` (its index in object_names).
inline void add_object(Scene& s, Mesh mesh, glm::vec3 translate, glm::vec3 rotate_deg = glm::vec3(0.0f)) {
    transform_mesh(mesh, object_matrix(translate, rotate_deg, glm::vec3(1.0f)));
    mesh.object_id = int(s.object_names.size());
    s.object_names.push_back("object_" + std::to_string(mesh.object_id));
    s.meshes.push_back(std::move(mesh));
}

inline Light shadow_light(LightType type, glm::vec3 position, glm::vec3 direction, float intensity) {
    Light l;
    l.type = type;
    l.name = "sun";
    l.position = position;
    l.direction = glm::normalize(direction);
    l.intensity = intensity;
    l.cast_shadows = true;
    return l;
}

inline float luminance(const glm::vec4& c) { return (c.r + c.g + c.b) / 3.0f; }

// Covered pixels where the raster is darker than the truth by more than `by` (falsely shadowed).
inline std::size_t falsely_shadowed(const Image& truth, const Image& raster, float by) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < truth.pixel_count(); ++i)
        if (truth.rgba[i].a == 1.0f && luminance(raster.rgba[i]) < luminance(truth.rgba[i]) - by) ++n;
    return n;
}

inline std::size_t covered(const Image& image) {
    return std::size_t(std::count_if(image.rgba.begin(), image.rgba.end(), [](const glm::vec4& c) { return c.a == 1.0f; }));
}

inline bool all_finite(const Image& image) {
    for (const glm::vec4& c : image.rgba)
        if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || !std::isfinite(c.a)) return false;
    return true;
}

} // namespace rt::test
