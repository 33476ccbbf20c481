// A rasterizer pass from one view (chapter 13's pipeline): vertex stage and primitive assembly with clipping,
// binning to tiles, then per tile (in parallel) visibility with the depth test and, for a colour pass, shading
// of what survived. A depth-only pass (shadow maps, 15.5.2) keeps the whole image's visibility; a colour pass
// (the main view, cube-map faces of 15.5.1) keeps only a tile's at a time and shades it with its EffectEvaluators.
#pragma once

#include "core/image.h"
#include "core/scene.h"
#include "raster/assembly.h"
#include "raster/fragment.h"
#include "raster/rasterize.h"
#include "raster/tiles.h"
#include "raster/view.h"

#include <cstdint>

namespace rt::raster {

struct PassCounts {
    AssemblyCounts assembly;
    std::uint64_t fragments_rasterized = 0;  // covered pixel centres, before the depth test
    std::uint64_t fragments_shaded = 0;      // one per covered pixel: shade(), or an evaluator's own radiance
};

// The geometry of a view and the nearest triangle per pixel over the whole image.
struct VisibilityPass {
    Geometry geometry;
    VisibilityBuffer visibility;  // z_ndc and triangle per pixel; rect = the whole image
    PassCounts counts;
};

// Depth-only pass from `view`, tiles in parallel; with `triangles` false the buffer keeps depth alone.
VisibilityPass render_visibility(const Scene& scene, const View& view, int tile_size, bool triangles = true);

// Colour pass from `view` with the scene's raster parameters: every covered pixel shaded once, into an image
// with its AOVs when `aovs` (fragment.h make_output_image, reusing `target`'s memory when it fits).
Image render_view(const Scene& scene, const View& view, const RasterParams& params,
                  const EffectEvaluators& evaluators, PassCounts& counts, Image target = {}, bool aovs = true);

} // namespace rt::raster
