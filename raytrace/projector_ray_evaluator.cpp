#include "raytrace/projector_ray_evaluator.h"

#include "core/projector.h"
#include "core/timing.h"
#include "raytrace/embree_scene.h"
#include "raytrace/hit.h"
#include "raytrace/projector_rays.h"
#include "raytrace/shadow_rays.h"

#include <tbb/enumerable_thread_specific.h>

#include <vector>

namespace rt {

namespace {

// One thread's scratch space, reused from batch to batch.
struct ProjectorWork {
    std::vector<SurfaceHit> hits;
    ProjectorBatch rays;
};

struct ProjectorRayContext {
    const Scene* scene = nullptr;
    std::unique_ptr<EmbreeScene> occluders;
    std::vector<glm::dmat4> matrices;  // projector_matrix() per scene projector
    std::shared_ptr<std::atomic<std::uint64_t>> rays = std::make_shared<std::atomic<std::uint64_t>>(0);
    mutable tbb::enumerable_thread_specific<ProjectorWork> work;
};

// Point k of the batch as a hit at its own position (a ray of length 0 from it), which is where
// trace_projector_rays() evaluates the mapping.
void as_hit(const PointBatch& batch, std::size_t k, SurfaceHit& h) {
    h.ray.origin = batch.position[k];
    h.ray.direction = glm::vec3(0.0f);
    h.hit.t = 0.0f;
    h.point.position = batch.position[k];
    h.point.normal = batch.normal[k];
    h.geometric_normal = batch.geometric_normal[k];
}

void projector_rays_of_points(const ProjectorRayContext& c, const TrianglePointBatch& batch,
                              std::span<glm::vec3> out) {
    ProjectorWork& work = c.work.local();
    std::size_t n = batch.points.position.size();
    work.hits.resize(n);
    for (std::size_t k = 0; k < n; ++k) as_hit(batch.points, k, work.hits[k]);
    trace_projector_rays(*c.occluders, *c.scene, c.matrices, work.hits, work.rays);
    std::size_t projectors = work.rays.projectors;
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t j = 0; j < projectors; ++j)
            out[k * max_projectors + j] = work.rays.projected[k * projectors + j];
    *c.rays += work.rays.rays;
}

} // namespace

ProjectorRayEvaluator projector_ray_evaluator(const Scene& scene) {
    Clock::time_point start = Clock::now();
    auto c = std::make_shared<ProjectorRayContext>();
    c->scene = &scene;
    c->occluders = std::make_unique<EmbreeScene>(raster_shadow_casters(scene));
    for (const Projector& p : scene.projectors) c->matrices.push_back(projector_matrix(p));
    ProjectorRayEvaluator e;
    e.rays = c->rays;
    e.bvh_ms = ms_since(start);
    e.light = make_lent_evaluator<TrianglePointBatch, std::span<glm::vec3>, ProjectorRayContext>(
        c, &projector_rays_of_points);
    return e;
}

} // namespace rt
