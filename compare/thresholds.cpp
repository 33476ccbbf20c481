#include "compare/thresholds.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rt {
namespace {

bool higher_is_better(const std::string& name) { return name == "ssim" || name == "psnr"; }

// The last dotted component is the metric; "masks.NAME." before it selects a mask.
std::string metric_name(const std::string& path) {
    const auto dot = path.rfind('.');
    return dot == std::string::npos ? path : path.substr(dot + 1);
}

bool valid_path(const std::string& path) {
    if (path.find('.') == std::string::npos) return true;
    if (path.rfind("masks.", 0) != 0) return false;
    const std::string rest = path.substr(6);
    const auto dot = rest.find('.');
    return dot != std::string::npos && dot > 0 && rest.find('.', dot + 1) == std::string::npos;
}

// The metrics object a path selects, or nullptr when the mask is absent.
const nlohmann::json* metrics_object(const std::string& path, const nlohmann::json& metrics) {
    if (path.find('.') == std::string::npos) return metrics.contains("all") ? &metrics["all"] : nullptr;
    const std::string mask = path.substr(6, path.rfind('.') - 6);
    if (!metrics.contains("masks") || !metrics["masks"].contains(mask)) return nullptr;
    return &metrics["masks"][mask];
}

ThresholdResult evaluate(const Threshold& t, const nlohmann::json& metrics) {
    ThresholdResult r{t, false, 0.0, true};
    const nlohmann::json* obj = metrics_object(t.metric, metrics);
    const std::string name = metric_name(t.metric);
    if (!obj || !obj->contains(name)) return r;
    const nlohmann::json& v = (*obj)[name];
    r.present = true;
    r.value = v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>();
    r.held = higher_is_better(name) ? r.value >= t.limit : r.value <= t.limit;
    return r;
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

} // namespace

const std::vector<std::string>& threshold_metrics() {
    static const std::vector<std::string> names = {
        "mae",     "rmse",      "psnr",       "max",     "percent_over", "pixels_over",          "nonfinite",
        "ssim",    "flip_mean", "flip_weighted_median",  "flip_q1",      "flip_q3",              "flip_min",
        "flip_max", "shift_mean", "shift_max", "shift_percent_over"};
    return names;
}

Threshold parse_threshold(const std::string& text, Severity severity, const std::string& option) {
    const auto eq = text.find('=');
    if (eq == std::string::npos) throw InputError("", option, "expected METRIC=VALUE, got '" + text + "'");
    Threshold t{text.substr(0, eq), 0.0, severity};
    const std::string name = metric_name(t.metric);
    const auto& known = threshold_metrics();
    if (!valid_path(t.metric) || std::find(known.begin(), known.end(), name) == known.end())
        throw InputError("", option, "unknown metric '" + t.metric + "' (METRIC or masks.NAME.METRIC)");
    try {
        std::size_t used = 0;
        t.limit = std::stod(text.substr(eq + 1), &used);
        if (used != text.size() - eq - 1 || !std::isfinite(t.limit)) throw std::invalid_argument("");
    } catch (const std::exception&) {
        throw InputError("", option, "'" + text.substr(eq + 1) + "' is not a finite number");
    }
    return t;
}

Verdict evaluate_thresholds(const std::vector<Threshold>& thresholds, const nlohmann::json& metrics) {
    Verdict v;
    for (const Threshold& t : thresholds) {
        v.results.push_back(evaluate(t, metrics));
        if (!v.results.back().held) v.exit_code = std::max(v.exit_code, t.severity == Severity::fail ? 2 : 1);
    }
    return v;
}

const char* verdict_name(int exit_code) {
    return exit_code == 0 ? "pass" : exit_code == 1 ? "warning" : "failure";
}

nlohmann::json to_json(const Verdict& v) {
    nlohmann::json list = nlohmann::json::array();
    for (const ThresholdResult& r : v.results)
        list.push_back({{"metric", r.threshold.metric},
                        {"kind", r.threshold.severity == Severity::fail ? "fail" : "warn"},
                        {"limit", r.threshold.limit},
                        {"value", r.present ? number_or_null(r.value) : nlohmann::json(nullptr)},
                        {"present", r.present},
                        {"held", r.held}});
    return {{"verdict", verdict_name(v.exit_code)}, {"exit_code", v.exit_code}, {"thresholds", list}};
}

} // namespace rt
