#include "app/comparison.h"

#include "compare/error_image.h"
#include "compare/heatmap.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"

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

Comparison run_comparison(const Scene& scene, const StageCallback& on_stage) {
    Comparison c;
    c.plan = plan_effects(scene);
    announce(on_stage, "raster");
    c.raster = render_raster(scene, c.plan);
    announce(on_stage, "truth");
    c.truth = render_truth(scene, c.plan);
    announce(on_stage, "compare");
    c.metrics = compute_metrics(c.truth.image, c.raster.image, scene.compare.threshold);
    c.mask_metrics = metrics_per_mask(c.truth.image, c.raster.image, scene.compare.threshold);
    c.error = error_image(c.truth.image, c.raster.image);
    c.heatmap_max = scene.compare.heatmap_max;
    c.heatmap_map = "inferno";
    c.heatmap = heatmap(c.error, c.heatmap_max, c.heatmap_map);
    return c;
}

} // namespace rt
