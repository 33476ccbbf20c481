#include "raytrace/raytrace.h"

#include "core/error.h"
#include "raytrace/embree_scene.h"
#include "raytrace/primary_rays.h"
#include "raytrace/shade_hits.h"
#include "raytrace/silhouette_mask.h"
#include "raytrace/shadow_rays.h"

#include <chrono>
#include <memory>
#include <utility>

namespace rt {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Runs `step` and records its wall-clock time as pass `name`.
template <class Step>
void timed(RenderResult& result, const char* name, Step&& step) {
    Clock::time_point start = Clock::now();
    step();
    result.passes.push_back({name, ms_since(start)});
}

// How the truth traces its primary rays: 4x4 packets (rtcIntersect16) in 32x32-pixel tiles, the fastest mode
// in bench/ on a 1M-triangle sphere and on the default scene (rtcIntersect1M streams of 8x8 rays come close).
TraceOptions truth_trace_options() {
    TraceOptions options;
    options.mode = TraceMode::packet16;
    return options;
}

// Shadow rays are cast inside the primary pass, pixel by pixel; their share of its thread time becomes pass
// "shadow_rays" (taken out of "primary_rays", so the passes still add up). Adds counter "rays.shadow" and the
// mask "shadow_boundary".
void split_shadow_time(RenderResult& result, const PrimaryPass& pass) {
    PassTime& primary = result.passes.back();
    double shadow_ms = primary.ms * pass.shadow_share;
    primary.ms -= shadow_ms;
    result.passes.push_back({"shadow_rays", shadow_ms});
    result.counters["rays.shadow"] = pass.shadow_rays;
    add_shadow_boundary(result.image);
}

// Reflected rays (15.3) are traced inside the primary pass too; their share of its thread time becomes pass
// "reflection_rays", taken out of "primary_rays" (whose time before any split is `primary_ms`). Adds counter
// "rays.reflection".
void split_reflection_time(RenderResult& result, const PrimaryPass& pass, double primary_ms) {
    double reflection_ms = primary_ms * pass.reflection_share;
    for (PassTime& p : result.passes)
        if (p.name == "primary_rays") p.ms -= reflection_ms;
    result.passes.push_back({"reflection_rays", reflection_ms});
    result.counters["rays.reflection"] = pass.reflection_rays;
}

} // namespace

RenderResult render_truth(const Scene& scene, const EffectPlan& plan) {
    RT_CHECK(scene.camera.width > 0 && scene.camera.height > 0);
    Clock::time_point start = Clock::now();
    RenderResult result;
    std::unique_ptr<EmbreeScene> embree, casters;
    timed(result, "bvh_build", [&] {
        embree = std::make_unique<EmbreeScene>(scene);
        if (plan.shadow && !all_meshes_cast_shadows(scene)) casters = std::make_unique<EmbreeScene>(shadow_casters(scene));
    });
    RayCamera camera = make_ray_camera(scene.camera);
    TruthContext context{scene, plan, *embree, camera, primary_differentials(camera), casters.get()};
    PrimaryPass pass;
    timed(result, "primary_rays", [&] { pass = render_primary_pass(context, truth_trace_options()); });
    result.image = std::move(pass.image);
    add_silhouette_mask(result.image);
    result.counters["rays.primary"] = std::uint64_t(scene.camera.width) * std::uint64_t(scene.camera.height);
    result.counters["rays.hit"] = pass.hits;
    double primary_ms = result.passes.back().ms;
    if (plan.shadow) split_shadow_time(result, pass);
    if (plan.reflection) split_reflection_time(result, pass, primary_ms);
    result.total_ms = ms_since(start);
    return result;
}

} // namespace rt
