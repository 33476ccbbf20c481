#include "raytrace/reflection_ray_evaluator.h"

#include "core/error.h"
#include "core/height_field.h"
#include "core/timing.h"
#include "raytrace/reflection_rays.h"
#include "raytrace/truth_setup.h"

#include <glm/geometric.hpp>
#include <tbb/enumerable_thread_specific.h>

#include <optional>
#include <utility>
#include <vector>

namespace rt {

namespace {

// One thread's scratch space, reused from batch to batch.
struct MirrorWork {
    HitBuffer hits;
    ReflectionScratch reflection;
    std::vector<glm::vec3> radiance;
};

// Everything a batch reads; built once, never moved (the truth context refers to its members).
struct ReflectionRayContext {
    Scene scene;
    EffectPlan plan;
    TruthScenes scenes;
    RayCamera camera;
    std::optional<TruthContext> truth;
    std::shared_ptr<std::atomic<std::uint64_t>> rays = std::make_shared<std::atomic<std::uint64_t>>(0);
    std::shared_ptr<std::atomic<std::uint64_t>> shadow_rays = std::make_shared<std::atomic<std::uint64_t>>(0);
    std::shared_ptr<std::atomic<std::uint64_t>> projector_rays = std::make_shared<std::atomic<std::uint64_t>>(0);
    mutable tbb::enumerable_thread_specific<MirrorWork> work;
};

// Mirror point k of the batch as a hit of the ray from its eye.
void as_hit(const MirrorBatch& batch, std::size_t k, SurfaceHit& h) {
    h.ray.origin = batch.eye[k];
    h.ray.direction = batch.points.position[k] - batch.eye[k];
    h.point.position = batch.points.position[k];
    h.point.normal = batch.points.normal[k];
    h.point.material = batch.material[k];
    h.point.object_id = batch.object_id[k];
    h.geometric_normal = batch.points.geometric_normal[k];
}

void reflection_rays_of_points(const ReflectionRayContext& c, const MirrorBatch& batch, std::span<glm::vec3> out) {
    MirrorWork& work = c.work.local();
    std::size_t n = batch.points.position.size();
    work.hits.reset(n);
    for (std::size_t k = 0; k < n; ++k) as_hit(batch, k, work.hits.add(k));
    EvaluatorTally tally;
    mirror_radiance(*c.truth, work.hits.span(), 1, work.reflection, work.radiance, tally);
    for (std::size_t k = 0; k < n; ++k) out[k] = work.radiance[k];
    *c.rays += tally.reflection_rays;
    *c.shadow_rays += tally.shadow_rays;
    *c.projector_rays += tally.projector_rays;
}

} // namespace

ReflectionRayEvaluator reflection_ray_evaluator(const Scene& scene, const EffectPlan& plan, ShadowVisibility shadow,
                                                ProjectorLight projector, Evaluator environment) {
    Clock::time_point start = Clock::now();
    auto c = std::make_shared<ReflectionRayContext>();
    c->scene = with_height_field_geometry(scene, GeometryFor::raster);
    c->plan = plan;
    c->scenes = build_truth_scenes(c->scene, c->plan, c->plan.shadow && !shadow);
    c->camera = make_ray_camera(c->scene.camera);
    c->truth.emplace(truth_context(c->scene, c->plan, c->scenes, c->camera, std::move(shadow)));
    c->truth->lent_projector = std::move(projector);
    c->truth->projector_masks = false;  // the raster reads no mask
    c->truth->environment = environment;
    ReflectionRayEvaluator e;
    e.rays = c->rays;
    e.shadow_rays = c->shadow_rays;
    e.projector_rays = c->projector_rays;
    e.bvh_ms = ms_since(start);
    e.radiance = make_lent_evaluator<MirrorBatch, std::span<glm::vec3>, ReflectionRayContext>(
        c, &reflection_rays_of_points);
    return e;
}

} // namespace rt
