// 15.1's texture footprint as the truth computes it, lent to another renderer (core/evaluators.h
// TextureFootprint): at a point seen at pixel (x, y), the uv derivatives from the ray differentials of the
// camera's primary ray through the pixel centre (raytrace/ray_differentials.h, the truth's primary_footprint in
// raytrace/hit.h) transferred to the plane of the point's triangle: the same operations as the truth's own
// primary hits, on the corners the batch gives. No ray is traced: the differentials are the camera's and the
// plane is the triangle's, so nothing needs Embree.
#pragma once

#include "core/evaluators.h"
#include "core/scene.h"

#include <atomic>
#include <cstdint>
#include <memory>

namespace rt {

struct RayFootprintEvaluator {
    TextureFootprint footprint;
    std::shared_ptr<std::atomic<std::uint64_t>> points;  // points evaluated so far, by every thread
};

// From scene.camera, read once.
RayFootprintEvaluator ray_footprint_evaluator(const Scene& scene);

} // namespace rt
