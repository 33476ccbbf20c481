#include "compare/thresholds.h"

#include "compare/metric_table.h"
#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rt {
namespace {

bool higher_is_better(const std::string& name) {
    const MetricInfo* m = find_metric(name);
    return m && m->better == Better::higher;
}

bool contains(const std::vector<std::string>& list, const std::string& name) {
    return std::find(list.begin(), list.end(), name) != list.end();
}

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out.empty() ? "none" : out;
}

// The last dotted component is the metric; "masks.NAME." before it selects a mask.
std::string metric_name(const std::string& path) {
    const auto dot = path.rfind('.');
    return dot == std::string::npos ? path : path.substr(dot + 1);
}

// The mask a path names ("" for metrics.all).
std::string mask_name(const std::string& path) {
    return path.find('.') == std::string::npos ? "" : path.substr(6, path.rfind('.') - 6);
}

// Splits "masks.NAME?.METRIC" into the path without '?' and whether it was there; throws for other shapes.
void parse_path(Threshold& t, const std::string& key, const std::string& option) {
    t.metric = key;
    if (key.find('.') == std::string::npos) return;
    const std::string rest = key.rfind("masks.", 0) == 0 ? key.substr(6) : "";
    const auto dot = rest.find('.');
    if (dot == std::string::npos || dot == 0 || rest.find('.', dot + 1) != std::string::npos)
        throw InputError("", option, "'" + key + "' is not METRIC, masks.NAME.METRIC or masks.NAME?.METRIC");
    t.optional = rest[dot - 1] == '?';
    t.metric = "masks." + rest.substr(0, t.optional ? dot - 1 : dot) + rest.substr(dot);
}

void check_names(const Threshold& t, const std::string& key, const std::string& option,
                 const std::vector<std::string>& masks) {
    const std::string mask = mask_name(t.metric);
    if (!mask.empty() && masks.empty())
        throw InputError("", option, "'" + key + "': this command has no masks (masks.* thresholds are for run and check)");
    if (!mask.empty() && !contains(masks, mask))
        throw InputError("", option, "unknown mask '" + mask + "' in '" + key + "' (masks: " + joined(masks) + ")");
    if (!contains(threshold_metrics(), metric_name(t.metric)))
        throw InputError("", option, "unknown metric '" + metric_name(t.metric) + "' in '" + key + "' (metrics: " +
                                         joined(threshold_metrics()) + ")");
}

double parse_limit(const std::string& text, const std::string& option) {
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used != text.size() || !std::isfinite(v)) throw std::invalid_argument("");
        return v;
    } catch (const std::exception&) {
        throw InputError("", option, "'" + text + "' is not a finite number");
    }
}

// The numeric keys of a metrics object that thresholds may name, in threshold_metrics() order.
std::vector<std::string> computed(const nlohmann::json& obj) {
    std::vector<std::string> out;
    for (const std::string& n : threshold_metrics())
        if (obj.contains(n)) out.push_back(n);
    return out;
}

std::vector<std::string> mask_keys(const nlohmann::json& metrics) {
    std::vector<std::string> out;
    if (metrics.contains("masks"))
        for (const auto& [name, value] : metrics["masks"].items()) out.push_back(name);
    return out;
}

bool counts_no_pixel(const nlohmann::json& obj) {
    return obj.contains("pixels") && obj["pixels"].is_number() && obj["pixels"].get<double>() == 0.0;
}

// The metrics object a threshold selects; nullptr for an absent (or empty) optional mask. Throws otherwise.
const nlohmann::json* metrics_object(const Threshold& t, const nlohmann::json& metrics) {
    const std::string mask = mask_name(t.metric), key = threshold_key(t);
    if (mask.empty()) {
        if (!metrics.contains("all")) throw InputError("", key, "no metrics were computed");
        if (counts_no_pixel(metrics["all"])) throw InputError("", key, "no pixel is compared (the mask selects none)");
        return &metrics["all"];
    }
    const bool present = metrics.contains("masks") && metrics["masks"].contains(mask);
    if (present && !counts_no_pixel(metrics["masks"][mask])) return &metrics["masks"][mask];
    if (t.optional) return nullptr;
    throw InputError("", key, (present ? "mask '" + mask + "' covers no pixel in this comparison"
                                       : "this comparison has no mask '" + mask + "' (its masks: " +
                                             joined(mask_keys(metrics)) + ")") +
                                  "; write masks." + mask + "?." + metric_name(t.metric) + " where it may be absent");
}

// psnr's null is +inf (identical images); any other null (ssim of nothing) is NaN, which holds no threshold.
double metric_value(const nlohmann::json& v, const std::string& name) {
    if (!v.is_null()) return v.get<double>();
    return higher_is_better(name) && name != "ssim" ? std::numeric_limits<double>::infinity()
                                                    : std::numeric_limits<double>::quiet_NaN();
}

ThresholdResult evaluate(const Threshold& t, const nlohmann::json& metrics) {
    ThresholdResult r{t, false, 0.0, true};
    const nlohmann::json* obj = metrics_object(t, metrics);
    if (!obj) return r;
    const std::string name = metric_name(t.metric);
    if (!obj->contains(name))
        throw InputError("", threshold_key(t), "metric '" + name + "' was not computed (computed: " +
                                                   joined(computed(*obj)) + "; see --metric)");
    r.present = true;
    r.value = metric_value((*obj)[name], name);
    r.held = higher_is_better(name) ? r.value >= t.limit : r.value <= t.limit;
    return r;
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

} // namespace

const std::vector<std::string>& threshold_metrics() {
    static const std::vector<std::string> names = metric_keys(&MetricInfo::threshold);
    return names;
}

Threshold parse_threshold(const std::string& text, Severity severity, const std::string& option,
                          const std::vector<std::string>& masks) {
    const auto eq = text.find('=');
    if (eq == std::string::npos) throw InputError("", option, "expected METRIC=VALUE, got '" + text + "'");
    Threshold t{"", 0.0, severity, false};
    parse_path(t, text.substr(0, eq), option);
    check_names(t, text.substr(0, eq), option, masks);
    t.limit = parse_limit(text.substr(eq + 1), option);
    return t;
}

std::string threshold_key(const Threshold& t) {
    if (!t.optional) return t.metric;
    const auto dot = t.metric.rfind('.');
    return t.metric.substr(0, dot) + "?" + t.metric.substr(dot);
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
        list.push_back({{"metric", threshold_key(r.threshold)},
                        {"kind", r.threshold.severity == Severity::fail ? "fail" : "warn"},
                        {"limit", r.threshold.limit},
                        {"value", r.present ? number_or_null(r.value) : nlohmann::json(nullptr)},
                        {"present", r.present},
                        {"optional", r.threshold.optional},
                        {"held", r.held}});
    return {{"verdict", verdict_name(v.exit_code)}, {"exit_code", v.exit_code}, {"thresholds", list}};
}

} // namespace rt
