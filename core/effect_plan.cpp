#include "core/effect_plan.h"

namespace rt {

namespace {

bool uses_texture(const Scene& scene) {
    for (const Mesh& mesh : scene.meshes) {
        const Material& m = scene.materials[std::size_t(mesh.material)];
        if (m.diffuse_texture >= 0 && !mesh.uvs.empty() && !mesh.indices.empty()) return true;
    }
    return false;
}

bool has_triangles(const Scene& scene) {
    for (const Mesh& mesh : scene.meshes)
        if (!mesh.indices.empty()) return true;
    return false;
}

bool casts_shadows(const Scene& scene) {
    for (const Light& light : scene.lights)
        if (light.cast_shadows) return has_triangles(scene);
    return false;
}

// 15.3 / 15.5.1: some mesh with triangles is a mirror.
bool has_mirrors(const Scene& scene) {
    for (const Mesh& mesh : scene.meshes)
        if (scene.materials[std::size_t(mesh.material)].mirror && !mesh.indices.empty()) return true;
    return false;
}

} // namespace

std::vector<std::string> EffectPlan::names() const {
    std::vector<std::string> out;
    if (texture) out.push_back("texture");
    if (normal_map) out.push_back("normal_map");
    if (environment) out.push_back("environment");
    if (projector) out.push_back("projector");
    if (reflection) out.push_back("reflection");
    if (shadow) out.push_back("shadow");
    return out;
}

EffectPlan plan_effects(const Scene& scene) {
    EffectPlan plan;
    plan.texture = uses_texture(scene);
    plan.shadow = casts_shadows(scene);
    plan.environment = scene.environment.present();
    plan.reflection = has_mirrors(scene);
    return plan;
}

} // namespace rt
