#include "app/mixed_render.h"

#include "core/effects.h"
#include "core/error.h"
#include "core/timing.h"
#include "raster/raster.h"
#include "raster/shadow_map.h"
#include "raytrace/raytrace.h"
#include "raytrace/shadow_rays.h"

#include <string>
#include <utility>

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

void put_pass_first(RenderResult& result, const char* name, double ms) {
    result.passes.insert(result.passes.begin(), PassTime{name, ms});
    result.total_ms += ms;
}

} // namespace

RenderResult render_raster_with(const Scene& scene, const EffectPlan& plan, const EvaluatorChoice& choice) {
    require_mixable(plan, choice, Evaluator::approx);
    if (!uses(plan, choice, Effect::shadow, Evaluator::exact)) return render_raster(scene, plan);
    ShadowRayEvaluator rays = shadow_ray_evaluator(scene);  // 15.5.2's truth, lent to the raster
    RenderResult result = render_raster(scene, plan, RenderResult{}, LentEvaluators{rays.visibility});
    put_pass_first(result, "shadow_bvh_build", rays.bvh_ms);
    result.counters["rays.shadow"] = rays.rays->load();
    return result;
}

RenderResult render_truth_with(const Scene& scene, const EffectPlan& plan, const EvaluatorChoice& choice) {
    require_mixable(plan, choice, Evaluator::exact);
    if (!uses(plan, choice, Effect::shadow, Evaluator::approx)) return render_truth(scene, plan);
    Clock::time_point start = Clock::now();
    raster::ShadowMapEvaluator maps = raster::shadow_map_point_evaluator(scene);  // 15.5.2's depth passes
    double shadow_ms = ms_since(start);
    RenderResult result = render_truth(scene, plan, LentToTruth{maps.visibility});
    put_pass_first(result, "shadow", shadow_ms);
    result.counters["passes.shadow"] = maps.passes;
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
