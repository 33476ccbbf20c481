// The truth's ideal texture filter (section 15.1; scene key truth.texture_filter = reference): the mean of the
// texture over the pixel's exact footprint, so that nearest, bilinear and trilinear can be ranked by their
// distance from one and the same reference instead of each from a truth that filters as it does.
//
// Footprint: the parallelogram uv + a duv_dx + b duv_dy, a, b in [-1/2, 1/2] (texture space, texture.h): the
// pixel's square under a box filter, mapped into texture space to first order by the ray differentials.
// Texture: what its texels say, each texel a square of constant colour. That is exactly what a baked
// checkerboard is, and what the mip chain's 2x2 box filter assumes, so no reconstruction filter of the
// reference's own blurs or shifts it. The sampler's wrap modes apply; its filter does not.
//
// Integration: the midpoint rule on an n_a x n_b grid over the parallelogram, at least 8 points along each
// edge and 4 per texel it crosses, in the finest mip level where that takes at most 4,096 points (a level-L
// texel is the box mean of its 2^L x 2^L level-0 texels, so a coarser level is the same integral at a
// coarser grain). The result is deterministic and, for a footprint whose edges lie on texel boundaries, exact
// up to float rounding.
#pragma once

#include "core/texture.h"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace rt {

// The grid and level that integrate one footprint (exposed for tests).
struct FootprintGrid {
    int level = 0;       // the mip level whose texels are read
    int points_a = 1;    // midpoints along duv_dx
    int points_b = 1;    // midpoints along duv_dy
};

inline constexpr int footprint_points_per_texel = 4;
inline constexpr int footprint_min_points = 8;      // per edge, also for a footprint inside one texel
inline constexpr int footprint_max_points = 4096;   // per footprint

// The grid for a footprint: level 0 and one point for a zero or NaN footprint (the texel under uv), the
// coarsest level and one point for an unbounded one (the texture's mean).
FootprintGrid footprint_grid(const Texture& tex, glm::vec2 duv_dx, glm::vec2 duv_dy);

// The mean of the texture over the footprint (above), linear RGBA. uv that is not finite reads uv = 0, as
// sample() does.
glm::vec4 sample_footprint(const Texture& tex, const Sampler& s, glm::vec2 uv, glm::vec2 duv_dx,
                           glm::vec2 duv_dy);

} // namespace rt
