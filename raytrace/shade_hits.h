// Per-pixel evaluation of the ground truth: a primary hit becomes a SurfacePoint (raytrace/hit.h), shaded by
// core's shade() with the truth's evaluator of each planned effect. Shadow rays (shadow_rays.cpp) and reflection
// rays (reflection_rays.cpp) plug in here: they need the context below and return what shade() consumes.
#pragma once

#include "core/effect_plan.h"
#include "core/image.h"
#include "core/scene.h"
#include "raytrace/embree_scene.h"
#include "raytrace/primary_rays.h"
#include "raytrace/ray_differentials.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <vector>

namespace rt {

// Everything the per-hit evaluators need, read-only and shared by all threads.
struct TruthContext {
    const Scene& scene;
    const EffectPlan& plan;
    const EmbreeScene& embree;
    const RayCamera& camera;
    PrimaryDifferentials differentials;  // of the camera's primary rays
};

// What the truth found at one pixel: the colour and the values of the AOVs (see raytrace.h).
struct PixelSample {
    glm::vec4 rgba{0.0f};
    float depth = 0.0f;
    glm::vec3 normal{0.0f};
    float object_id = -1.0f;
    glm::vec2 uv{0.0f};
};

PixelSample background_sample(const Scene& scene);

// The pixel whose primary ray `ray` found `hit` (background when it found nothing).
PixelSample evaluate_pixel(const TruthContext& context, const TracedRay& ray, const RayHit& hit);

// The image with its AOVs from each pixel's primary ray and hit (both row-major, top row first), parallel
// over rows.
Image shade_primary_hits(const TruthContext& context, const std::vector<TracedRay>& rays,
                         const std::vector<RayHit>& hits);

} // namespace rt
