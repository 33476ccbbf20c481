#include "raytrace/truth_setup.h"

#include "core/height_field.h"
#include "core/projector.h"

namespace rt {

TraceOptions truth_trace_options() {
    TraceOptions options;
    options.mode = TraceMode::packet16;
    return options;
}

const Scene& truth_geometry(const Scene& loaded, const EffectPlan& plan, Scene& storage, RenderResult& result,
                            bool approx_normals) {
    if (approx_normals) {
        const Scene& scene = height_field_geometry(loaded, GeometryFor::raster, storage);
        if (scene.built.baked_texels > 0) result.passes.push_back({"normal_map_bake", scene.built.normal_map_bake_ms});
        if (plan.normal_map) result.counters["normal_map.baked_texels"] = scene.built.baked_texels;
        return scene;
    }
    const Scene& scene = height_field_geometry(loaded, GeometryFor::truth, storage);
    if (scene.built.fine_mesh_triangles > 0) result.passes.push_back({"fine_mesh", scene.built.fine_mesh_ms});
    if (plan.normal_map) result.counters["triangles.fine_mesh"] = scene.built.fine_mesh_triangles;
    return scene;
}

TruthScenes build_truth_scenes(const Scene& scene, const EffectPlan& plan, bool shadow_rays) {
    TruthScenes s;
    s.all = std::make_unique<EmbreeScene>(scene);
    if ((shadow_rays || plan.projector) && !all_meshes_cast_shadows(scene))
        s.casters = std::make_unique<EmbreeScene>(shadow_casters(scene));
    if (plan.projector)
        for (const Projector& p : scene.projectors) s.projector_matrices.push_back(projector_matrix(p));
    return s;
}

TruthContext truth_context(const Scene& scene, const EffectPlan& plan, const TruthScenes& scenes,
                           const RayCamera& camera, ShadowVisibility lent_shadow, double footprint_scale) {
    PrimaryDifferentials differentials = primary_differentials(camera);
    if (footprint_scale != 1.0) {
        differentials.dD_dx *= footprint_scale;
        differentials.dD_dy *= footprint_scale;
    }
    return {scene, plan, *scenes.all, camera, differentials, scenes.casters.get(), scenes.projector_matrices,
            std::move(lent_shadow), MirrorRadiance{}, ProjectorLight{}, true, TextureFootprint{}};
}

} // namespace rt
