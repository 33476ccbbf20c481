#include "app/comparison.h"

#include "app/mixed_render.h"

#include "compare/error_image.h"
#include "core/effects.h"
#include "compare/flip.h"
#include "compare/heatmap.h"
#include "compare/ssim.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"

#include <fmt/format.h>

#include <utility>

namespace rt {

namespace {

void announce(const StageCallback& on_stage, const char* stage) {
    if (on_stage) on_stage(stage);
}

// `render` warmed up and repeated, each run announced as "<stage> <run>/<runs>"; with repeat 0, run once.
TimedRender timed_stage(const StageCallback& on_stage, const char* stage, int repeat,
                        const std::function<RenderResult()>& render) {
    if (repeat == 0) {
        announce(on_stage, stage);
        return {render(), {}};
    }
    return repeat_render(render, repeat, [&](int run, int runs) {
        if (on_stage) on_stage(fmt::format("{} {}/{}", stage, run + 1, runs));
    });
}

// SSIM, FLIP and shift-tolerant maps and their images (truth as reference).
void add_maps(Comparison& c) {
    const Image& truth = c.truth.image;
    const Image& raster = c.raster.image;
    c.maps = compute_maps(truth, raster, display_encoded(truth), display_encoded(raster), c.metric_options);
    if (!c.maps.ssim.empty()) c.ssim_image = ssim_image(c.maps.ssim, truth.width, truth.height);
    if (!c.maps.flip.empty()) c.flip_image = flip_magma(c.maps.flip, truth.width, truth.height);
}

} // namespace

const std::vector<std::string>& mask_names() {
    static const std::vector<std::string> names(all_mask_names().begin(), all_mask_names().end());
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

nlohmann::json comparison_metrics_json(const Comparison& c) {
    nlohmann::json masks = nlohmann::json::object();
    for (const auto& [name, m] : c.mask_metrics)
        masks[name] = pair_metrics_json(m, c.maps, c.metric_options, c.truth.image.aovs.at(name).data.data());
    return {{"all", pair_metrics_json(c.metrics, c.maps, c.metric_options)}, {"masks", masks}};
}

Comparison compare_renders(const Scene& scene, const EffectPlan& plan, RenderResult raster, RenderResult truth,
                           MetricOptions options) {
    Comparison c;
    c.plan = plan;
    c.raster = std::move(raster);
    c.truth = std::move(truth);
    c.metrics = compute_metrics(c.truth.image, c.raster.image, scene.compare.threshold);
    c.mask_metrics = metrics_per_mask(c.truth.image, c.raster.image, scene.compare.threshold);
    c.error = error_image(c.truth.image, c.raster.image);
    c.heatmap_max = scene.compare.heatmap_max;
    c.heatmap_map = "inferno";
    c.heatmap_scale = scene.compare.heatmap_scale;
    c.heatmap = heatmap(c.error, c.heatmap_max, c.heatmap_map, c.heatmap_scale);
    options.threshold = scene.compare.threshold;
    c.metric_options = options;
    add_maps(c);
    return c;
}

Comparison run_comparison(const Scene& scene, const StageCallback& on_stage, MetricOptions options, int repeat) {
    EffectPlan plan = plan_effects(scene);
    TimedRender raster =
        timed_stage(on_stage, "raster", repeat, [&] { return render_raster_with(scene, plan, scene.raster_evaluators); });
    TimedRender truth = timed_stage(on_stage, "truth", repeat, [&] { return render_truth(scene, plan); });
    announce(on_stage, "compare");
    Comparison c = compare_renders(scene, plan, std::move(raster.result), std::move(truth.result), std::move(options));
    c.raster_timing = std::move(raster.timing);
    c.truth_timing = std::move(truth.timing);
    return c;
}

} // namespace rt
