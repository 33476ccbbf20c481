// SSIM (Wang, Bovik, Sheikh, Simoncelli, "Image quality assessment: from error visibility to structural
// similarity", IEEE TIP 2004) with the paper's settings, computed as scikit-image's structural_similarity(
// gaussian_weights=True, sigma=1.5, use_sample_covariance=False, data_range=1) does: 11 x 11 Gaussian window
// (sigma 1.5, truncated at 3.5 sigma), K1 = 0.01, K2 = 0.03, borders mirrored (scipy's "reflect").
#pragma once

#include "compare/size_mismatch.h"
#include "core/image.h"

#include <vector>

namespace rt {

inline constexpr int ssim_border = 5;  // pixels of each border left out of the mean, (11 - 1) / 2, as scikit-image

// The border left out along a side of `size` pixels: ssim_border when at least one window width (11) remains
// to crop from, else 0, so that an image under 11 px is averaged over all its pixels (reflected borders).
constexpr int ssim_crop(int size) { return size >= 2 * ssim_border + 1 ? ssim_border : 0; }

// The per-pixel SSIM, width * height values in [-1, 1] (1: identical), the mean over R, G, B of each channel's
// SSIM. Inputs: display-encoded (sRGB) values in [0, 1] (display_encoded() in flip.h). Throws SizeMismatch.
std::vector<float> ssim_map(const Image& reference, const Image& test);

// Mean of the map over the pixels at least ssim_crop(side) from every edge (scikit-image's mean SSIM for
// images of 11 px and more) and, with a mask, whose mask value is > 0.5. For colour this equals the mean of the
// per-channel mean SSIMs. Returns NaN (never 1) when no pixel is counted.
double ssim_mean(const std::vector<float>& map, int width, int height, const float* mask = nullptr);

// The map as a grey image for the report: linear grey = clamp(1 - ssim, 0, 1) (black = identical).
Image ssim_image(const std::vector<float>& map, int width, int height);

} // namespace rt
