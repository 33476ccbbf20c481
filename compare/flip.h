// LDR-FLIP (Andersson et al., "FLIP: A Difference Evaluator for Alternating Images", HPG 2020), as NVIDIA's
// reference implementation computes it: a colour pipeline (spatial contrast-sensitivity filters in YCxCz,
// Hunt-adjusted CIELab, HyAB distance) and a feature pipeline (edges and points of the achromatic channel),
// combined per pixel as colour^(1 - feature). Values are in [0, 1]; 0 is no perceived difference.
#pragma once

#include "compare/size_mismatch.h"
#include "core/image.h"

#include <vector>

namespace rt {

// Pixels per degree of visual angle for an observer `distance_m` metres from a monitor `monitor_width_m`
// metres wide showing `resolution_x` pixels across. FLIP's default (0.7 m, 3840 px, 0.7 m) is 67.02 ppd.
float flip_ppd(float distance_m, float resolution_x, float monitor_width_m);

inline float flip_default_ppd() { return flip_ppd(0.7f, 3840.0f, 0.7f); }

// The largest pixels per degree accepted: FLIP's filters grow linearly with ppd (about 0.14 ppd pixels of
// radius), so 1000 ppd (a 3840-pixel, 0.7 m monitor seen from 10 m) already needs 270-tap kernels.
inline constexpr float max_flip_ppd = 1000.0f;

// The per-pixel LDR-FLIP error, width * height values in [0, 1], row-major, top row first.
// Inputs: display-encoded (sRGB) R, G, B in [0, 1] (see display_encoded()); alpha is ignored.
// `ppd` > 0. Borders are clamped to the edge, as FLIP does. Throws SizeMismatch when the sizes differ.
std::vector<float> flip_error_map(const Image& reference, const Image& test, float ppd);

// The same on linear R, G, B in [0, 1] (no sRGB decode), as HDR-FLIP feeds each tone-mapped exposure.
std::vector<float> flip_error_map_linear(const Image& reference, const Image& test, float ppd);

// FLIP's pooled statistics of an error map, over the pixels whose mask value is > 0.5 (all without a mask).
// The weighted percentiles are FLIP's: values sorted ascending, each weighted by itself; the p-th is the first
// value at which the running sum exceeds p * total. All 0 when no pixel is counted.
struct FlipStats {
    double mean = 0.0;
    double weighted_median = 0.0;
    double q1 = 0.0;   // weighted 25th percentile
    double q3 = 0.0;   // weighted 75th percentile
    double min = 0.0;
    double max = 0.0;
    std::size_t pixels = 0;
};

FlipStats flip_stats(const std::vector<float>& error, const float* mask = nullptr);

// The error map through FLIP's magma map: index round(255 e) of the 256-entry table. Linear RGB (the
// sRGB table decoded), alpha 1, so that rt's PNG writer stores the table's published sRGB values.
Image flip_magma(const std::vector<float>& error, int width, int height);

// The clamped, sRGB-encoded image LDR-FLIP and SSIM are defined on: per channel linear_to_srgb(clamp(v, 0, 1));
// NaN becomes 0 (non-finite pixels are counted and reported by compute_metrics, never hidden by this).
Image display_encoded(const Image& linear);

// An image whose values are display-encoded already (an 8-bit sRGB file as stored): clamped to [0, 1], NaN -> 0.
Image display_encoded_as_stored(const Image& encoded);

} // namespace rt
