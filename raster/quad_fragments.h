// The four fragments of a 2x2 quad that one triangle covers entirely, computed four lanes at once: what
// make_fragment (fragment.h) derives per pixel from the triangle's interpolation equations (interpolate.h), the
// varying weights, eye depth, world position, uv and the unit shading normal, and the quad's uv derivatives.
// Each lane does make_fragment's double and float operations in the same order, so the results are the same bits;
// the quad pays two vector divisions (the pixel centres, the eye depth) where make_fragment pays two per pixel.
#pragma once

#include "core/scene.h"
#include "raster/assembly.h"
#include "raster/interpolate.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace rt::raster {

// Lane k is pixel (qx + (k & 1), qy + (k >> 1)): top-left, top-right, bottom-left, bottom-right.
struct QuadLanes {
    glm::dvec3 w[4];         // varying weights (interpolate.h varying_weights)
    float eye_depth[4];      // scene units along the view axis
    glm::vec3 world[4];      // world-space position
    glm::vec3 normal[4];     // unit interpolated normal, turned towards the eye when `double_sided`
    glm::vec2 uv[4];         // texture space
    UvDerivatives duv;       // the quad's uv differences (interpolate.h quad_uv_derivatives), texture space per pixel
};

// Fills `out` for the quad at (qx, qy) of triangle `t` (set up as `s`), seen from `eye`, and returns true; returns
// false (out then undefined) where make_fragment would take another road for some lane: a triangle degenerate in
// double (the snapped fall-back of screen_barycentrics), or an interpolated normal without a usable length (the
// face normal). A normal-mapped mesh is not for this function: its normal is the map's.
bool quad_lanes(const TriangleSetup& s, const TriangleRef& t, int qx, int qy, const PixelGrid& grid,
                Interpolation mode, glm::vec3 eye, bool double_sided, QuadLanes& out);

} // namespace rt::raster
