#include "app/reference.h"

#include "app/decomposed_error.h"
#include "app/report_json.h"
#include "compare/pair_metrics.h"
#include "core/enum_names.h"
#include "core/pixel_filter.h"
#include "raytrace/supersampled.h"

#include <fmt/format.h>

#include <utility>

namespace rt {

using nlohmann::json;

void apply_reference_option(Scene& scene, const std::string& reference) {
    int& spp = scene.truth.samples_per_pixel;
    if (reference == "supersampled" && spp == 1) spp = default_reference_spp;
    if (reference == "pixel_centre") spp = 1;
    if (scene.resolved.contains("truth")) scene.resolved["truth"]["samples_per_pixel"] = spp;
}

bool wants_supersampled(const Scene& scene) { return scene.truth.samples_per_pixel > 1; }

ReferenceRun run_reference(const Scene& scene, const Comparison& technique, int repeat, const StageCallback& on_stage) {
    auto render = [&] { return render_supersampled(scene, technique.plan); };
    if (on_stage) on_stage("reference");
    TimedRender r = repeat > 0 ? repeat_render(render, repeat) : TimedRender{render(), {}};
    r.result.image.aovs = technique.truth.image.aovs;  // the masks are the centre truth's
    ReferenceRun out;
    out.total = compare_renders(scene, technique.plan, technique.raster, std::move(r.result), technique.metric_options);
    out.timing = std::move(r.timing);
    return out;
}

json reference_json(const Scene& scene) {
    json j = {{"kind", wants_supersampled(scene) ? "supersampled" : "pixel_centre"},
              {"samples_per_pixel", scene.truth.samples_per_pixel},
              {"texture_filter", name_of(truth_texture_filter_names, scene.truth.texture_filter)}};
    if (!wants_supersampled(scene)) return j;
    j["pixel_filter"] = name_of(pixel_filter_names, scene.truth.pixel_filter);
    j["pixel_filter_radius"] = filter_radius(scene.truth);
    j["seed"] = scene.truth.seed;
    return j;
}

void add_reference_json(const Comparison& technique, const ReferenceRun& reference, json& report) {
    report["renderers"]["reference"] = renderer_json(reference.total.truth, reference.timing);
    json total = comparison_metrics_json(reference.total);
    report["total_error"] = total;
    report["total_error"]["reference"] = "supersampled";
    report["total_error"]["encoding"] = metric_encodings(reference.total.metric_options.which);
    report["aliasing"] = difference_all_and_masks(decomposed_all_and_masks(total),
                                                  decomposed_all_and_masks(comparison_metrics_json(technique)));
}

std::string reference_lines(const json& report) {
    if (!report.contains("total_error")) return {};
    const json& ref = report["reference"];
    const json& total = report["total_error"]["all"];
    const json& aliasing = report["aliasing"]["all"];
    std::string out = fmt::format("total error (against the {}-sample {} reference): rmse {:.6g}",
                                  ref["samples_per_pixel"].get<int>(), ref["pixel_filter"].get<std::string>(),
                                  total["rmse"].get<double>());
    if (total.contains("flip_mean")) out += fmt::format("  flip mean {:.4f}", total["flip_mean"].get<double>());
    out += fmt::format("\naliasing (total - technique error): rmse {:+.6g}", aliasing["rmse"].get<double>());
    if (aliasing["flip_mean"].is_number()) out += fmt::format("  flip mean {:+.4f}", aliasing["flip_mean"].get<double>());
    return out + "\n";
}

} // namespace rt
