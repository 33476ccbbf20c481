#include "core/effect_plan.h"

#include "core/effects.h"
#include "core/height_field.h"
#include "core/normal_map.h"

namespace rt {

namespace {

// A height field (15.2) counts as its geometry: each renderer builds meshes from it, with uvs.
bool height_field_material(const Scene& scene, bool (*what)(const Material&)) {
    for (const HeightField& h : scene.height_fields)
        if (what(scene.materials[std::size_t(h.material)])) return true;
    return false;
}

bool uses_texture(const Scene& scene) {
    if (height_field_material(scene, [](const Material& m) { return m.diffuse_texture >= 0; })) return true;
    for (const Mesh& mesh : scene.meshes) {
        const Material& m = scene.materials[std::size_t(mesh.material)];
        if (m.diffuse_texture >= 0 && !mesh.uvs.empty() && !mesh.indices.empty()) return true;
    }
    return false;
}

// 15.2: a surface with a normal map, or a height field (its fine mesh for the truth, its baked map for the raster).
bool uses_normal_map(const Scene& scene) {
    if (has_height_fields(scene)) return true;
    for (const Mesh& mesh : scene.meshes)
        if (!mesh.indices.empty() && is_normal_mapped(scene, mesh)) return true;
    return false;
}

bool has_triangles(const Scene& scene) {
    if (!scene.height_fields.empty()) return true;
    for (const Mesh& mesh : scene.meshes)
        if (!mesh.indices.empty()) return true;
    return false;
}

bool casts_shadows(const Scene& scene) {
    for (const Light& light : scene.lights)
        if (light.cast_shadows) return has_triangles(scene);
    return false;
}

// 15.4: a projector that throws some light (intensity > 0) onto some geometry.
bool projects(const Scene& scene) {
    for (const Projector& p : scene.projectors)
        if (p.intensity > 0.0f && p.image >= 0) return has_triangles(scene);
    return false;
}

// 15.3 / 15.5.1: some mesh with triangles is a mirror.
bool has_mirrors(const Scene& scene) {
    if (height_field_material(scene, [](const Material& m) { return m.mirror; })) return true;
    for (const Mesh& mesh : scene.meshes)
        if (scene.materials[std::size_t(mesh.material)].mirror && !mesh.indices.empty()) return true;
    return false;
}

} // namespace

std::vector<std::string> EffectPlan::names() const {
    std::vector<std::string> out;
    for (const EffectInfo& e : effect_table)
        if (in_plan(*this, e.effect)) out.emplace_back(e.name);
    return out;
}

EffectPlan plan_effects(const Scene& scene) {
    EffectPlan plan;
    plan.texture = uses_texture(scene);
    plan.shadow = casts_shadows(scene);
    plan.projector = projects(scene);
    plan.environment = scene.environment.present();
    plan.reflection = has_mirrors(scene);
    plan.normal_map = uses_normal_map(scene);
    return plan;
}

} // namespace rt
