// Pass / warn / fail thresholds on the metrics, as idiff's -warn / -fail / -failpercent, per metric and per mask.
// Exit codes stay idiff's (app/exit_codes.h): 0 all held, 1 a warn threshold was exceeded, 2 a fail threshold.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rt {

enum class Severity { warn, fail };

// One threshold: `metric` is a key of metrics.all ("rmse") or of a mask ("masks.shadow.rmse").
// For ssim and psnr (higher is better) it holds when value >= limit; for every other metric when value <= limit.
struct Threshold {
    std::string metric;
    double limit = 0.0;
    Severity severity = Severity::fail;
};

// The metric names a threshold may name (the numeric keys of pair_metrics_json()).
const std::vector<std::string>& threshold_metrics();

// Parses "METRIC=VALUE" or "masks.NAME.METRIC=VALUE". Throws InputError (key path `option`) for a malformed
// text, an unknown metric or a value that is not a finite number.
Threshold parse_threshold(const std::string& text, Severity severity, const std::string& option = "--fail");

// The outcome of one threshold on a metrics object {"all": {...}, "masks": {name: {...}}}.
struct ThresholdResult {
    Threshold threshold;
    bool present = false;  // the metric (or the mask) exists in this comparison
    double value = 0.0;    // its value when present (psnr's +inf as JSON null reads as +inf)
    bool held = true;      // an absent mask's threshold holds: the effect is not in this scene
};

struct Verdict {
    std::vector<ThresholdResult> results;
    int exit_code = 0;  // 0 pass, 1 warning, 2 failure
};

Verdict evaluate_thresholds(const std::vector<Threshold>& thresholds, const nlohmann::json& metrics);

// "pass", "warning" or "failure".
const char* verdict_name(int exit_code);

// {"verdict": ..., "exit_code": ..., "thresholds": [{"metric", "kind": "warn"|"fail", "limit", "value", "held",
// "present"}]}
nlohmann::json to_json(const Verdict& verdict);

} // namespace rt
