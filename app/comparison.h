// The product's one path, data moving one way: Scene --plan--> EffectPlan --render--> raster and truth
// images --compare--> metrics and error maps. Reports (report_json.h, report_html.h) read its result.
#pragma once

#include "compare/metrics.h"
#include "core/effect_plan.h"
#include "core/scene.h"

#include <functional>
#include <string>

namespace rt {

struct Comparison {
    EffectPlan plan;
    RenderResult raster;  // the approximation
    RenderResult truth;   // the reference
    Metrics metrics;      // truth as reference, raster as test, over all pixels
    Image error;          // per-pixel |truth - raster|, RGB
    Image heatmap;        // error mapped through the colour map on the fixed scale [0, scale_max]
    float heatmap_max = 0.0f;
    std::string heatmap_map;
};

// Called before each stage with its name ("raster", "truth", "compare"), e.g. to show progress.
using StageCallback = std::function<void(const std::string& stage)>;

Comparison run_comparison(const Scene& scene, const StageCallback& on_stage = {});

} // namespace rt
