#include "raster/raster.h"

#include "core/file_names.h"
#include "core/height_field.h"
#include "core/timing.h"

#include "raster/environment_map.h"
#include "raster/exact_normals.h"
#include "raster/pipeline.h"
#include "raster/projector.h"
#include "raster/reflection_map.h"
#include "raster/shadow_map.h"

#include <chrono>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace rt {

namespace {

void add_counters(Counters& c, const raster::PassCounts& p) {
    c["triangles.submitted"] += p.assembly.submitted;
    c["triangles.clipped"] += p.assembly.clipped;
    c["triangles.culled"] += p.assembly.culled;
    c["triangles.degenerate"] += p.assembly.degenerate;
    c["fragments.rasterized"] += p.fragments_rasterized;
    c["fragments.shaded"] += p.fragments_shaded;
}

// A lent shadow evaluator over the fragments of a batch: their positions and interpolated normals (which stand
// in for the geometric normal the rays are offset along).
void lent_shadow_batch(const ShadowVisibility& lent, const raster::FragmentBatch& batch, std::span<float> out) {
    lent(PointBatch{batch.position, batch.normal, batch.normal}, out);
}

raster::BatchEvaluator<std::span<float>> lent_shadow_evaluator(const ShadowVisibility& lent) {
    return raster::make_evaluator<std::span<float>>(lent, &lent_shadow_batch);
}

struct LentMirrors {
    const Scene* scene = nullptr;
    MirrorRadiance radiance;
    glm::vec3 eye{0.0f};
};

// A lent mirror-radiance evaluator over the mirror fragments of a batch (the others are left to shade()), with
// the interpolated normal standing in for the geometric one.
void lent_mirror_batch(const LentMirrors& lent, const raster::FragmentBatch& batch, raster::RadianceOut out) {
    std::vector<std::size_t> index;
    std::vector<glm::vec3> position, normal, eye, radiance;
    std::vector<int> material, object;
    for (std::size_t k = 0; k < batch.size(); ++k) {
        if (!lent.scene->materials[std::size_t(batch.material[k])].mirror) continue;
        index.push_back(k), position.push_back(batch.position[k]), normal.push_back(batch.normal[k]);
        material.push_back(batch.material[k]), object.push_back(batch.object_id[k]);
    }
    if (index.empty()) return;
    eye.assign(index.size(), lent.eye);
    radiance.resize(index.size());
    lent.radiance(MirrorBatch{PointBatch{position, normal, normal}, eye, material, object}, radiance);
    for (std::size_t j = 0; j < index.size(); ++j) out.radiance[index[j]] = radiance[j], out.override[index[j]] = 1;
}

raster::BatchEvaluator<raster::RadianceOut> lent_mirror_evaluator(const Scene& scene, const MirrorRadiance& lent,
                                                                  glm::vec3 eye) {
    return raster::make_evaluator<raster::RadianceOut>(LentMirrors{&scene, lent, eye}, &lent_mirror_batch);
}

// A lent projector-light evaluator over the fragments of a batch: their points, with the interpolated normal
// standing in for the geometric one, and their triangles' world-space corners and varying weights.
void lent_projector_batch(const ProjectorLight& lent, const raster::FragmentBatch& batch, std::span<glm::vec3> out) {
    std::vector<glm::vec3> corner(3 * batch.size());
    for (std::size_t k = 0; k < batch.size(); ++k)
        for (int i = 0; i < 3; ++i) corner[3 * k + std::size_t(i)] = batch.triangles[batch.corners[k]].corner[i].world;
    lent(TrianglePointBatch{PointBatch{batch.position, batch.normal, batch.normal}, corner, batch.weights}, out);
}

raster::BatchEvaluator<std::span<glm::vec3>> lent_projector_evaluator(const ProjectorLight& lent) {
    return raster::make_evaluator<std::span<glm::vec3>>(lent, &lent_projector_batch);
}

struct LentFootprints {
    const Scene* scene = nullptr;
    TextureFootprint footprint;
};

// Whether fragment k's diffuse texture has a footprint to lend: a diffuse texture and uvs on its mesh.
bool textured(const Scene& scene, const raster::FragmentBatch& batch, std::size_t k) {
    const Mesh& mesh = scene.meshes[std::size_t(batch.triangles[batch.corners[k]].tri.mesh)];
    return scene.materials[std::size_t(mesh.material)].diffuse_texture >= 0 && !mesh.uvs.empty();
}

// A lent texture-footprint evaluator over the textured fragments of a batch (the others keep their own): their
// triangles' world-space corners and uvs, and their pixels.
void lent_footprint_batch(const LentFootprints& lent, const raster::FragmentBatch& batch, raster::TextureOut out) {
    std::vector<std::size_t> index;
    std::vector<glm::vec3> corner;
    std::vector<glm::vec2> uv, dx, dy;
    std::vector<glm::ivec2> pixel;
    for (std::size_t k = 0; k < batch.size(); ++k) {
        if (!textured(*lent.scene, batch, k)) continue;
        const raster::TriangleRef& t = batch.triangles[batch.corners[k]];
        for (int i = 0; i < 3; ++i) corner.push_back(t.corner[i].world), uv.push_back(t.corner[i].uv);
        index.push_back(k), pixel.emplace_back(batch.x[k], batch.y[k]);
    }
    if (index.empty()) return;
    dx.resize(index.size()), dy.resize(index.size());
    lent.footprint(TexturePointBatch{corner, uv, pixel}, {dx, dy});
    for (std::size_t j = 0; j < index.size(); ++j)
        out.duv_dx[index[j]] = dx[j], out.duv_dy[index[j]] = dy[j], out.lent[index[j]] = 1;
}

// The main pass's evaluators with the lent texture footprint, when the plan has textures and one is lent.
raster::EffectEvaluators with_lent_footprint(const Scene& scene, const EffectPlan& plan,
                                             raster::EffectEvaluators evaluators, const LentEvaluators& lent) {
    if (!plan.texture || !lent.texture) return evaluators;
    evaluators.texture_footprint =
        raster::make_evaluator<raster::TextureOut>(LentFootprints{&scene, lent.texture}, &lent_footprint_batch);
    evaluators.footprint_mean = lent.texture_footprint_mean;
    return evaluators;
}

// The technique evaluators the plan calls for (15.1's texturing is shade()'s own): the shadow-map lookup of
// 15.5.2 when the plan has shadows, the projected varying of 15.4 when it has a projector, the mirror shader
// of 15.3 when it has mirrors, seen from `eye` (the camera's, or a reflection probe's for its cube faces).
// `maps` and `projectors` must outlive the evaluators.
raster::EffectEvaluators evaluators_for(const Scene& scene, const EffectPlan& plan, const raster::ShadowMaps& maps,
                                        const raster::ProjectorStage& projectors, glm::vec3 eye,
                                        const LentEvaluators& lent, const raster::ExactNormalStage* normals = nullptr) {
    raster::EffectEvaluators evaluators;
    if (normals && !normals->fields.empty()) evaluators.shading_normal = raster::exact_normal_evaluator(*normals, eye);
    if (plan.projector)
        evaluators.projector_light =
            lent.projector ? lent_projector_evaluator(lent.projector) : raster::projector_evaluator(scene, projectors);
    if (plan.shadow)
        evaluators.light_visibility =
            lent.shadow ? lent_shadow_evaluator(lent.shadow) : raster::shadow_map_evaluator(maps, scene);
    if (plan.reflection)
        evaluators.radiance = lent.reflection ? lent_mirror_evaluator(scene, lent.reflection, eye)
                                              : raster::environment_mirror_evaluator(scene, eye, lent.environment);
    evaluators.environment = lent.environment;
    return evaluators;
}

// The depth passes of 15.5.2, timed as pass "shadow" (all lights together), counted as "passes.shadow"; none
// when shadows are lent.
raster::ShadowMaps shadow_passes(const Scene& scene, const EffectPlan& plan, const LentEvaluators& lent,
                                 RenderResult& result) {
    if (!plan.shadow || lent.shadow) return {};
    Clock::time_point start = Clock::now();
    raster::ShadowMaps maps = raster::render_shadow_maps(scene, scene.raster.tile_size);
    result.passes.push_back({"shadow", ms_since(start)});
    result.counters["passes.shadow"] = maps.passes;
    return maps;
}

// The cube-map passes of 15.5.1 (6 colour passes per mirror that sees other geometry, shaded with the main
// pass's evaluators as seen from the probe), timed as pass "reflection", counted as "passes.reflection" (0 when
// every mirror only sees the environment, which it then looks up directly, 15.3); none when reflections are lent.
// The faces are written into `spare` (a previous render's, RenderResult::spare_targets) as far as it goes.
raster::ReflectionMaps reflection_passes(const Scene& scene, const EffectPlan& plan, const LentEvaluators& lent,
                                         const raster::EvaluatorsFrom& evaluators_from,
                                         std::vector<std::vector<glm::vec4>> spare, RenderResult& result) {
    if (!plan.reflection || lent.reflection) return {};
    Clock::time_point start = Clock::now();
    raster::ReflectionMaps maps = raster::render_reflection_maps(scene, evaluators_from, std::move(spare));
    if (maps.passes > 0) result.passes.push_back({"reflection", ms_since(start)});
    result.counters["passes.reflection"] = maps.passes;
    return maps;
}

// The main pass's evaluators: `evaluators` with mirrors that have a reflection map looking it up (15.5.1,
// single viewpoint or box-projected, raster/reflection_map.h) instead of the environment (15.3). `maps` must
// outlive the result.
raster::EffectEvaluators with_reflection_maps(const Scene& scene, raster::EffectEvaluators evaluators,
                                              const raster::ReflectionMaps& maps) {
    if (!maps.probes.empty())
        evaluators.radiance = raster::reflection_map_evaluator(scene, maps, evaluators.environment);
    return evaluators;
}

// previous[name] moved out (its memory to be reused), or an empty image.
Image take_image(std::map<std::string, Image>& previous, const std::string& name) {
    auto old = previous.find(name);
    return old == previous.end() ? Image{} : std::move(old->second);
}

// Each reflection map as side image "reflection_map_<object index>_<object name>" (the six faces side by side;
// the name made safe for a file name, core/file_names.h), in the memory of `previous`'s image of that name when
// it fits.
void add_reflection_map_images(const Scene& scene, const raster::ReflectionMaps& maps,
                               std::map<std::string, Image>& previous, RenderResult& result) {
    for (const raster::ReflectionProbe& probe : maps.probes) {
        std::string name = "reflection_map_" + file_name_part(std::size_t(probe.object),
                                                              scene.object_names[std::size_t(probe.object)]);
        result.side_images[name] =
            raster::reflection_map_image(probe, raster::reflection_map_image_face_size, take_image(previous, name));
    }
}

// Each shadow map as side image "shadow_map_<light index>_<light name>", for a reader (not part of the
// rendering's time), in the memory of `previous`'s image of that name when it fits.
void add_shadow_map_images(const Scene& scene, const raster::ShadowMaps& maps,
                           std::map<std::string, Image>& previous, RenderResult& result) {
    for (const raster::ShadowMap& map : maps.maps) {
        std::string name =
            "shadow_map_" + file_name_part(std::size_t(map.light), scene.lights[std::size_t(map.light)].name);
        result.side_images[name] =
            raster::shadow_map_image(map, raster::shadow_map_image_face_size, take_image(previous, name));
    }
}

} // namespace

