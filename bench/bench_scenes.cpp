#include "bench_scenes.h"

#include "core/error.h"
#include "core/scene_load.h"
#include "core/shapes.h"
#include "core/texture.h"

#include <cmath>
#include <filesystem>

namespace rt::bench {

std::optional<Scene> load_bench_scene(const std::string& path, int size, std::string& reason,
                                      const std::vector<std::string>& sets) {
    if (!std::filesystem::exists(path)) {
        reason = path + " is absent";
        return std::nullopt;
    }
    try {
        std::string s = std::to_string(size);
        std::vector<Override> overrides = {{"camera.width", s}, {"camera.height", s}};
        for (const std::string& set : sets) overrides.push_back(parse_override(set));
        return load_scene(path, overrides);
    } catch (const std::exception& e) {
        reason = e.what();
        return std::nullopt;
    }
}

Scene sphere_scene(std::size_t triangles, int size) {
    // 2 * segments * (rings - 1) triangles with segments = 2 (rings - 1): rings - 1 = sqrt(triangles / 4).
    int bands = std::max(2, int(std::lround(std::sqrt(double(triangles) / 4.0))));
    Scene s;
    s.name = "sphere_" + std::to_string(triangles);
    s.camera.eye = {0.0f, 0.0f, 2.7f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.camera.fov_y_deg = 45.0f;
    s.camera.width = s.camera.height = size;
    s.textures.push_back(make_checkerboard("checks", 1024, 32, glm::vec4(0.9f, 0.9f, 0.9f, 1.0f),
                                           glm::vec4(0.1f, 0.1f, 0.1f, 1.0f)));
    Material m;
    m.name = "checks";
    m.diffuse_texture = 0;
    s.materials.push_back(m);
    Mesh sphere = make_sphere(1.0f, 2 * bands, bands + 1, glm::vec2(1.0f));
    sphere.name = "sphere";
    s.meshes.push_back(std::move(sphere));
    s.object_names.push_back("sphere");
    Light light;
    light.position = {3.0f, 4.0f, 5.0f};
    light.intensity = 50.0f;
    s.lights.push_back(light);
    return s;
}

} // namespace rt::bench
