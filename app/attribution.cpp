#include "app/attribution.h"

#include "app/decomposed_error.h"
#include "app/mixed_render.h"
#include "core/effects.h"

#include <fmt/format.h>

#include <cmath>
#include <utility>

namespace rt {

namespace {

using nlohmann::json;

TimedRender timed(const StageCallback& on_stage, const std::string& stage, int repeat,
                  const std::function<RenderResult()>& render) {
    if (on_stage) on_stage(stage);
    if (repeat == 0) return {render(), {}};
    return repeat_render(render, repeat);
}

json median_ms(const RenderTiming& t) {
    return t.total.samples.empty() ? json(nullptr) : json(t.total.median);
}

} // namespace

Attribution run_attribution(const Scene& scene, const Comparison& total, int repeat, const StageCallback& on_stage) {
    Attribution a;
    for (const EffectInfo& e : effect_table) {
        if (!in_plan(total.plan, e.effect)) continue;
        if (!e.mixable) {
            a.not_attributed.emplace_back(e.name);
            continue;
        }
        EvaluatorChoice only_approx = truth_default_evaluators();
        only_approx[e.effect] = Evaluator::approx;
        EvaluatorChoice only_exact = raster_default_evaluators();
        only_exact[e.effect] = Evaluator::exact;
        std::string name(e.name);
        TimedRender alone = timed(on_stage, "attribution " + name + " alone", repeat,
                                  [&] { return render_truth_with(scene, total.plan, only_approx); });
        TimedRender exact = timed(on_stage, "attribution " + name + " exact", repeat,
                                  [&] { return render_raster_with(scene, total.plan, only_exact); });
        AttributionVariant v;
        v.effect = name;
        v.alone = compare_renders(scene, total.plan, std::move(alone.result), total.truth, total.metric_options);
        v.with_exact = compare_renders(scene, total.plan, std::move(exact.result), total.truth, total.metric_options);
        v.alone_timing = std::move(alone.timing);
        v.exact_timing = std::move(exact.timing);
        a.variants.push_back(std::move(v));
    }
    return a;
}

json attribution_json(const Comparison& total, const Attribution& a) {
    json out = json::object();
    json total_metrics = comparison_metrics_json(total);
    json total_parts = decomposed_all_and_masks(total_metrics);
    json remainder = total_parts;
    for (const AttributionVariant& v : a.variants) {
        json alone = comparison_metrics_json(v.alone), exact = comparison_metrics_json(v.with_exact);
        json alone_parts = decomposed_all_and_masks(alone);
        remainder = difference_all_and_masks(remainder, alone_parts);
        out[v.effect] = {
            {"alone", alone},
            {"alone_decomposed", alone_parts},
            {"with_exact", exact},
            {"removed_by_exact", difference_all_and_masks(total_parts, decomposed_all_and_masks(exact))},
            {"time_ms", {{"alone", median_ms(v.alone_timing)}, {"with_exact", median_ms(v.exact_timing)}}},
            {"counters", {{"alone", v.alone.raster.counters}, {"with_exact", v.with_exact.raster.counters}}},
        };
    }
    out["total"] = total_parts;
    out["remainder"] = remainder;
    out["decomposed_metrics"] = decomposed_metrics();
    out["not_attributed"] = a.not_attributed;
    return out;
}

std::string attribution_lines(const json& a, const std::string& indent) {
    std::string out;
    if (!a.is_object()) return out;
    for (const EffectInfo& info : effect_table) {
        const std::string name(info.name);
        if (!a.contains(name)) continue;
        const json& e = a[name];
        out += fmt::format("{}attribution {}: rmse alone {:.6g}, removed by exact {:.6g}\n", indent, name,
                           e["alone"]["all"]["rmse"].get<double>(), e["removed_by_exact"]["all"]["rmse"].get<double>());
    }
    if (a.contains("not_attributed") && !a["not_attributed"].empty())
        out += fmt::format("{}attribution: no variants yet for {}\n", indent,
                           fmt::join(a["not_attributed"].get<std::vector<std::string>>(), ", "));
    return out;
}

json attribution_summary_json(const Comparison& total, const Attribution& a) {
    json full = attribution_json(total, a);
    json out = json::object();
    for (const AttributionVariant& v : a.variants) {
        const json& e = full[v.effect];
        out[v.effect] = {{"alone", e["alone_decomposed"]}, {"removed_by_exact", e["removed_by_exact"]},
                         {"time_ms", e["time_ms"]}};
    }
    out["remainder"] = full["remainder"];
    return out;
}

} // namespace rt