RenderResult render_raster(const Scene& scene, const EffectPlan& plan) {
    return render_raster(scene, plan, RenderResult{});
}

RenderResult render_raster(const Scene& scene, const EffectPlan& plan, RenderResult previous) {
    return render_raster(scene, plan, std::move(previous), LentEvaluators{});
}

RenderResult render_raster(const Scene& loaded, const EffectPlan& plan, RenderResult previous,
                           const LentEvaluators& lent, bool aovs) {
    Clock::time_point start = Clock::now();
    RenderResult result;
    Scene built;  // 15.2: the height fields' coarse meshes and baked normal maps, the raster's own geometry
    const Scene& scene = height_field_geometry(
        loaded, lent.exact_normals ? GeometryFor::raster_exact_normals : GeometryFor::raster, built);
    if (scene.built.baked_texels > 0) result.passes.push_back({"normal_map_bake", scene.built.normal_map_bake_ms});
    if (plan.normal_map) result.counters["normal_map.baked_texels"] = scene.built.baked_texels;
    raster::ExactNormalStage normals =
        lent.exact_normals ? raster::setup_exact_normals(scene) : raster::ExactNormalStage{};
    raster::ShadowMaps maps = shadow_passes(scene, plan, lent, result);
    raster::ProjectorStage projectors = plan.projector ? raster::setup_projectors(scene) : raster::ProjectorStage{};
    auto evaluators_from = [&](glm::vec3 eye) {
        return evaluators_for(scene, plan, maps, projectors, eye, lent, &normals);
    };
    raster::ReflectionMaps reflections =
        reflection_passes(scene, plan, lent, evaluators_from, std::move(previous.spare_targets), result);
    raster::EffectEvaluators evaluators = with_lent_footprint(
        scene, plan, with_reflection_maps(scene, evaluators_from(scene.camera.eye), reflections), lent);
    raster::PassCounts counts;
    Clock::time_point main_start = Clock::now();
    result.image = raster::render_view(scene, raster::camera_view(scene.camera), scene.raster, evaluators,
                                        counts, std::move(previous.image), aovs);
    result.passes.push_back({"main", ms_since(main_start)});
    result.counters["passes.main"] = 1;
    add_counters(result.counters, counts);
    if (plan.projector && !lent.projector) result.counters["fragments.projector"] = projectors.evaluations();
    if (plan.normal_map && lent.exact_normals) result.counters["normal_map.exact_normals"] = normals.evaluations();
    result.total_ms = ms_since(start);
    add_shadow_map_images(scene, maps, previous.side_images, result);
    add_reflection_map_images(scene, reflections, previous.side_images, result);
    result.spare_targets = raster::release_cube_memory(reflections);  // for a repeated render's faces
    return result;
}

raster::ReflectionMaps render_reflection_maps_for(const Scene& loaded, const EffectPlan& plan,
                                                  const LentEvaluators& lent, ReflectionMapWork& work) {
    Scene built;
    const Scene& scene = height_field_geometry(loaded, GeometryFor::raster, built);
    RenderResult shadows;
    raster::ShadowMaps maps = shadow_passes(scene, plan, lent, shadows);
    work.depth_passes = maps.passes;
    raster::ProjectorStage projectors = plan.projector ? raster::setup_projectors(scene) : raster::ProjectorStage{};
    LentEvaluators faces;  // mirrors in the faces look the environment up (15.3) as lent.environment says
    faces.shadow = lent.shadow, faces.projector = lent.projector, faces.environment = lent.environment;
    auto evaluators_from = [&](glm::vec3 eye) { return evaluators_for(scene, plan, maps, projectors, eye, faces); };
    raster::ReflectionMaps reflections = raster::render_reflection_maps(scene, evaluators_from);
    work.projector_fragments = plan.projector && !lent.projector ? projectors.evaluations() : 0;
    return reflections;
}

} // namespace rt
