#include "app/mixed_render.h"

#include "core/effects.h"
#include "core/error.h"
#include "core/timing.h"
#include "raster/projector.h"
#include "raster/raster.h"
#include "raster/reflection_map.h"
#include "raster/shadow_map.h"
#include "raster/texture_footprint.h"
#include "raytrace/projector_ray_evaluator.h"
#include "raytrace/raytrace.h"
#include "raytrace/reflection_ray_evaluator.h"
#include "raytrace/shadow_rays.h"
#include "raytrace/texture_footprint_evaluator.h"

#include <string>
#include <utility>
#include <vector>

namespace rt {

namespace {

bool uses(const EffectPlan& plan, const EvaluatorChoice& choice, Effect e, Evaluator which) {
    return in_plan(plan, e) && choice[e] == which;
}

// Only mixable effects may leave their renderer's default (the scene schema already refuses the others in
// effects.<name>.evaluator; attribution asks only for mixable ones).
void require_mixable(const EffectPlan& plan, const EvaluatorChoice& choice, Evaluator default_evaluator) {
    for (const EffectInfo& e : effect_table)
        if (in_plan(plan, e.effect) && choice[e.effect] != default_evaluator && !e.mixable)
            throw InputError("", "effects." + std::string(e.name) + ".evaluator",
                             "cannot be switched for " + std::string(e.name) + " yet; it can for: " +
                                 mixable_effect_names());
}

// What a mixed render did before the renderer's own passes (building the lent evaluators): its passes, in order,
// and its counters, added to the render's.
struct Lending {
    std::vector<PassTime> passes;
    Counters counters;

    template <class Step> auto timed(const char* name, Step&& step) {
        Clock::time_point start = Clock::now();
        auto out = step();
        passes.push_back({name, ms_since(start)});
        return out;
    }
    void add_to(RenderResult& result) const {
        result.passes.insert(result.passes.begin(), passes.begin(), passes.end());
        for (const PassTime& p : passes) result.total_ms += p.ms;
        for (const auto& [name, n] : counters) result.counters[name] += n;
    }
};

// The projector light of 15.4 either renderer may lend: the truth's projector rays (exact; their occluders'
// BVH built as pass "projector_bvh_build") or the raster's projective lookup (approx). `rays` and `lookup` hold
// their counts, read once the render is done (counters "rays.projector" and "fragments.projector").
struct LentProjector {
    ProjectorRayEvaluator rays;
    raster::ProjectorLookupEvaluator lookup;

    ProjectorLight light() const { return rays.light ? rays.light : lookup.light; }
    void count(Counters& counters) const {
        if (rays.rays) counters["rays.projector"] += rays.rays->load();
        if (lookup.stage) counters["fragments.projector"] += lookup.stage->evaluations();
    }
};

LentProjector lent_projector(const Scene& scene, bool exact, Lending& lending) {
    LentProjector p;
    if (!exact) {
        p.lookup = raster::projector_point_evaluator(scene);
        return p;
    }
    p.rays = projector_ray_evaluator(scene);
    lending.passes.push_back({"projector_bvh_build", p.rays.bvh_ms});
    return p;
}

// The frame's choice for each mixable effect of the plan that lights the hits of secondary rays and cube faces.
struct FrameChoice {
    bool shadow_exact = false, projector_exact = false, environment_exact = false;

