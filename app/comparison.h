// The product's one path, data moving one way: Scene --plan--> EffectPlan --render--> raster and truth
// images --compare--> metrics and error maps. Reports (report_json.h, report_html.h) read its result.
#pragma once

#include "compare/metrics.h"
#include "compare/pair_metrics.h"
#include "core/effect_plan.h"
#include "core/scene.h"
#include "core/timing.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace rt {

struct Comparison {
    EffectPlan plan;
    RenderResult raster;  // the approximation (times: medians of the timed runs, core/timing.h repeat_render)
    RenderResult truth;   // the reference (likewise)
    RenderTiming raster_timing;  // every run's times; repeat 0 when the renders were not repeated here
    RenderTiming truth_timing;
    Metrics metrics;      // truth as reference, raster as test, over all pixels
    std::map<std::string, Metrics> mask_metrics;  // the same over each per-effect mask the truth wrote
    Image error;          // per-pixel |truth - raster|, RGB
    Image heatmap;        // error mapped through the colour map on the fixed scale [0, scale_max]
    float heatmap_max = 0.0f;
    std::string heatmap_map;
    HeatmapScale heatmap_scale = HeatmapScale::linear;  // scene.compare.heatmap_scale
    MetricOptions metric_options;  // what was computed (threshold = scene.compare.threshold)
    PairMaps maps;                 // per-pixel SSIM, FLIP and shift-tolerant error, truth as reference
    Image ssim_image;              // 1 - SSIM as grey (ssim.h), empty when SSIM was not computed
    Image flip_image;              // FLIP through magma (flip.h), empty when FLIP was not computed
};

// The per-effect masks (DESIGN.md) the truth may write as 1-channel AOVs, value 1 inside the mask: each one
// present gets its own metrics in the report (metrics.masks.<name>).
const std::vector<std::string>& mask_names();

// Metrics over every mask AOV of `truth` whose name is in mask_names().
std::map<std::string, Metrics> metrics_per_mask(const Image& truth, const Image& raster, float threshold);

// Called before each stage with its name ("raster 1/4" ... "raster 4/4", "truth 1/4" ..., "compare": each
// renderer's warm-up and timed runs), e.g. to show progress.
using StageCallback = std::function<void(const std::string& stage)>;

// With repeat >= 1 each renderer runs once to warm up and then `repeat` timed times (core/timing.h
// repeat_render); the images are the warm-up run's (renders are deterministic). With repeat 0 (for callers that
// want only the images) each runs once and raster_timing / truth_timing stay empty. `options.threshold` is
// replaced by scene.compare.threshold; the rest (metrics, ppd, shift radius) is used as given.
Comparison run_comparison(const Scene& scene, const StageCallback& on_stage = {}, MetricOptions options = {},
                          int repeat = 0);

// {"all": pair metrics, "masks": {name: pair metrics over the mask}} (pair_metrics_json), every mask of
// metrics_per_mask. SSIM and FLIP are computed on the clamped, sRGB-encoded images.
nlohmann::json comparison_metrics_json(const Comparison& c);

// The compare stage alone, on images already rendered (a sweep renders the truth once and reuses it): the plan,
// metrics overall and per mask, SSIM/FLIP maps per `options`, error image and heat map of `scene.compare`.
Comparison compare_renders(const Scene& scene, const EffectPlan& plan, RenderResult raster, RenderResult truth,
                           MetricOptions options = {});

} // namespace rt
