// Pass / warn / fail thresholds on the metrics, as idiff's -warn / -fail / -failpercent, per metric and per mask.
// Exit codes stay idiff's (app/exit_codes.h): 0 all held, 1 a warn threshold was exceeded, 2 a fail threshold.
// A threshold never holds by checking nothing: one on an unknown metric or mask, on a metric that was not
// computed, or on a mask the comparison lacks, is an InputError (exit 4) naming the key and the valid names;
// only a mask written "masks.NAME?.METRIC" may be absent (the threshold then holds). Rules: docs/metrics.md.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rt {

enum class Severity { warn, fail };

// One threshold: `metric` is a key of metrics.all ("rmse") or of a mask ("masks.shadow.rmse", without the
// '?' of an optional mask). For ssim and psnr (higher is better) it holds when value >= limit; for every
// other metric when value <= limit.
struct Threshold {
    std::string metric;
    double limit = 0.0;
    Severity severity = Severity::fail;
    bool optional = false;  // "masks.NAME?.METRIC": holds when this comparison has no mask NAME
};

// The metric names a threshold may name: metric_table()'s rows marked `threshold`.
const std::vector<std::string>& threshold_metrics();

// Parses "METRIC=VALUE", "masks.NAME.METRIC=VALUE" or "masks.NAME?.METRIC=VALUE". `masks` are the mask names
// the command can have (empty: none, so every masks.* threshold is refused). Throws InputError (key path
// `option`) for a malformed text, an unknown metric or mask (naming the valid ones) or a value that is not a
// finite number.
Threshold parse_threshold(const std::string& text, Severity severity, const std::string& option = "--fail",
                          const std::vector<std::string>& masks = {});

// "masks.NAME?.METRIC" for an optional threshold, else `metric`.
std::string threshold_key(const Threshold& threshold);

// The outcome of one threshold on a metrics object {"all": {...}, "masks": {name: {...}}}.
struct ThresholdResult {
    Threshold threshold;
    bool present = false;  // the mask exists in this comparison (false only for an absent optional mask)
    double value = 0.0;    // its value when present: psnr's null reads as +inf, any other null as NaN (fails)
    bool held = true;      // an absent optional mask's threshold holds: the effect is not in this scene
};

struct Verdict {
    std::vector<ThresholdResult> results;
    int exit_code = 0;  // 0 pass, 1 warning, 2 failure
};

// Throws InputError (key path = the threshold's key) when a threshold's metric is not in the object it
// selects, when a required mask is absent, or when the object counts no pixel ("pixels": 0).
Verdict evaluate_thresholds(const std::vector<Threshold>& thresholds, const nlohmann::json& metrics);

// "pass", "warning" or "failure".
const char* verdict_name(int exit_code);

// {"verdict": ..., "exit_code": ..., "thresholds": [{"metric", "kind": "warn"|"fail", "limit", "value", "held",
// "present", "optional"}]}
nlohmann::json to_json(const Verdict& verdict);

} // namespace rt
