// Whole-image error statistics between a reference (ground truth) and a test image, counted as OpenImageIO's
// idiff counts them, over the R, G, B channels only (alpha is ignored). Definitions and formulas:
// docs/metrics.md.
#pragma once

#include "compare/size_mismatch.h"
#include "core/image.h"

#include <nlohmann/json.hpp>

#include <cstdint>

namespace rt {

// Errors are absolute differences |reference - test| of linear RGB values (same units as the images).
// The statistics are over the "counted" pixels: all pixels, or those whose mask value is > 0.5.
// Pixels with a NaN or Inf in any RGB channel of either image are counted in `nonfinite` and excluded from
// every sum, maximum and over-threshold count; the means divide by 3 * (pixels - nonfinite).
// With no finite pixel at all, mae = rmse = max = 0, psnr = +inf and max_x = max_y = max_channel = -1.
struct Metrics {
    double mae = 0.0;    // mean of |a - b| over the RGB channels of the finite counted pixels
    double rmse = 0.0;   // sqrt(mean of (a - b)^2) over the same values
    double psnr = 0.0;   // 20 log10(peak / rmse) in dB, as idiff; +inf when rmse == 0 (JSON null)
    double peak = 1.0;   // idiff's peak: max(1, largest |value| of either image's RGB over the finite counted pixels)
    double psnr_peak1 = 0.0;  // 20 log10(1 / rmse) in dB (peak 1.0, for display-range images); +inf when rmse == 0
    double max = 0.0;    // largest |a - b|
    int max_x = -1;      // pixel of `max`, x in [0, width), first in scan order on ties; -1 if none
    int max_y = -1;      // y in [0, height), y = 0 is the top row; -1 if none
    int max_channel = -1;  // 0 = R, 1 = G, 2 = B; -1 if none
    std::uint64_t pixels_over = 0;  // finite counted pixels with any RGB channel's |a - b| > threshold
    double percent_over = 0.0;      // 100 * pixels_over / pixels, in [0, 100]; 0 when pixels == 0
    std::uint64_t pixels = 0;       // counted pixels (all, or the masked ones), including non-finite ones
    std::uint64_t nonfinite = 0;    // counted pixels with NaN/Inf in any RGB channel of either image
    double threshold = 0.0;         // the absolute error threshold used for pixels_over
};

// Compares `test` against `reference`. `threshold` is an absolute error in linear RGB units (idiff's
// -fail; its test suite uses 0.004). `mask`, when given, holds one float per pixel (width * height,
// row-major, top row first, e.g. Aov::data of a 1-channel mask AOV); pixels with mask > 0.5 are counted.
// Throws SizeMismatch when the sizes differ.
Metrics compute_metrics(const Image& reference, const Image& test, float threshold,
                        const float* mask = nullptr);

// "R", "G", "B" for 0, 1, 2; "" otherwise.
const char* channel_name(int channel);

// JSON object with keys: mae, rmse, psnr, psnr_peak, psnr_peak1, max, max_at {x, y, channel}, percent_over, pixels_over, pixels,
// nonfinite, threshold. Non-finite numbers (psnr of identical images) and absent positions are null;
// channel is "R", "G" or "B".
nlohmann::json to_json(const Metrics& metrics);

} // namespace rt
