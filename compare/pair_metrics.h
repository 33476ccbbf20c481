// Every metric of one reference/test pair, beside the idiff-compatible basics of metrics.h: SSIM, LDR-FLIP
// and the shift-tolerant error. The per-pixel maps are computed once; each mask then pools them over its pixels.
#pragma once

#include "compare/flip.h"
#include "compare/metrics.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rt {

// Which metrics beyond the basic ones (always computed) to compute.
struct MetricSet {
    bool ssim = true;
    bool flip = true;
    bool shift = true;
};

// "all" or a comma-separated list of "basic", "ssim", "flip", "shift" (basic is always included).
// Throws InputError naming the unknown entry.
MetricSet parse_metric_set(const std::string& list);

struct MetricOptions {
    float threshold = 1e-3f;         // absolute per-channel error for percent_over (linear units)
    float ppd = flip_default_ppd();  // FLIP's pixels per degree, > 0
    int shift_radius = 1;            // pixels, >= 0
    MetricSet which;
};

// Per-pixel maps, width * height each; empty when the metric was not asked for.
struct PairMaps {
    int width = 0;
    int height = 0;
    std::vector<float> ssim;   // SSIM in [-1, 1] of the display-encoded images
    std::vector<float> flip;   // LDR-FLIP in [0, 1] of the display-encoded images
    std::vector<float> shift;  // shift-tolerant error, linear units (shift_tolerant.h)
};

// `reference` and `test` as compared by compute_metrics (linear or as stored); `*_display` the same images
// display-encoded in [0, 1] (sRGB, clamped), on which SSIM and LDR-FLIP are defined. Throws SizeMismatch.
PairMaps compute_maps(const Image& reference, const Image& test, const Image& reference_display,
                      const Image& test_display, const MetricOptions& options);

// to_json(basic) plus, for the maps present, pooled over the pixels with mask > 0.5 (all without a mask):
// ssim (null when no pixel is counted); flip_mean, flip_weighted_median, flip_q1, flip_q3, flip_min, flip_max; shift_radius, shift_mean,
// shift_max, shift_percent_over.
nlohmann::json pair_metrics_json(const Metrics& basic, const PairMaps& maps, const MetricOptions& options,
                                 const float* mask = nullptr);

} // namespace rt
