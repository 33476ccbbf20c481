// Which technique causes which error (attribution; DESIGN.md "mixing evaluators isolates one technique's
// share"). For every effect E of the plan that can be switched (mixable in core/effects.h), two variants are
// rendered with app/mixed_render.h and compared with the run's truth, over the whole image and every mask:
//   alone            the truth with only E approximated: the error E causes by itself;
//   removed_by_exact the raster with only E exact, subtracted from the run's total: the error that making E
//                    exact would remove (its own share plus its interactions with the other effects).
// The remainder is total - sum over E of alone: what the interactions and the effects without variants cause.
// Differences are taken of the error metrics that add up (decomposed_metrics below: 0 = no error); the full
// metrics of each variant are kept too.
#pragma once

#include "app/comparison.h"
#include "app/decomposed_error.h"
#include "core/scene.h"
#include "core/timing.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rt {

struct AttributionVariant {
    std::string effect;       // the effect's name in the table, "shadow"
    Comparison alone;         // truth with only this effect approximated, against the run's truth
    Comparison with_exact;    // raster with only this effect exact, against the run's truth
    RenderTiming alone_timing, exact_timing;  // their renders' times (repeat_render), empty with repeat 0
};

struct Attribution {
    std::vector<AttributionVariant> variants;  // one per mixable effect of the plan, in table order
    std::vector<std::string> not_attributed;   // effects of the plan that have no variants yet
};

// Renders the variants of every mixable effect of `total.plan` (each warmed up and timed `repeat` times, as the
// run's renders are) and compares them with total.truth using total.metric_options.
Attribution run_attribution(const Scene& scene, const Comparison& total, int repeat,
                            const StageCallback& on_stage = {});

// report.json's "attribution": per effect <name> {alone, with_exact: {all, masks}: every metric; removed_by_exact:
// {all, masks}: total - with_exact, decomposed metrics; time_ms: {alone, with_exact}: medians}, "remainder"
// {all, masks} = total - sum of alone, "decomposed_metrics", "not_attributed".
nlohmann::json attribution_json(const Comparison& total, const Attribution& a);

// The same in the decomposed metrics only, for a sweep's row: per effect {alone, removed_by_exact: {all,
// masks}, time_ms}, and remainder {all, masks}. A sweep's CSV gets one column per leaf.
nlohmann::json attribution_summary_json(const Comparison& total, const Attribution& a);

// What `run --attribute` and `check --attribute` print of an attribution (report.json's or its summary): a line
// per effect, in the effect table's order, with its RMSE alone and removed by exact, each after `indent`; then the
// effects without variants, when the object names any.
std::string attribution_lines(const nlohmann::json& a, const std::string& indent);

} // namespace rt
