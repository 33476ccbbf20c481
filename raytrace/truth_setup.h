// What every main pass of the truth shares, in render_truth (raytrace.h) and in the supersampled reference
// (supersampled.h): the Embree scenes it traces and the context its evaluators read.
#pragma once

#include "core/effect_plan.h"
#include "core/evaluators.h"
#include "core/scene.h"
#include "raytrace/embree_scene.h"
#include "raytrace/shade_hits.h"

#include <glm/mat4x4.hpp>

#include <memory>
#include <vector>

namespace rt {

struct TruthScenes {
    std::unique_ptr<EmbreeScene> all;
    // The shadow casters alone, when shadow or projector rays are cast and some mesh casts no shadow; else null.
    std::unique_ptr<EmbreeScene> casters;
    std::vector<glm::dmat4> projector_matrices;  // B P_s M_s per scene projector (core/projector.h), with a projector
};

// How the truth traces its primary rays: 4x4 packets (rtcIntersect16) in 32x32-pixel tiles, the fastest mode
// in bench/ on a 1M-triangle sphere and on the default scene (rtcIntersect1M streams of 8x8 rays come close).
TraceOptions truth_trace_options();

// The truth's own geometry: `loaded` itself, or (15.2, a scene with height fields) their fine meshes built into
// `storage`, with pass "fine_mesh" (the build's time) added to `result`, and counter triangles.fine_mesh when the
// plan has normal_map. With `approx_normals` (15.2's approximation in the truth), the raster's geometry instead:
// the coarse rectangles and their baked maps, pass "normal_map_bake" and counter normal_map.baked_texels. The
// result lives as long as both scenes.
const Scene& truth_geometry(const Scene& loaded, const EffectPlan& plan, Scene& storage, RenderResult& result,
                            bool approx_normals = false);

// Builds the scenes (Embree's device, scenes and BVHs). `shadow_rays`: whether the truth casts shadow rays (the
// plan has shadows and no evaluator is lent for them).
TruthScenes build_truth_scenes(const Scene& scene, const EffectPlan& plan, bool shadow_rays);

// The context of one main pass through `camera`, with the primary rays' differentials scaled by
// `footprint_scale` (1: a pixel's; smaller for one sample of several).
TruthContext truth_context(const Scene& scene, const EffectPlan& plan, const TruthScenes& scenes,
                           const RayCamera& camera, ShadowVisibility lent_shadow, double footprint_scale = 1.0);

} // namespace rt
