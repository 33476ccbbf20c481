#include "app/report_json.h"

#include "app/build_info.h"
#include "app/mirror_reach.h"
#include "app/report_products.h"
#include "app/mixed_render.h"
#include "app/reference.h"
#include "app/timing_json.h"
#include "core/enum_names.h"
#include "compare/heatmap.h"

namespace rt {

nlohmann::json timing_json(const RenderResult& r) {
    nlohmann::json passes = nlohmann::json::object();
    for (const PassTime& p : r.passes) passes[p.name] = p.ms;
    return {{"total", r.total_ms}, {"passes", passes}};
}

nlohmann::json renderer_json(const RenderResult& r, const RenderTiming& t) {
    nlohmann::json j = {{"time_ms", timing_json(r)}, {"counters", r.counters}};
    if (t.repeat > 0) j["time_stats"] = render_timing_json(t);
    return j;
}

nlohmann::json reproducibility_json(int threads) {
    return {{"version", build_info::version},
            {"commit", build_info::commit},
            {"build_type", build_info::build_type},
            {"threads", threads}};
}

nlohmann::json metrics_json(const Comparison& c) {
    nlohmann::json m = comparison_metrics_json(c);
    m["reference"] = "truth";
    m["encoding"] = metric_encodings(c.metric_options.which);
    m["flip_ppd"] = c.metric_options.ppd;
    return m;
}

nlohmann::json report_json(const Scene& scene, const Comparison& c, const RunInfo& info) {
    nlohmann::json tool = reproducibility_json(info.threads);
    tool["overrides"] = info.overrides;
    nlohmann::json report = {
        {"schema_version", report_schema_version},
        {"scene", scene.name},
        {"scene_file", scene.source_path},
        {"width", scene.camera.width},
        {"height", scene.camera.height},
        {"triangles", triangle_count(scene)},
        {"effects", c.plan.names()},
        {"renderers", {{"raster", renderer_json(c.raster, c.raster_timing)}, {"truth", renderer_json(c.truth, c.truth_timing)}}},
        {"evaluators", {{"raster", evaluators_json(c.plan, scene.raster_evaluators)},
                        {"truth", evaluators_json(c.plan, truth_default_evaluators())}}},
        {"reference", reference_json(scene)},
        {"metrics", metrics_json(c)},
        {"heatmap", {{"map", c.heatmap_map},
                     {"scale", heatmap_scale_name(c.heatmap_scale)},
                     {"min", c.heatmap_scale == HeatmapScale::log ? double(heatmap_log_min) : 0.0},
                     {"max", c.heatmap_scale == HeatmapScale::log ? double(heatmap_log_max) : double(c.heatmap_max)},
                     {"quantity", "max over R,G,B of |truth - raster|, linear"}}},
        {"reproducibility", tool},
        {"parameters", scene.resolved},
    };
    report["error_histogram"] = error_histogram_json(c);
    nlohmann::json reaches = mirror_reach_json(scene, c);
    if (!reaches.empty()) report["mirror_reaches"] = reaches;
    return report;
}

} // namespace rt
