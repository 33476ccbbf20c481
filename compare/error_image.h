// The per-pixel absolute error between a reference and a test image, the input of the heat map and the
// image an EXR viewer inspects channel by channel.
#pragma once

#include "compare/size_mismatch.h"
#include "core/image.h"

namespace rt {

// RGB = |reference - test| per channel (linear RGB units, >= 0), alpha = 1, no AOVs. Non-finite inputs
// give non-finite errors (NaN stays visible in the EXR; heatmap() shows it at the top of the scale).
// Throws SizeMismatch when the sizes differ.
Image error_image(const Image& reference, const Image& test);

} // namespace rt
