// 2D textures and their sampling, shared by both renderers (section 15.1).
//
// Texture space: uv in [0,1]^2 covers the image once; u runs left to right, v runs from the TOP row (v = 0)
// to the bottom row (v = 1), as glTF defines it. Texel (i, j) has its centre at
// uv = ((i + 0.5) / width, (j + 0.5) / height), j counted from the top row.
// Values: linear RGBA floats (8-bit images are decoded from sRGB on load, see image_io.h).
// Level of detail: lod = log2(footprint in texels of level 0); 0 is the full-resolution level.
#pragma once

#include "core/image.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <string>
#include <vector>

namespace rt {

enum class Filter { nearest, bilinear, trilinear };   // trilinear = bilinear in two mip levels, blended
enum class Wrap { repeat, clamp, mirror };            // GL's REPEAT, CLAMP_TO_EDGE, MIRRORED_REPEAT

struct Sampler {
    Filter filter = Filter::trilinear;
    Wrap wrap_u = Wrap::repeat;
    Wrap wrap_v = Wrap::repeat;
};

// One mip level: width * height linear RGBA texels, top row first.
struct MipLevel {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> texels;
};

// A texture with its full mip chain; levels[0] is the image itself, each next level is a 2x2 box filter of
// the previous (odd sizes round down, never below 1).
struct Texture {
    std::string name;
    std::vector<MipLevel> levels;
};

// Builds a texture and its mip chain from an image's RGBA (moved into level 0 when the image is an rvalue).
Texture make_texture(const std::string& name, Image image);

// A procedural checkerboard baked into an image of `resolution` x `resolution` texels with `checks` squares
// per side; baking it makes both renderers filter the very same texels.
Texture make_checkerboard(const std::string& name, int resolution, int checks, glm::vec4 color_a,
                          glm::vec4 color_b);

// A checkerboard texture's keys (docs/scene-format.md, "textures"), with the format's defaults; linear RGB.
struct CheckerboardParams {
    int resolution = 512;
    int checks = 8;
    glm::vec3 color_a{0.9f};
    glm::vec3 color_b{0.1f};
};

Texture make_checkerboard(const std::string& name, const CheckerboardParams& params);

// Maps an integer texel coordinate into [0, size) by the wrap mode.
int wrap_texel(int i, int size, Wrap wrap);

// Texel fetch at level `level` with wrapping.
glm::vec4 fetch(const Texture& tex, int level, int i, int j, const Sampler& s);

// Samples at uv with the sampler's filter and level of detail `lod` (ignored by nearest and bilinear, which
// read level 0 as GL does with a non-mipmapped minification filter).
glm::vec4 sample(const Texture& tex, const Sampler& s, glm::vec2 uv, float lod);

// Level of detail from the screen-space derivatives of uv (per pixel), as GL's scale factor rho:
// lod = log2(max(|duv/dx| , |duv/dy|) in level-0 texels). Returns 0 for a zero or NaN footprint and the
// largest float (sample() clamps it to the coarsest level) for an infinite one.
float texture_lod(const Texture& tex, glm::vec2 duv_dx, glm::vec2 duv_dy);

} // namespace rt
