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
#include <span>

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

// One colour pass of render_views: the view, the evaluators that shade it, where its colour goes (colour alone, no
// AOVs; rows in either order, fragment.h OutputChannels) and what it did.
struct ViewJob {
    View view;
    const EffectEvaluators* evaluators = nullptr;  // must outlive render_views
    OutputChannels out;                            // view.width x view.height pixels
    PassCounts counts;                             // filled by render_views
};

// Colour passes from several views as one parallel job over view x tile, so that no pass waits for the one before
// it (the cube faces of 15.5.1). Each pixel of each job gets the colour render_view(scene, job.view, params,
// *job.evaluators, counts, {}, false) gives it, uncovered pixels included (the environment along the pixel's
// direction, or the background colour), with alpha 1 everywhere (render_view leaves 0 where uncovered), as a
// cube face's texels; the counts are render_view's. The bits depend neither on the thread count nor on which
// jobs are rendered together.
void render_views(const Scene& scene, const RasterParams& params, std::span<ViewJob> jobs);

} // namespace rt::raster
