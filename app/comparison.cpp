#include "app/comparison.h"

#include "compare/error_image.h"
#include "compare/heatmap.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"

#include <utility>

namespace rt {

namespace {

void announce(const StageCallback& on_stage, const char* stage) {
    if (on_stage) on_stage(stage);
}

} // namespace

const std::vector<std::string>& mask_names() {
    static const std::vector<std::string> names = {"shadow",         "shadow_boundary",    "mirror",
                                                   "projector_lit",  "projector_occluded", "normal_mapped",
                                                   "silhouette"};
    return names;
}

std::map<std::string, Metrics> metrics_per_mask(const Image& truth, const Image& raster, float threshold) {
    std::map<std::string, Metrics> out;
    for (const std::string& name : mask_names()) {
        auto it = truth.aovs.find(name);
        if (it == truth.aovs.end() || it->second.channels != 1) continue;
        out[name] = compute_metrics(truth, raster, threshold, it->second.data.data());
    }
    return out;
}

Comparison compare_renders(const Scene& scene, const EffectPlan& plan, RenderResult raster, RenderResult truth) {
    Comparison c;
    c.plan = plan;
    c.raster = std::move(raster);
    c.truth = std::move(truth);
    c.metrics = compute_metrics(c.truth.image, c.raster.image, scene.compare.threshold);
    c.mask_metrics = metrics_per_mask(c.truth.image, c.raster.image, scene.compare.threshold);
    c.error = error_image(c.truth.image, c.raster.image);
    c.heatmap_max = scene.compare.heatmap_max;
    c.heatmap_map = "inferno";
    c.heatmap = heatmap(c.error, c.heatmap_max, c.heatmap_map);
    return c;
}

Comparison run_comparison(const Scene& scene, const StageCallback& on_stage) {
    EffectPlan plan = plan_effects(scene);
    announce(on_stage, "raster");
    RenderResult raster = render_raster(scene, plan);
    announce(on_stage, "truth");
    RenderResult truth = render_truth(scene, plan);
    announce(on_stage, "compare");
    return compare_renders(scene, plan, std::move(raster), std::move(truth));
}

} // namespace rt
