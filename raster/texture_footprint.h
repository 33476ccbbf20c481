// 15.1's texture footprint as the raster computes it, lent to the truth (core/evaluators.h TextureFootprint):
// at a point seen at pixel (x, y), the differences of the perspective-correct uv of its triangle (extended plane)
// at the centres of the 2x2 quad that holds the pixel, origin (x & ~1, y & ~1), as raster/interpolate.h
// quad_uv_derivatives computes them for the main pass's fragments: the triangle projected with the raster's own
// view-projection (raster/view.h camera_view) and scene.raster's interpolation. The truth's primary hits then get
// the raster's LOD, so the difference from the truth's own is that of the footprint alone.
#pragma once

#include "core/evaluators.h"
#include "core/scene.h"

#include <atomic>
#include <cstdint>
#include <memory>

namespace rt::raster {

struct QuadFootprintEvaluator {
    TextureFootprint footprint;
    std::shared_ptr<std::atomic<std::uint64_t>> points;  // points evaluated so far, by every thread
};

// From scene.camera and scene.raster.interpolation, read once.
QuadFootprintEvaluator quad_footprint_evaluator(const Scene& scene);

} // namespace rt::raster
