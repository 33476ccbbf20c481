// Thresholds beyond one comparison's metrics, for `check` (docs/ci.md): how far a case moved from its stored
// golden baseline (app/baseline.h), and how long its passes took. Keys, in a suite's "fail" / "warn" objects or
// in check's --fail / --warn (KEY=VALUE or KEY<=VALUE; a ratio is written "1.3x", a string in JSON):
//   baseline.IMAGE.METRIC=V     IMAGE is the approximation ("raster", or "gl" with --renderer gl) or "truth":
//                               METRIC (a basic metric of compare/metrics.h, e.g. rmse, max) between this run's
//                               image and the baseline's; V absolute, e.g. baseline.truth.rmse=1e-6
//   baseline.metrics.KEY<=Rx    KEY a threshold key (rmse, masks.shadow.rmse, ssim): this run's value at most R
//                               times the baseline's (at least 1/R times for ssim and psnr, where higher is better)
//   time.RENDERER.PASS<=Rx      RENDERER a key of report.json's "renderers", PASS "total" or one of its passes:
//                               exceeded only when this run's first quartile of the timed runs lies above R times
//                               the baseline's third quartile, so noise inside both spreads never fails a build
//   time.RENDERER.PASS=MS       the pass's median at most MS milliseconds (no baseline needed)
//   attribution.EFFECT.alone.M=V, attribution.EFFECT.removed_by_exact.M=V, attribution.remainder.M=V
//                               with check --attribute (app/attribution.h): M ("rmse" or "masks.NAME.rmse") of
//                               the error EFFECT (one with variants, core/effects.h) causes alone, of what making
//                               it exact removes, or of the remainder, at most V (at least V for ssim and psnr);
//                               alone has every threshold metric, the other two the decomposed ones (mse, ...)
//   total_error.M=V             with a supersampled reference (app/reference.h): M ("rmse", "masks.NAME.rmse",
//                               any threshold metric) of the raster against the anti-aliased reference, at most V
//                               (at least V for ssim and psnr)
// `run` takes the gates that need no baseline (time.*=MS, attribution.*, total_error.*); `check` takes them all.
#pragma once

#include "compare/thresholds.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rt {

enum class GateKind { baseline_image, baseline_metric, time_ratio, time_limit, attribution, total_error };

struct Gate {
    std::string key;    // as written, e.g. "time.raster.total"
    GateKind kind = GateKind::time_limit;
    std::string first;  // the image (baseline_image), renderer (time_*) or effect or "remainder" (attribution); ""
                        // for baseline_metric and total_error
    std::string rest;   // the metric, the threshold key (baseline_metric), the pass ("total" or a pass name) or
                        // the part and metric ("alone.rmse", "removed_by_exact.masks.shadow.mse"; the remainder's:
                        // "mse"), or the metric path of total_error ("rmse", "masks.shadow.rmse")
    double limit = 0.0;  // absolute (units of the metric, or ms), or the ratio R of "Rx"
    Severity severity = Severity::fail;
};

// Whether `key` is a gate's ("baseline.", "time.", "attribution." or "total_error." first) rather than a metric
// threshold's.
bool is_gate_key(const std::string& key);

// Parses KEY and VALUE (a number, or "Rx"). Throws InputError (key path `option`) for an unknown shape, a
// ratio where an absolute value is needed or the other way round, or a value that is not a finite number >= 0.
Gate parse_gate(const std::string& key, const std::string& value, Severity severity, const std::string& option);

// "KEY=VALUE" or "KEY<=VALUE" split into its two halves; throws InputError (key path `option`) without '='.
std::pair<std::string, std::string> split_threshold_text(const std::string& text, const std::string& option);

// Whether the gate compares with a baseline (baseline_image, baseline_metric, time_ratio).
bool needs_baseline(const Gate& gate);

// --fail / --warn texts (KEY=VALUE) split: the gates among them parsed, the metric thresholds left as text.
struct GatesAndThresholds {
    std::vector<Gate> gates;
    std::vector<std::string> fail, warn;  // the texts whose keys are no gate's, for the threshold parser
};

// Throws InputError (key path "--fail" or "--warn") for a malformed gate.
GatesAndThresholds split_gates(const std::vector<std::string>& fail, const std::vector<std::string>& warn);

// What a run will have for its gates to read.
struct GateSources {
    bool baseline = false;      // a golden baseline (check --baseline)
    bool attribution = false;   // --attribute
    bool supersampled = true;   // a supersampled reference (false: known to have none)
};

// Throws InputError (file `path`, key path = the gate's key) for the first gate that reads what `have` lacks,
// naming the option that provides it: exit 4 before anything is rendered.
void require_gate_sources(const std::vector<Gate>& gates, const GateSources& have, const std::string& path);

// What a case's gates are evaluated on.
struct GateInputs {
    const nlohmann::json* report = nullptr;           // this run's report.json
    const nlohmann::json* baseline_report = nullptr;  // the baseline's, or nullptr without a baseline
    const nlohmann::json* image_metrics = nullptr;    // {IMAGE: to_json(Metrics)} of this run against the baseline
};

struct GateResult {
    Gate gate;
    double value = 0.0;  // the metric, the ratio to the baseline, or the median in ms
    bool held = true;
    std::string detail;  // how it was decided, e.g. "q1 12.1 ms vs 1.3 x baseline q3 9.2 ms"
};

// Throws InputError (key path = the gate's key) when what it names is not in the inputs: no baseline, no
// attribution, an unknown renderer, pass, image, effect or metric (naming the valid ones).
GateResult evaluate_gate(const Gate& gate, const GateInputs& inputs);

// One console line: "ok time.raster.total fail 1.3x: 1.02x (q1 ... )".
std::string gate_line(const GateResult& result);

// {"key", "kind": "fail"|"warn", "limit", "ratio", "value", "held", "detail"}.
nlohmann::json to_json(const GateResult& result);

// The gate_line of every result.
std::string gate_lines(const std::vector<GateResult>& results);

// 0, or 1 when a warn gate was exceeded, 2 when a fail gate was.
int gates_exit_code(const std::vector<GateResult>& results);

// report.json's "check": the thresholds' verdict (to_json(Verdict)) with the gates' results under "gates", and
// "exit_code" and "verdict" for both together.
nlohmann::json check_json(const Verdict& verdict, const std::vector<GateResult>& results);

} // namespace rt
