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

} // namespace

std::vector<std::string> EffectPlan::names() const {
    std::vector<std::string> out;
    if (texture) out.push_back("texture");
    return out;
}

EffectPlan plan_effects(const Scene& scene) {
    EffectPlan plan;
    plan.texture = uses_texture(scene);
    return plan;
}

} // namespace rt
