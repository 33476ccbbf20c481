// Every metric of one reference/test pair, beside the idiff-compatible basics of metrics.h: SSIM, LDR-FLIP,
// the shift-tolerant error and, when asked for, the HDR-aware ones (relative MSE, log RMSE, SSIM on a
// tone-mapped image, HDR-FLIP). The per-pixel maps are computed once; each mask then pools them over its pixels.
#pragma once

#include "compare/flip.h"
#include "compare/hdr_flip.h"
#include "compare/metrics.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rt {

// Which metrics beyond the basic ones (always computed) to compute. The default is "default": ssim, flip and
// shift; the HDR-aware families cost more (hdrflip runs LDR-FLIP once per exposure) and are asked for by name.
struct MetricSet {
    bool ssim = true;
    bool flip = true;
    bool shift = true;
    bool hdr = false;      // relmse, log_rmse, ssim_tonemapped
    bool hdrflip = false;  // hdrflip_mean, hdrflip_max and the exposure range
};

// "default" (or empty), "all" (every family) or a comma-separated list of "basic", "ssim", "flip", "shift",
// "hdr", "hdrflip", "default", "all" (basic is always included). Throws InputError naming the unknown entry.
MetricSet parse_metric_set(const std::string& list);

// What each computed family is measured on, for report.json's metrics.encoding: {"basic": ..., "ssim_flip":
// ...} and, when computed, "hdr" and "hdrflip".
nlohmann::json metric_encodings(const MetricSet& which);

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
    std::vector<double> relative_se;      // per-pixel sum over RGB of the relative squared error (relative_error.h)
    std::vector<double> log_se;           // per-pixel sum over RGB of the squared log difference
    std::vector<float> ssim_tonemapped;   // SSIM in [-1, 1] of the Reinhard tone-mapped images (tone_map.h)
    std::vector<float> hdrflip;           // HDR-FLIP in [0, 1] of the linear images (hdr_flip.h)
    ExposureRange hdrflip_range;          // the exposures hdrflip was taken over (from the reference)
};

// `reference` and `test` as compared by compute_metrics (linear or as stored; the HDR-aware maps take them as
// linear); `*_display` the same images display-encoded in [0, 1] (sRGB, clamped), on which SSIM and LDR-FLIP
// are defined. Throws SizeMismatch.
PairMaps compute_maps(const Image& reference, const Image& test, const Image& reference_display,
                      const Image& test_display, const MetricOptions& options);

// to_json(basic) plus, for the maps present, pooled over the pixels with mask > 0.5 (all without a mask):
// ssim (null when no pixel is counted); flip_mean, flip_weighted_median, flip_q1, flip_q3, flip_min, flip_max; shift_radius, shift_mean,
// shift_max, shift_percent_over; relmse, log_rmse, ssim_tonemapped (null as ssim); hdrflip_mean, hdrflip_max,
// hdrflip_start_exposure, hdrflip_stop_exposure, hdrflip_exposures (the range is the whole reference's).
nlohmann::json pair_metrics_json(const Metrics& basic, const PairMaps& maps, const MetricOptions& options,
                                 const float* mask = nullptr);

} // namespace rt
