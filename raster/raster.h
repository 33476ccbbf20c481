// The rasterizer: the real-time side of chapter 15, on chapter 13's pipeline (raster/pipeline.h).
#pragma once

#include "core/effect_plan.h"
#include "core/evaluators.h"
#include "core/scene.h"

#include <cstdint>

namespace rt {

// Renders the scene's main pass with the rasterizer (section 15.1 and chapter 13's pipeline) from
// scene.camera, with scene.raster's interpolation and tile size. Times each pass, counts what it did.
// Output: linear RGB in image.rgba (alpha 1 where covered; background colour with alpha 0 elsewhere), plus AOVs
//   "depth"     (Z):       eye-space distance along the view axis, scene units; 0 for background
//   "normal"    (X, Y, Z): world-space unit shading normal (facing the viewer for double-sided materials)
//   "object_id" (id):      Mesh::object_id, -1 for background
//   "uv"        (U, V):    interpolated texture coordinates
// Rows top to bottom; pixel centres at (x + 0.5, y + 0.5) as in core/camera_rays.h.
// Passes: {"shadow", ms} when the plan has shadows (the depth passes of 15.5.2, raster/shadow_map.h), then
// {"reflection", ms} when some mirror sees other geometry (the six cube-face colour passes per mirror of 15.5.1,
// raster/reflection_map.h), then {"main", ms}. Counter "passes.reflection" (cube faces rendered; present when
// the plan has reflection, 0 when every mirror only sees the environment); side images
// "reflection_map_<object>" (raster/reflection_map.h reflection_map_image). Counters: "passes.shadow" (depth passes: 6 per point light, 1 per spot or directional light;
// absent without shadows); side_images "shadow_map_<light>" (raster/shadow_map.h shadow_map_image). Counters: "passes.main" (1), "triangles.submitted", "triangles.clipped" (triangles that
// needed clipping and kept a part), "triangles.culled" (entirely outside the view volume),
// "triangles.degenerate" (zero area after snapping), "fragments.rasterized" (covered pixel centres before the
// depth test), "fragments.shaded" (shade() calls, one per covered pixel).
// The output bits do not depend on the thread count.
RenderResult render_raster(const Scene& scene, const EffectPlan& plan);

// The same, rendering the main pass into the memory of `previous.image` when it fits and the cube faces of
// 15.5.1 into previous.spare_targets (a repeated render, as a benchmark or a sweep runs one: the passes then
// write pages that are already mapped); the result is the same. The result's spare_targets hold its cube faces'
// memory for the next such render.
RenderResult render_raster(const Scene& scene, const EffectPlan& plan, RenderResult previous);

// Evaluators lent by another renderer (core/evaluators.h) that replace the raster's own; empty ones keep it.
struct LentEvaluators {
    // Shadow visibility (15.5.2) in place of the shadow maps: no depth pass is rendered (no "shadow" pass, no
    // passes.shadow, no shadow_map side image). The main pass and the cube faces (15.5.1) hand it their
    // fragments, with the interpolated normal standing in for the geometric one.
    ShadowVisibility shadow;
    // Mirror radiance (15.5.1) in place of the reflection maps, for every mirror fragment of the main pass: no
    // cube-map pass is rendered (no "reflection" pass, no passes.reflection, no reflection_map side image).
    MirrorRadiance reflection;
    // Projector light (15.4) in place of the projector's varying, for every fragment of the main pass and of the
    // cube faces: no fragments.projector counter. Each fragment hands it its triangle's corners and weights.
    ProjectorLight projector;
    // The environment (15.3) looked up in its source image (exact) instead of the cube map (approx), in the
    // background, in the mirrors that see only it and in the cube faces. Nothing is lent: both lookups are core's.
    Evaluator environment = Evaluator::approx;
    // Texture footprint (15.1) in place of the quad's differences, for every fragment of the main pass whose
    // material has a diffuse texture (and its mesh uvs): each hands it its triangle's corners, uvs and pixel, and
    // is shaded on its own with that footprint and `texture_footprint_mean` as its SurfacePoint::footprint_mean.
    // The cube faces (15.5.1) keep the raster's own; a normal map's lookup (15.2) keeps the quad's too.
    TextureFootprint texture;
    bool texture_footprint_mean = false;
    // Normal mapping's exact evaluator (15.2, raster/exact_normals.h) in place of the baked map: the height
    // fields' coarse rectangles are drawn without a map (no "normal_map_bake" pass, normal_map.baked_texels 0)
    // and their fragments, in the main pass and the cube faces, take the exact normal of h at their uv (counter
    // "normal_map.exact_normals", present when the plan has normal_map). Not lent by another renderer: core's
    // height_normal, which the truth's fine mesh carries at its vertices.
    bool exact_normals = false;
};

// The same, with some evaluators lent (a hybrid renderer: ray-traced shadows in a rasterized frame). Without
// `aovs` the image has no AOVs, only its colour (as gl/gl.h's render_gl without them), for a caller that reads the
// colour alone: the main pass then writes a quarter of the memory.
RenderResult render_raster(const Scene& scene, const EffectPlan& plan, RenderResult previous,
                           const LentEvaluators& lent, bool aovs = true);

namespace raster { struct ReflectionMaps; }

// The work render_reflection_maps_for did besides the faces, for the borrower's counters.
struct ReflectionMapWork {
    std::uint64_t depth_passes = 0;         // the shadow maps' depth passes rendered for the faces ("passes.shadow")
    std::uint64_t projector_fragments = 0;  // the faces' projector lookups without lent.projector
                                            // ("fragments.projector")
};

// The cube maps of 15.5.1 as render_raster renders them (raster/reflection_map.h render_reflection_maps), their
// faces shaded with the raster's evaluators: its own shadow maps (rendered for them) or lent.shadow, and its
// projectors or lent.projector. For lending the maps to the truth (raster/reflection_map.h
// reflection_map_point_evaluator).
raster::ReflectionMaps render_reflection_maps_for(const Scene& scene, const EffectPlan& plan,
                                                  const LentEvaluators& lent, ReflectionMapWork& work);

} // namespace rt
