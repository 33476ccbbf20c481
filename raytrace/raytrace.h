// The ground truth of chapter 15's approximations (DESIGN.md): the scene ray traced with Embree 3 through the
// same pixel centres as the rasterizer, shaded by the same core/shading.h at the exact hit.
#pragma once

#include "core/effect_plan.h"
#include "core/evaluators.h"
#include "core/scene.h"

namespace rt {

// Ground truth of the main pass: one ray through each pixel centre (core/camera_rays.h); the same shading at the
// exact hit, with the texture footprint from ray differentials (raytrace/ray_differentials.h).
// Output image: linear RGB, alpha 1 where a surface was hit, background = (scene.background, alpha 0).
// AOVs: "depth"     (channel "Z": eye-space distance along the view axis, scene units; 0 for background),
//       "normal"    ("X", "Y", "Z": unit world-space shading normal, facing the viewer for double-sided
//                    materials; 0 for background),
//       "object_id" ("id": Mesh::object_id; -1 for background),
//       "uv"        ("U", "V": texture space of core/texture.h; 0 for background),
//       "silhouette" ("mask": 1 where the object id changes within the 3 x 3 neighbourhood; silhouette_mask.h).
// With textures in the plan (15.1, raytrace/texture_masks.h): "texel_footprint" ("rho": level-0 texels of the
// diffuse texture per pixel step, 2^lod of the truth's lookup; 0 off textured surfaces) and the masks
// "texture_minified" (rho > 1) and "texture_magnified" (0 < rho <= 1).
// Passes timed: "bvh_build" (Embree device, scene and BVH), "primary_rays" (ray generation, tracing and, tile by
// tile right after it, surface points, ray differentials, shading and AOVs); total_ms covers both and the
// allocation of the image. (bench/ times tracing alone.)
// With shadows in the plan (15.5.2, raytrace/shadow_rays.h): AOVs "shadow" ("mask": 1 where some shadow-casting
// light that faces the point, n.l > 0 and inside a spot's outer cone, is occluded; 0 elsewhere and on the
// background) and "shadow_boundary" ("mask": covered pixels within 2 pixels of both shadow values); pass
// "shadow_rays" (the share of the primary pass's time spent casting shadow rays, taken out of "primary_rays").
// With mirrors too (15.5.1): "mirror_shadow" (mirror pixels whose reflected path reaches a surface in shadow)
// and "mirror_shadow_boundary" (mirror pixels within 2 pixels of mirror pixels of both mirror_shadow values):
// the shadow error a mirror shows, told apart from the mirror's own. Likewise "mirror_projector_lit" and
// "mirror_projector_occluded" with a projector and mirrors.
// With mirrors, side image "mirror_reaches" (not written by `run`; for the report): its AOV "object_id" ("id")
// holds, at each mirror pixel, the object id of the ordinary surface the reflected path reaches, -1 where the
// path escapes into the environment (or ends black at truth.max_depth) and off the mirrors.
// Counters: "rays.primary" (= width * height), "rays.hit", "rays.shadow" (with shadows: one per hit and
// shadow-casting light that faces it). Only rays the plan needs are cast.
// The same bits for any thread count. Throws EmbreeError (raytrace/embree_scene.h) if Embree fails.
RenderResult render_truth(const Scene& scene, const EffectPlan& plan);

// Evaluators lent by another renderer (core/evaluators.h) that replace the truth's own; empty ones keep it.
struct LentToTruth {
    // Shadow visibility (15.5.2) in place of shadow rays, at primary hits and at reflected rays' hits: no
    // "shadow_rays" pass and no rays.shadow counter; the "shadow" mask is where it lets less than half through.
    ShadowVisibility shadow;
    // Mirror radiance (15.5.1) in place of reflection rays at the primary mirror hits: no "reflection_rays" pass
    // and no rays.reflection counter. The masks of what the mirrors show ("mirror_shadow", ...,
    // "mirror_reaches") are still the reflected paths' (shade_hits.h): those paths are traced for the masks
    // alone, pass "mirror_mask_rays", counter "rays.mirror_masks" (their reflected rays; the shadow and projector
    // rays of their hits are not counted), only when the plan has such masks.
    MirrorRadiance reflection;
    // Projector light (15.4) in place of the exact mapping and its visibility ray, at primary hits and at
    // reflected rays' hits: each hit hands it its triangle's corners and barycentric weights. The masks
    // "projector_lit" and "projector_occluded" (and the mirror ones) are still the projector rays': those are
    // traced for the masks alone, pass "projector_mask_rays" and counter "rays.projector_masks" in place of
    // "projector_rays" and rays.projector.
    ProjectorLight projector;
    // The environment (15.3) looked up in the cube map a real-time renderer uses (approx) instead of the source
    // image (exact), where primary and reflected rays escape. Nothing is lent: both lookups are core's.
    Evaluator environment = Evaluator::exact;
    // Texture footprint (15.1) in place of the ray differentials, at the primary hits of surfaces with a diffuse
    // texture (and uvs): each hit hands it its triangle's corners, uvs and pixel, and its diffuse texture is looked
    // up with the material's filter at that footprint's lod (SurfacePoint::footprint_mean false, whatever
    // truth.texture_filter says). The hits of reflected rays keep the ray differentials' footprint, a normal map's
    // lookup (15.2) keeps the truth's, and so do the masks "texture_minified" and "texture_magnified".
    TextureFootprint texture;
    // Normal mapping's approximation (15.2): the truth traces the raster's geometry for the height fields, the
    // coarse rectangle with its baked map (core/height_field.h GeometryFor::raster), and shades its hits with the
    // mapped normal as it does any normal-mapped mesh (raytrace/hit.cpp): pass "normal_map_bake" and counter
    // normal_map.baked_texels in place of "fine_mesh" and triangles.fine_mesh. The "normal_mapped" mask is then
    // the coarse surface's (where the rectangle is seen; the reference truth's mask is the fine mesh's).
    bool approx_normals = false;
};

// The same, with some evaluators lent: the truth with one approximation in it, that approximation's error alone.
RenderResult render_truth(const Scene& scene, const EffectPlan& plan, const LentToTruth& lent);

} // namespace rt
