// The truth's reflection rays (15.5.1, raytrace/reflection_rays.h) lent to another renderer (core/evaluators.h):
// the raster's mirror fragments then get ray-traced reflections in a rasterized frame, the hybrid renderer
// engines ship, with no cube-map passes. Each batch of mirror points is one mirror_radiance() call: reflected
// rays from every point, recursive through mirrors up to scene.truth.max_depth, their hits lit by the truth's
// direct_light() (shade_hits.h).
//
// The reflected rays see what the raster draws (a height field's coarse mesh, not the truth's fine one), in an
// Embree scene of their own. Their hits' shadows are the frame's choice: shadow rays when `shadow` is empty,
// else `shadow` (the raster's shadow maps, lent as a point evaluator), so a raster with only reflection exact
// keeps the shadow map's error in what its mirrors show. Likewise their projector light: projector rays when
// `projector` is empty, else `projector` (the raster's projective lookup).
#pragma once

#include "core/effect_plan.h"
#include "core/evaluators.h"
#include "core/scene.h"

#include <atomic>
#include <cstdint>
#include <memory>

namespace rt {

struct ReflectionRayEvaluator {
    MirrorRadiance radiance;
    std::shared_ptr<std::atomic<std::uint64_t>> rays;         // reflected rays traced so far, by every thread
    std::shared_ptr<std::atomic<std::uint64_t>> shadow_rays;  // shadow rays of their hits (0 with `shadow` lent)
    std::shared_ptr<std::atomic<std::uint64_t>> projector_rays;  // projector rays of their hits (0 with
                                                                 // `projector` lent)
    double bvh_ms = 0.0;  // building the Embree scenes of what the rays see, milliseconds
};

// `scene` and `plan` must outlive the evaluator. The points' geometric normals may be their shading normals
// (the reflected rays leave on the normal's side either way). Rays that escape see the environment looked up as
// `environment` says (core/shading.h environment_radiance).
ReflectionRayEvaluator reflection_ray_evaluator(const Scene& scene, const EffectPlan& plan,
                                                ShadowVisibility shadow = {}, ProjectorLight projector = {},
                                                Evaluator environment = Evaluator::exact);

} // namespace rt
