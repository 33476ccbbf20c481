// The truth's main pass and its evaluators: tile by tile, primary rays are traced in packets, each hit becomes
// a SurfaceHit (raytrace/hit.h), and the truth's evaluator of each planned effect runs on the tile's hits as one
// batch (shadow_rays.cpp, projector_rays.cpp, reflection_rays.cpp), before core's shade() combines what they
// found. No evaluator is called per pixel; the results do not depend on how tiles are spread over threads.
#pragma once

#include "core/effect_plan.h"
#include "core/evaluators.h"
#include "core/image.h"
#include "core/scene.h"
#include "core/shading.h"
#include "raytrace/embree_scene.h"
#include "raytrace/hit.h"
#include "raytrace/primary_rays.h"
#include "raytrace/projector_rays.h"
#include "raytrace/ray_differentials.h"
#include "raytrace/shadow_rays.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace rt {

// Everything the evaluators need, read-only and shared by all threads.
struct TruthContext {
    const Scene& scene;
    const EffectPlan& plan;
    const EmbreeScene& embree;
    const RayCamera& camera;
    PrimaryDifferentials differentials;  // of the camera's primary rays
    const EmbreeScene* casters = nullptr;  // what shadow and projector rays see when some
                                           // mesh casts no shadow; null: embree
    std::vector<glm::dmat4> projector_matrices;  // B P_s M_s per scene projector (core/projector.h), with a projector
    ShadowVisibility lent_shadow;  // when set, the shadow visibility of every hit instead of shadow rays
                                   // (render_truth's LentEvaluators)
    MirrorRadiance lent_reflection;  // when set, the radiance of every primary mirror hit instead of reflected
                                     // rays, which are then traced for the masks of what mirrors show alone
    ProjectorLight lent_projector;  // when set, the projected texels of every hit instead of the exact mapping's;
                                    // the projector rays are then traced for the masks alone,
    bool projector_masks = true;    // unless this is false (a caller that reads no mask)
    TextureFootprint lent_texture;  // when set, the diffuse texture's footprint at every textured primary hit
                                    // instead of its ray differentials' (raytrace.h LentToTruth::texture)
    Evaluator environment = Evaluator::exact;  // 15.3 where rays escape: the source image (exact) or the cube
                                               // map (approx; core/shading.h environment_radiance)
    TraceMode reflection_trace = TraceMode::packet16;  // how reflected rays reach Embree (reflection_rays.h)
};

// What the truth's evaluators cost, tallied per thread.
struct EvaluatorTally {
    std::uint64_t shadow_rays = 0;      // shadow rays cast, at primary hits and at the hits of reflected rays
    std::uint64_t projector_rays = 0;   // projector visibility rays cast (15.4), likewise
    std::uint64_t reflection_rays = 0;  // reflected rays traced from mirrors (reflection_rays.h)
    std::uint64_t mirror_mask_rays = 0;  // ... for the masks alone, with the mirrors' radiance lent
    std::uint64_t projector_mask_rays = 0;  // projector rays for the masks alone, with the projector light lent
    double shadow_ns = 0.0;             // thread time of the primary hits' shadow rays, nanoseconds
    double projector_ns = 0.0;          // ... of the primary hits' projector mapping and rays
    double reflection_ns = 0.0;         // ... of the mirrors' reflected rays, their hits' light included
};

// Scratch space of direct_light(), reused from batch to batch.
struct LightScratch {
    ShadowBatch shadow;
    ProjectorBatch projector;
    std::vector<glm::vec3> position, normal, geometric_normal;  // the hits as a PointBatch, for lent evaluators
    std::vector<glm::vec3> corner;                              // their triangles' corners, 3 per hit
    std::vector<glm::dvec3> weights;                            // their barycentric weights there
    std::vector<glm::vec3> lent_projected;                      // hits x max_projectors
};

// The direct light at an ordinary (non-mirror) surface hit: shade() seen from the hit's ray origin, with the
// light visibility of the shadow rays (shadow_rays.h) when the plan has shadows and the projected colours of the
// projector rays (projector_rays.h) when it has a projector, and the masks they set.
struct DirectLight {
    glm::vec3 radiance{0.0f};
    float shadow = 0.0f;              // mask "shadow": some facing shadow-casting light is blocked
    float projector_lit = 0.0f;       // mask "projector_lit"
    float projector_occluded = 0.0f;  // mask "projector_occluded"
    float object = -1.0f;             // the lit surface's Mesh::object_id; -1 for none (a path that escaped)
};

// Lights a batch of ordinary hits (primary hits, or the hits of reflected rays) alike: out[i] for hits[i] (out is
// resized). With context.lent_projector the projected light is the lent evaluator's, and the projector rays are
// traced for the masks alone (tallied as projector_mask_rays, not projector_rays). With secondary rays in the plan the hits' geometric normals must have been computed. Adds the rays
// and the evaluators' times to `tally`.
// `order`: the order the hits' shadow rays are queued in (trace_shadow_rays()), never a result.
void direct_light(const TruthContext& context, std::span<const SurfaceHit> hits, LightScratch& scratch,
                  std::vector<DirectLight>& out, EvaluatorTally& tally, std::span<const std::uint32_t> order = {});

// The colour and AOVs the truth writes (raytrace.h), allocated and set to their background values: colour
// (scene.background, alpha 0), depth 0, normal 0, object_id -1, uv 0, and the masks of the plan's effects 0.
Image empty_truth_image(const Scene& scene, const EffectPlan& plan);

// The main pass of the truth into `image` (from empty_truth_image): parallel over image_tiles(), each tile's
// primary rays are traced (trace_primary_tile) and its hits evaluated right away, batch by batch, so no
// image-sized ray or hit buffer is needed. Writes AOV "shadow" when the plan has shadows, "projector_lit" and
// "projector_occluded" when it has a projector, "mirror" when it has reflections, "normal_mapped" with normal maps,
// and with reflections, the masks of what each mirror pixel shows: "mirror_shadow" with shadows,
// "mirror_projector_lit" and "mirror_projector_occluded" with a projector.
struct PrimaryPass {
    std::uint64_t hits = 0;   // primary rays that hit a surface
    std::uint64_t shadow_rays = 0;
    double shadow_share = 0.0;  // fraction of the tiles' thread time spent casting shadow rays, in [0, 1]
    std::uint64_t projector_rays = 0;       // with lent_projector: the rays traced for the masks alone
    double projector_share = 0.0;  // the same for the projectors' mapping and visibility rays
    std::uint64_t reflection_rays = 0;
    double reflection_share = 0.0;  // the same for reflected rays (mirrors), for the masks alone when lent
    std::uint64_t mirror_mask_rays = 0;  // with lent_reflection: the reflected rays traced for the masks alone
};

// With `mirror_reaches` (width * height floats, preset -1), also, at each mirror pixel, the object id of the
// ordinary surface its reflected path reaches (-1 when it escapes into the environment or ends black).
PrimaryPass render_primary_pass(const TruthContext& context, const TraceOptions& options, Image& image,
                                float* mirror_reaches = nullptr);

} // namespace rt
