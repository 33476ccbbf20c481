#include "core/gltf_scene.h"

#include "core/enum_names.h"
#include "core/shapes.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

namespace rt {

namespace {

using json = nlohmann::json;

// A float as the shortest decimal that reads back the same float (0.1f -> 0.1, not 0.100000001490116).
double tidy(float x) { return std::stod(fmt::format("{}", x)); }
json array_of(glm::vec3 v) { return json::array({tidy(v.x), tidy(v.y), tidy(v.z)}); }

Bounds bounds_of(const ModelAsset& asset) {
    Bounds b;
    for (const Mesh& m : asset.meshes) extend(b, m);
    if (b.empty()) b.lo = glm::vec3(-1.0f), b.hi = glm::vec3(1.0f);
    return b;
}

float farthest_corner(const Bounds& b, glm::vec3 eye) {
    float d = 0.0f;
    for (int i = 0; i < 8; ++i) {
        glm::vec3 c((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
        d = std::max(d, glm::length(c - eye));
    }
    return d;
}

json camera_json(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float fov, float near, float far, int height) {
    return {{"eye", array_of(eye)}, {"target", array_of(target)}, {"up", array_of(up)}, {"fov_y_deg", tidy(fov)},
            {"near", tidy(near)},   {"far", tidy(far)},           {"width", 512},        {"height", height}};
}

json file_camera(const ModelCamera& c, const Bounds& b) {
    glm::vec3 centre = 0.5f * (b.lo + b.hi);
    float distance = std::max(glm::length(centre - c.eye), 1e-3f);
    float near = c.znear > 0.0f ? c.znear : 0.1f;
    float far = c.zfar > near ? c.zfar : std::max(100.0f * near, 2.0f * farthest_corner(b, c.eye));
    int height = c.aspect > 0.0f ? std::clamp(int(std::lround(512.0f / c.aspect)), 1, 16384) : 512;
    return camera_json(c.eye, c.eye + distance * c.forward, c.up, c.yfov_deg, near, far, height);
}

// The bounds' enclosing sphere seen whole from +z with a 45 degree field of view.
json framing_camera(const Bounds& b) {
    glm::vec3 centre = 0.5f * (b.lo + b.hi);
    float radius = std::max(0.5f * glm::length(b.hi - b.lo), 1e-3f);
    float distance = radius / std::sin(glm::radians(22.5f));
    glm::vec3 eye = centre + glm::vec3(0.0f, 0.0f, distance);
    return camera_json(eye, centre, {0.0f, 1.0f, 0.0f}, 45.0f, 0.5f * (distance - radius), 2.0f * (distance + radius), 512);
}

json light_json(const Light& l) {
    // KHR_lights_punctual has no shadow flag; a glTF light casts shadows (as in three.js and Babylon samples
    // such as ShadowsSpot), so that its scene exercises shadow mapping (15.5.2). The headlight does not.
    json j = {{"name", l.name}, {"type", name_of(light_type_names, l.type)}, {"color", array_of(l.color)}, {"intensity", tidy(l.intensity)},
              {"cast_shadows", true}};
    if (l.type != LightType::directional) j["position"] = array_of(l.position);
    if (l.type != LightType::point) j["direction"] = array_of(l.direction);
    if (l.type == LightType::spot) j["inner_cone_deg"] = tidy(l.inner_cone_deg), j["outer_cone_deg"] = tidy(l.outer_cone_deg);
    return j;
}

json headlight(const json& camera) {
    glm::vec3 eye(camera["eye"][0].get<float>(), camera["eye"][1].get<float>(), camera["eye"][2].get<float>());
    glm::vec3 target(camera["target"][0].get<float>(), camera["target"][1].get<float>(), camera["target"][2].get<float>());
    float d = glm::length(target - eye);
    return {{"name", "headlight"}, {"type", "point"}, {"position", camera["eye"]}, {"intensity", tidy(d * d)}};
}

} // namespace

nlohmann::json model_scene_document(const ModelAsset& asset, const std::string& file_name,
                                    const std::string& object_type, const std::string& format) {
    std::string stem = std::filesystem::path(file_name).stem().string();
    Bounds b = bounds_of(asset);
    json doc;
    doc["name"] = stem;
    doc["description"] = "the " + format + " file " + file_name + " as a scene";
    doc["camera"] = asset.camera ? file_camera(*asset.camera, b) : framing_camera(b);
    doc["lights"] = json::array();
    for (const Light& l : asset.lights) doc["lights"].push_back(light_json(l));
    if (asset.lights.empty()) doc["lights"].push_back(headlight(doc["camera"]));
    json object = {{"name", stem}, {"type", object_type}, {"file", file_name}};
    doc["objects"] = json::array({object});
    return doc;
}

} // namespace rt
