// The anti-aliased reference: the truth with truth.samples_per_pixel radiance samples per pixel, combined by the
// pixel filter (core/pixel_filter.h), as pbrt-v4's film does. Where the pixel-centre truth (raytrace.h) isolates
// a technique's error, this reference also holds what one sample per pixel loses, the aliasing at edges and on
// minified textures: the raster's error against it is its total error.
//
// Pass s of the spp passes is the truth's main pass (shade_hits.h) with every primary ray through its pixel's
// sample s; its shadow, projector and reflection rays follow that sample. The passes run one after another, each
// over the whole image in parallel, and each pixel's weighted sums are taken in pass order, so the result is the
// same bits for every thread count. Texture footprints shrink by sample_footprint_scale(spp).
#pragma once

#include "core/effect_plan.h"
#include "core/scene.h"

namespace rt {

// Output image: linear RGB, the filter-weighted mean of the samples' radiance; alpha their weighted coverage
// (1 on surfaces, 0 on the background, in between at silhouettes). No AOVs: its masks are the centre truth's.
// Passes: "bvh_build", "sample_passes" (every sample's rays and shading), "filter" (the weighted means).
// Counters: "samples_per_pixel"; "rays.primary" (width * height * spp) and "rays.hit"; "rays.shadow",
// "rays.projector", "rays.reflection" summed over the passes, each only when the plan casts such rays.
// Requires scene.truth.samples_per_pixel >= 1. Throws EmbreeError (raytrace/embree_scene.h) if Embree fails.
RenderResult render_supersampled(const Scene& scene, const EffectPlan& plan);

} // namespace rt
