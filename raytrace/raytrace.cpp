#include "raytrace/raytrace.h"

#include "core/error.h"
#include "core/timing.h"
#include "raytrace/embree_scene.h"
#include "raytrace/truth_setup.h"
#include "raytrace/primary_rays.h"
#include "raytrace/shade_hits.h"
#include "raytrace/silhouette_mask.h"
#include "raytrace/texture_masks.h"
#include "raytrace/shadow_rays.h"

#include <chrono>
#include <memory>
#include <utility>

namespace rt {

namespace {

// Runs `step` and records its wall-clock time as pass `name`.
template <class Step>
void timed(RenderResult& result, const char* name, Step&& step) {
    Clock::time_point start = Clock::now();
    step();
    result.passes.push_back({name, ms_since(start)});
}

// Secondary rays (shadow 15.5.2, projector 15.4, reflection 15.3) are cast inside the primary pass, tile by
// tile in batches; each kind's share of its thread time becomes its own pass `name` ("shadow_rays", ...), taken
// out of "primary_rays" (whose time before any split is `primary_ms`), so the passes still add up. Adds the
// kind's ray counter.
void split_secondary_time(RenderResult& result, const char* name, double share, double primary_ms,
                          const char* counter, std::uint64_t rays) {
    double ms = primary_ms * share;
    for (PassTime& t : result.passes)
        if (t.name == "primary_rays") t.ms -= ms;
    result.passes.push_back({name, ms});
    result.counters[counter] = rays;
}

} // namespace

RenderResult render_truth(const Scene& scene, const EffectPlan& plan) { return render_truth(scene, plan, {}); }

RenderResult render_truth(const Scene& loaded, const EffectPlan& plan, const LentToTruth& lent) {
    RT_CHECK(loaded.camera.width > 0 && loaded.camera.height > 0);
    Clock::time_point start = Clock::now();
    RenderResult result;
    Scene built;
    const Scene& scene = truth_geometry(loaded, plan, built, result, lent.approx_normals);
    TruthScenes scenes;
    timed(result, "bvh_build", [&] { scenes = build_truth_scenes(scene, plan, plan.shadow && !lent.shadow); });
    RayCamera camera = make_ray_camera(scene.camera);
    TruthContext context = truth_context(scene, plan, scenes, camera, lent.shadow);
    context.lent_reflection = lent.reflection;
    context.lent_projector = lent.projector;
    context.environment = lent.environment;
    context.lent_texture = lent.texture;
    result.image = empty_truth_image(scene, plan);  // not timed as a pass: its first touch is not tracing
    PrimaryPass pass;
    float* reaches = nullptr;
    if (plan.reflection) {
        Image& r = result.side_images["mirror_reaches"] = Image(scene.camera.width, scene.camera.height);
        r.add_aov("object_id", {"id"}, -1.0f);
        reaches = r.aovs.at("object_id").data.data();
    }
    timed(result, "primary_rays", [&] { pass = render_primary_pass(context, truth_trace_options(), result.image, reaches); });
    add_silhouette_mask(result.image);
    if (plan.texture) add_texture_masks(result.image);
    result.counters["rays.primary"] = std::uint64_t(scene.camera.width) * std::uint64_t(scene.camera.height);
    result.counters["rays.hit"] = pass.hits;
    double primary_ms = result.passes.back().ms;
    if (plan.shadow && !lent.shadow)
        split_secondary_time(result, "shadow_rays", pass.shadow_share, primary_ms, "rays.shadow", pass.shadow_rays);
    if (plan.shadow) add_shadow_boundary(result.image);
    if (plan.shadow && plan.reflection) add_mirror_shadow_boundary(result.image);
    if (plan.projector)
        split_secondary_time(result, lent.projector ? "projector_mask_rays" : "projector_rays", pass.projector_share,
                             primary_ms, lent.projector ? "rays.projector_masks" : "rays.projector",
                             pass.projector_rays);
    if (plan.reflection && !lent.reflection)
        split_secondary_time(result, "reflection_rays", pass.reflection_share, primary_ms, "rays.reflection",
                             pass.reflection_rays);
    if (plan.reflection && lent.reflection && pass.mirror_mask_rays > 0)
        split_secondary_time(result, "mirror_mask_rays", pass.reflection_share, primary_ms, "rays.mirror_masks",
                             pass.mirror_mask_rays);
    result.total_ms = ms_since(start);
    return result;
}

} // namespace rt
