// texture.h's sample() at the four points of a raster 2x2 quad (section 15.1), defined in texture.cpp beside the
// filters it shares.
#pragma once

#include "core/texture.h"

namespace rt {

// sample() at four uvs uv[0..3] with one lod (a quad's, whose uv derivatives its four pixels share): the coordinate
// arithmetic of the four lookups in 4-lane vectors and the mip level chosen once, each lane doing sample()'s float
// operations in the same order, so out[k] is sample(tex, s, uv[k], lod) to the bit. Where the CPU has AVX2 and
// max_lanes >= 8, a bilinear or trilinear lookup goes in 8 lanes (a trilinear blend's two levels in one pass of
// the index arithmetic, two texels a vector in the blends), the same bits; max_lanes 4 keeps the 4-lane road
// (the tests compare the two). Returns the lane count that did the lookup: 8, or 4 (no AVX2, max_lanes 4, a
// nearest filter, or a lookup that the 8-lane road leaves to the 4-lane one: a tap outside the texture under a
// mirror, or a repeat of a side that is not a power of two; a level of 2^27 texels or more; a texel coordinate
// past 2^30).
int sample_quad(const Texture& tex, const Sampler& s, const glm::vec2* uv, float lod, glm::vec4 (&out)[4],
                int max_lanes = 8);

// texture_lod() where sample_quad() reads the lod, else 0, which it reads the same (so sample_quad()'s bits for
// either): a trilinear filter over two or more levels, and a footprint over one texel (a smaller one's lod is at
// most 0, which selects level 0 alone). The raster's quads skip the log2 where the texture is magnified.
float quad_lod(const Texture& tex, const Sampler& s, glm::vec2 duv_dx, glm::vec2 duv_dy);

// sample() at four uvs, each with its own lod (the truth's hits, whose ray differentials differ from pixel to
// pixel): the coordinate arithmetic in 4-lane vectors, each lane in its own mip levels, so out[k] is
// sample(tex, s, uv[k], lod[k]) to the bit. max_lanes and the value returned as sample_quad()'s (at 8 lanes a
// trilinear lookup with a blend in some lane finds each lane's two levels' taps in one 8-lane pass).
int sample_four(const Texture& tex, const Sampler& s, const glm::vec2 (&uv)[4], const float (&lod)[4],
                glm::vec4 (&out)[4], int max_lanes = 8);

} // namespace rt
