// The truth's projector rays (15.4, raytrace/projector_rays.h) lent to another renderer (core/evaluators.h): the
// raster's fragments then get the exact mapping B P_s M_s x at their point, in double, and a visibility ray to
// each projector, so a projector's light no longer passes through occluders in a rasterized frame. Each batch of
// points is one trace_projector_rays() call; the points' triangle corners and weights are not read.
//
// The rays see what the raster draws that casts shadows (a height field's coarse mesh, not the truth's fine one,
// raytrace/shadow_rays.h raster_shadow_casters), in an Embree scene of their own.
#pragma once

#include "core/evaluators.h"
#include "core/scene.h"

#include <atomic>
#include <cstdint>
#include <memory>

namespace rt {

struct ProjectorRayEvaluator {
    ProjectorLight light;
    std::shared_ptr<std::atomic<std::uint64_t>> rays;  // visibility rays cast so far, by every thread
    double bvh_ms = 0.0;  // building the occluders' Embree scene, milliseconds
};

// `scene` must outlive the evaluator.
ProjectorRayEvaluator projector_ray_evaluator(const Scene& scene);

} // namespace rt
