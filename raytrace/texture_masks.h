// 15.1's masks in the truth: where the texture is minified (a pixel covers more than one texel, so the raster's
// filter reads coarser mip levels or aliases) and where it is magnified (one texel covers a pixel or more, so
// nearest shows blocks and bilinear blurs). The footprint is the one the truth's own lookup used: ray
// differentials (raytrace/ray_differentials.h) through texture_lod() (core/texture.h).
#pragma once

#include "core/image.h"
#include "core/scene.h"
#include "core/shading.h"

namespace rt {

// The texel footprint rho = 2^texture_lod(): max(|duv/dx|, |duv/dy|) in level-0 texels of the point's diffuse
// texture per pixel step (rho 1: a texel per pixel). 0 where the material has no diffuse texture or the point
// has no footprint (no uvs). A NaN footprint counts as rho = 1 and an unbounded one as +Inf, as the sampler
// takes them (lod 0 and the coarsest level). The lod is p.diffuse_lod when the hit computed it (diffuse_lod()).
float texel_footprint(const Scene& scene, const SurfacePoint& p);

// From AOV "texel_footprint" ("rho", written by the primary pass), adds (or replaces) the masks
// "texture_minified" ("mask": 1 where rho > 1) and "texture_magnified" (1 where 0 < rho <= 1).
void add_texture_masks(Image& image);

} // namespace rt