    Evaluator environment() const { return environment_exact ? Evaluator::exact : Evaluator::approx; }
};

// The raster's reflected rays (15.5.1 exact): their hits' shadows and projector light are the frame's own choice:
// the truth's shadow rays when shadows are exact, else the raster's shadow maps (depth passes of their own, pass
// "reflection_shadow_maps", added to passes.shadow); the truth's projector rays when the projector is exact, else
// `projector`, the raster's lookup.
ReflectionRayEvaluator lent_reflection_rays(const Scene& scene, const EffectPlan& plan, FrameChoice frame,
                                            const ProjectorLight& projector, Lending& lending) {
    ShadowVisibility maps;
    if (plan.shadow && !frame.shadow_exact) {
        raster::ShadowMapEvaluator m =
            lending.timed("reflection_shadow_maps", [&] { return raster::shadow_map_point_evaluator(scene); });
        lending.counters["passes.shadow"] += m.passes;
        maps = m.visibility;
    }
    ReflectionRayEvaluator rays =
        reflection_ray_evaluator(scene, plan, maps, frame.projector_exact ? ProjectorLight{} : projector,
                                 frame.environment());
    lending.passes.push_back({"reflection_bvh_build", rays.bvh_ms});
    return rays;
}

// The raster's cube maps lent to the truth (15.5.1 approx), pass "reflection", counter passes.reflection: their
// faces are shaded with the frame's choice for shadows, the raster's shadow maps (added to passes.shadow) when
// approx, the truth's shadow rays (added to rays.shadow) when exact, and for the projector, the truth's projector
// rays (`projector`, exact) or the raster's varying (counted in fragments.projector).
MirrorRadiance lent_reflection_maps(const Scene& scene, const EffectPlan& plan, FrameChoice frame,
                                    const ProjectorLight& projector, Lending& lending) {
    Clock::time_point start = Clock::now();
    LentEvaluators faces;
    ShadowRayEvaluator rays;
    if (plan.shadow && frame.shadow_exact) rays = shadow_ray_evaluator(scene), faces.shadow = rays.visibility;
    if (plan.projector && frame.projector_exact) faces.projector = projector;
    faces.environment = frame.environment();
    ReflectionMapWork work;
    raster::ReflectionMaps maps = render_reflection_maps_for(scene, plan, faces, work);
    if (maps.passes > 0) lending.passes.push_back({"reflection", ms_since(start)});
    lending.counters["passes.reflection"] += maps.passes;
    if (work.depth_passes > 0) lending.counters["passes.shadow"] += work.depth_passes;
    if (work.projector_fragments > 0) lending.counters["fragments.projector"] += work.projector_fragments;
    if (rays.rays) lending.counters["rays.shadow"] += rays.rays->load();
    return raster::reflection_map_point_evaluator(scene, std::move(maps), frame.environment());
}

} // namespace

RenderResult render_raster_with(const Scene& scene, const EffectPlan& plan, const EvaluatorChoice& choice) {
    require_mixable(plan, choice, Evaluator::approx);
    bool shadow = uses(plan, choice, Effect::shadow, Evaluator::exact);
    bool reflection = uses(plan, choice, Effect::reflection, Evaluator::exact);
    bool projector = uses(plan, choice, Effect::projector, Evaluator::exact);
    bool environment = uses(plan, choice, Effect::environment, Evaluator::exact);
    bool texture = uses(plan, choice, Effect::texture, Evaluator::exact);
    bool normals = uses(plan, choice, Effect::normal_map, Evaluator::exact);  // 15.2: core's height_normal
    if (!shadow && !reflection && !projector && !environment && !texture && !normals)
        return render_raster(scene, plan);
    Lending lending;
    LentEvaluators lent;
    lent.exact_normals = normals;
    if (environment) lent.environment = Evaluator::exact;  // core's lookup of the source image: nothing to build
    RayFootprintEvaluator footprints;  // 15.1's truth: ray differentials at the fragments' pixel centres
    if (texture) {
        footprints = ray_footprint_evaluator(scene);
        lent.texture = footprints.footprint;
        lent.texture_footprint_mean = scene.truth.texture_filter == TruthTextureFilter::reference;
    }
    ShadowRayEvaluator shadow_rays;  // 15.5.2's truth, lent to the raster
    if (shadow) {
        shadow_rays = shadow_ray_evaluator(scene);
        lending.passes.push_back({"shadow_bvh_build", shadow_rays.bvh_ms});
        lent.shadow = shadow_rays.visibility;
    }
    LentProjector projectors;  // 15.4's truth for the fragments, or the raster's lookup for reflected hits
    if (projector || (reflection && plan.projector)) projectors = lent_projector(scene, projector, lending);
    if (projector) lent.projector = projectors.light();
    ReflectionRayEvaluator reflection_rays;  // 15.5.1's truth, lent to the raster
    if (reflection) {
        reflection_rays =
            lent_reflection_rays(scene, plan, {shadow, projector, environment}, projectors.light(), lending);
        lent.reflection = reflection_rays.radiance;
    }
    RenderResult result = render_raster(scene, plan, RenderResult{}, lent);
    lending.add_to(result);
    projectors.count(result.counters);
    if (shadow) result.counters["rays.shadow"] += shadow_rays.rays->load();
    if (shadow && reflection) result.counters["rays.shadow"] += reflection_rays.shadow_rays->load();
    if (projector && reflection) result.counters["rays.projector"] += reflection_rays.projector_rays->load();
    if (reflection) result.counters["rays.reflection"] += reflection_rays.rays->load();
    if (texture) result.counters["texture.footprints"] += footprints.points->load();
    return result;
}

RenderResult render_truth_with(const Scene& scene, const EffectPlan& plan, const EvaluatorChoice& choice) {
    require_mixable(plan, choice, Evaluator::exact);
    bool shadow = uses(plan, choice, Effect::shadow, Evaluator::approx);
    bool reflection = uses(plan, choice, Effect::reflection, Evaluator::approx);
    bool projector = uses(plan, choice, Effect::projector, Evaluator::approx);
    bool environment = uses(plan, choice, Effect::environment, Evaluator::approx);
    bool texture = uses(plan, choice, Effect::texture, Evaluator::approx);
    bool normals = uses(plan, choice, Effect::normal_map, Evaluator::approx);  // 15.2: the raster's coarse mesh
    if (!shadow && !reflection && !projector && !environment && !texture && !normals)
        return render_truth(scene, plan);
    Lending lending;
    LentToTruth lent;
    lent.approx_normals = normals;
    if (environment) lent.environment = Evaluator::approx;  // core's cube-map lookup: nothing to build
    raster::QuadFootprintEvaluator footprints;  // 15.1's approximation: the 2x2 quads' differences at the hits
    if (texture) footprints = raster::quad_footprint_evaluator(scene), lent.texture = footprints.footprint;
    if (shadow) {  // 15.5.2's depth passes
        raster::ShadowMapEvaluator maps =
            lending.timed("shadow", [&] { return raster::shadow_map_point_evaluator(scene); });
        lending.counters["passes.shadow"] += maps.passes;
        lent.shadow = maps.visibility;
    }
    LentProjector projectors;  // the raster's lookup for the hits, or the truth's rays for the cube faces
    if (projector || (reflection && plan.projector)) projectors = lent_projector(scene, !projector, lending);
    if (projector) lent.projector = projectors.light();
    if (reflection)  // 15.5.1's cube maps
        lent.reflection =
            lent_reflection_maps(scene, plan, {!shadow, !projector, !environment}, projectors.light(), lending);
    RenderResult result = render_truth(scene, plan, lent);
    lending.add_to(result);
    projectors.count(result.counters);
    if (texture) result.counters["texture.footprints"] += footprints.points->load();
    return result;
}

nlohmann::json evaluators_json(const EffectPlan& plan, const EvaluatorChoice& choice) {
    nlohmann::json out = nlohmann::json::object();
    for (const EffectInfo& e : effect_table)
        if (in_plan(plan, e.effect)) out[std::string(e.name)] = choice[e.effect] == Evaluator::exact ? "exact" : "approx";
    return out;
}

void require_all_approx(const Scene& scene, const EvaluatorChoice& choice, const std::string& renderer) {
    for (const EffectInfo& e : effect_table)
        if (choice[e.effect] == Evaluator::exact)
            throw InputError(scene.source_path, "effects." + std::string(e.name) + ".evaluator",
                             "\"exact\" needs the truth's rays, which the " + renderer +
                                 " renderer cannot call; use --renderer raster for a hybrid frame");
}

} // namespace rt
