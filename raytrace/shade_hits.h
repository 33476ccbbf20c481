// The truth's main pass and its per-pixel evaluation: tile by tile, primary rays are traced and each hit becomes
// a SurfacePoint (raytrace/hit.h), shaded by core's shade() with the truth's evaluator of each planned effect.
// Shadow rays (shadow_rays.cpp) and reflection rays (reflection_rays.cpp) plug into evaluate_pixel (or, to trace
// them in packets too, into the tile loop between tracing and evaluation): they need the context below and
// return what shade() consumes (light_visibility, a reflected radiance).
#pragma once

#include "core/effect_plan.h"
#include "core/image.h"
#include "core/scene.h"
#include "core/shading.h"
#include "raytrace/embree_scene.h"
#include "raytrace/primary_rays.h"
#include "raytrace/ray_differentials.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace rt {

// Everything the per-hit evaluators need, read-only and shared by all threads.
struct TruthContext {
    const Scene& scene;
    const EffectPlan& plan;
    const EmbreeScene& embree;
    const RayCamera& camera;
    PrimaryDifferentials differentials;  // of the camera's primary rays
    const EmbreeScene* casters = nullptr;  // what shadow and projector rays see when some
                                           // mesh casts no shadow; null: embree
    std::vector<glm::dmat4> projector_matrices;  // B P_s M_s per scene projector (core/projector.h), with a projector
};

// What the truth found at one pixel: the colour and the values of the AOVs (see raytrace.h).
struct PixelSample {
    glm::vec4 rgba{0.0f};
    float depth = 0.0f;
    glm::vec3 normal{0.0f};
    float object_id = -1.0f;
    glm::vec2 uv{0.0f};
    float shadow = 0.0f;  // mask "shadow": 1 when a shadow-casting light that reaches the point is occluded
    float projector_lit = 0.0f;       // mask "projector_lit" (raytrace/projector_rays.h)
    float projector_occluded = 0.0f;  // mask "projector_occluded"
    float mirror = 0.0f;  // mask "mirror": 1 when the primary hit is a mirror (15.3)
    float normal_mapped = 0.0f;  // mask "normal_mapped" (15.2): the surface is normal-mapped or a fine height field
};

// One thread's scratch space and tallies for evaluate_pixel.
struct PixelWork {
    std::vector<float> visibility;  // one factor per scene light, refilled per pixel
    std::uint64_t shadow_rays = 0;  // shadow rays cast
    double shadow_ns = 0.0;         // thread time spent casting them, nanoseconds
    std::uint64_t projector_rays = 0;  // projector visibility rays cast (15.4)
    double projector_ns = 0.0;         // thread time spent on the projectors' mapping and rays, nanoseconds
    std::uint64_t reflection_rays = 0;  // reflected rays traced from mirrors (reflection_rays.h)
    double reflection_ns = 0.0;         // thread time spent on them (their secondary shadow rays included)
};

// What a primary ray that hits nothing sees along its `direction`: the environment (15.3) or the background
// colour, with alpha 0.
PixelSample background_sample(const Scene& scene, glm::vec3 direction);

// The direct light at an ordinary (non-mirror) surface point `p` that `ray` found at `hit`, and what it cost:
// shade() seen from ray.origin, with shadow rays (raytrace/shadow_rays.h) giving its light visibility when the
// plan has shadows and projector rays (raytrace/projector_rays.h) its projected colours when it has a projector.
// Primary hits and the hits of reflected rays (raytrace/reflection_rays.h) are lit alike through it.
struct DirectLight {
    glm::vec3 radiance{0.0f};
    float shadow = 0.0f;              // mask "shadow": some facing shadow-casting light is blocked
    float projector_lit = 0.0f;       // mask "projector_lit"
    float projector_occluded = 0.0f;  // mask "projector_occluded"
    std::uint64_t shadow_rays = 0;
    std::uint64_t projector_rays = 0;
    double shadow_ns = 0.0;     // thread time of the shadow rays, nanoseconds
    double projector_ns = 0.0;  // thread time of the projectors' mapping and rays, nanoseconds
};
// `visibility` is scratch space, one float per scene light.
DirectLight direct_light(const TruthContext& context, const TracedRay& ray, const RayHit& hit, const SurfacePoint& p,
                         std::vector<float>& visibility);

// The pixel whose primary ray `ray` found `hit` (background when it found nothing); with shadows in the plan,
// shadow rays (raytrace/shadow_rays.h) give shade() its light visibility; with a projector, projector rays
// (raytrace/projector_rays.h) its projected colours.
PixelSample evaluate_pixel(const TruthContext& context, const TracedRay& ray, const RayHit& hit, PixelWork& work);

// The main pass of the truth: parallel over image_tiles(), each tile's primary rays are traced
// (trace_primary_tile) and its pixels evaluated right away, so no image-sized ray or hit buffer is needed.
struct PrimaryPass {
    Image image;              // colour and AOVs (raytrace.h); AOV "shadow" when the plan has shadows,
                              // "projector_lit" and "projector_occluded" when it has a projector, "mirror"
                              // when it has reflections
    std::uint64_t hits = 0;   // primary rays that hit a surface
    std::uint64_t shadow_rays = 0;
    double shadow_share = 0.0;  // fraction of the tiles' thread time spent casting shadow rays, in [0, 1]
    std::uint64_t projector_rays = 0;
    double projector_share = 0.0;  // the same for the projectors' mapping and visibility rays
    std::uint64_t reflection_rays = 0;
    double reflection_share = 0.0;  // the same for reflected rays (mirrors)
};

PrimaryPass render_primary_pass(const TruthContext& context, const TraceOptions& options);

} // namespace rt
