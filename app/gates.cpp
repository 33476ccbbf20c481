#include "app/gates.h"

#include "app/attribution.h"
#include "compare/metric_table.h"
#include "core/effects.h"
#include "core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace rt {
namespace {

using json = nlohmann::json;

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

std::string names_of(const json& obj) {
    std::string out;
    if (obj.is_object())
        for (const auto& [name, value] : obj.items()) out += (out.empty() ? "" : ", ") + name;
    return out.empty() ? "none" : out;
}

// "1.3x" -> (1.3, true); "100" -> (100, false). Throws for anything else, or a negative or non-finite value.
std::pair<double, bool> parse_value(const std::string& text, const std::string& option) {
    const bool ratio = !text.empty() && text.back() == 'x';
    const std::string number = ratio ? text.substr(0, text.size() - 1) : text;
    try {
        std::size_t used = 0;
        const double v = std::stod(number, &used);
        if (used == number.size() && std::isfinite(v) && v >= 0.0) return {v, ratio};
    } catch (const std::exception&) {
    }
    throw InputError("", option, "'" + text + "' is not a number >= 0 or a ratio such as 1.3x");
}

// Splits "a.b.rest.of.it" after its first two components: ("b", "rest.of.it").
std::pair<std::string, std::string> after_prefix(const std::string& key) {
    const auto first = key.find('.'), second = key.find('.', first + 1);
    if (second == std::string::npos) return {key.substr(first + 1), ""};
    return {key.substr(first + 1, second - first - 1), key.substr(second + 1)};
}

Gate gate_shape(const std::string& key, bool ratio, const std::string& option) {
    Gate g;
    g.key = key;
    const auto [first, rest] = after_prefix(key);
    if (starts_with(key, "total_error.")) {
        if (ratio) throw InputError("", option, "'" + key + "' is a metric of this run: give a value, not a ratio");
        g.kind = GateKind::total_error;
        g.rest = key.substr(std::string("total_error.").size());
        return g;
    }
    if (first.empty() || rest.empty())
        throw InputError("", option, "'" + key + "' is not baseline.IMAGE.METRIC, baseline.metrics.KEY, "
                                                 "time.RENDERER.PASS, attribution.EFFECT.PART.METRIC or "
                                                 "total_error.METRIC (docs/ci.md)");
    if (starts_with(key, "attribution.")) {
        if (ratio) throw InputError("", option, "'" + key + "' is a metric of this run: give a value, not a ratio");
        g.kind = GateKind::attribution;
        g.first = first;
        g.rest = rest;
    } else if (starts_with(key, "time.")) {
        g.kind = ratio ? GateKind::time_ratio : GateKind::time_limit;
        g.first = first;
        g.rest = rest;
    } else if (first == "metrics") {
        if (!ratio) throw InputError("", option, "'" + key + "' compares with the baseline's value: write a ratio, e.g. 1.05x");
        g.kind = GateKind::baseline_metric;
        g.rest = rest;
    } else {
        if (ratio) throw InputError("", option, "'" + key + "' is a metric between two images: give a value, not a ratio");
        g.kind = GateKind::baseline_image;
        g.first = first;
        g.rest = rest;
    }
    return g;
}

// total_error's metric path: "rmse" or "masks.NAME.rmse", any threshold metric.
void check_total_error_metric(const Gate& g, const std::string& option) {
    const std::string metric = g.rest.substr(g.rest.rfind('.') + 1);
    const MetricInfo* m = find_metric(metric);
    const bool path_ok = g.rest == metric || (starts_with(g.rest, "masks.") && g.rest.size() > 7 + metric.size());
    if (!m || !m->threshold || !path_ok)
        throw InputError("", option, "'" + g.key + "' is not total_error.METRIC or total_error.masks.NAME.METRIC "
                                     "with a threshold metric (rmse, ssim, flip_mean, ...)");
}

void check_metric_name(const Gate& g, const std::string& option) {
    if (g.kind == GateKind::total_error) return check_total_error_metric(g, option);
    if (g.kind != GateKind::baseline_image) return;
    const MetricInfo* m = find_metric(g.rest);
    if (!m || m->family != MetricFamily::basic || !m->threshold) {
        std::string basic;
        for (const MetricInfo& row : metric_table())
            if (row.family == MetricFamily::basic && row.threshold) basic += (basic.empty() ? "" : ", ") + std::string(row.key);
        throw InputError("", option, "unknown metric '" + g.rest + "' in '" + g.key + "' (between images: " + basic + ")");
    }
}

// An attribution gate's part and metric path: "alone.masks.shadow.rmse" -> ("alone", "masks.shadow.rmse");
// the remainder has no part ("", "rmse").
std::pair<std::string, std::string> attribution_part(const Gate& g) {
    if (g.first == "remainder") return {"", g.rest};
    const auto dot = g.rest.find('.');
    if (dot == std::string::npos) return {g.rest, ""};
    return {g.rest.substr(0, dot), g.rest.substr(dot + 1)};
}

std::string last_component(const std::string& path) { return path.substr(path.rfind('.') + 1); }

std::string list_text(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

// The effect is one attribution gives variants to (core/effects.h, mixable), or "remainder"; the part names one.
void check_attribution_effect(const Gate& g, const std::string& part, const std::string& option) {
    if (g.first == "remainder") return;
    const auto effect = effect_named(g.first);
    if (!effect || !effect_info(*effect).mixable)
        throw InputError("", option, "'" + g.first + "' in '" + g.key + "' is not an effect with attribution variants (" +
                                         mixable_effect_names() + ") or remainder");
    if (part != "alone" && part != "removed_by_exact")
        throw InputError("", option, "'" + g.key + "': after the effect comes alone or removed_by_exact, got '" + part + "'");
}

// alone holds every metric of a comparison; removed_by_exact and the remainder the decomposed ones.
void check_attribution_metric(const Gate& g, const std::string& part, const std::string& path, const std::string& option) {
    const std::string metric = last_component(path);
    if (part == "alone") {
        const MetricInfo* m = find_metric(metric);
        if (!path.empty() && m && m->threshold) return;
        throw InputError("", option, "unknown metric '" + metric + "' in '" + g.key + "' (any threshold metric: rmse, "
                                     "masks.shadow.rmse, ssim, ...)");
    }
    const std::vector<std::string>& parts = decomposed_metrics();
    if (std::find(parts.begin(), parts.end(), metric) == parts.end())
        throw InputError("", option, "unknown metric '" + metric + "' in '" + g.key + "' (the decomposed metrics: " +
                                         list_text(parts) + ")");
}

void check_attribution_key(const Gate& g, const std::string& option) {
    if (g.kind != GateKind::attribution) return;
    const auto [part, path] = attribution_part(g);
    check_attribution_effect(g, part, option);
    check_attribution_metric(g, part, path, option);
}

bool higher_is_better(const std::string& metric) {
    const MetricInfo* m = find_metric(metric);
    return m && m->better == Better::higher;
}

// A metric's value; null is +inf for psnr (identical images), NaN otherwise (it holds no threshold).
double number_of(const json& v, const std::string& metric) {
    if (v.is_number()) return v.get<double>();
    return metric == "psnr" ? std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
}

// The object and key a threshold key names in a metrics object {"all", "masks"}: "rmse" or "masks.N.rmse".
const json& metric_at(const json& metrics, const std::string& path, const std::string& key, const char* whose) {
    const auto dot = path.rfind('.');
    const std::string metric = path.substr(dot == std::string::npos ? 0 : dot + 1);
    const json* obj = &metrics.at("all");
    if (dot != std::string::npos) {
        const std::string mask = starts_with(path, "masks.") ? path.substr(6, dot - 6) : "";
        if (mask.empty() || !metrics.contains("masks") || !metrics.at("masks").contains(mask))
            throw InputError("", key, std::string(whose) + " metrics have no mask '" + mask + "' (masks: " +
                                          names_of(metrics.value("masks", json::object())) + ")");
        obj = &metrics.at("masks").at(mask);
    }
    if (!obj->contains(metric))
        throw InputError("", key, std::string(whose) + " metrics have no '" + metric + "'");
    return obj->at(metric);
}

const json& time_stats(const json& report, const Gate& g, const char* whose) {
    const json& renderers = report.at("renderers");
    if (!renderers.contains(g.first))
        throw InputError("", g.key, std::string(whose) + " report has no renderer '" + g.first + "' (renderers: " +
                                        names_of(renderers) + ")");
    const json& stats = renderers.at(g.first).at("time_stats");
    if (g.rest == "total") return stats.at("total");
    if (!stats.at("passes").contains(g.rest))
        throw InputError("", g.key, std::string(whose) + " " + g.first + " has no pass '" + g.rest +
                                        "' (passes: total, " + names_of(stats.at("passes")) + ")");
    return stats.at("passes").at(g.rest);
}

const json& baseline_of(const Gate& g, const GateInputs& in) {
    if (!in.baseline_report) throw InputError("", g.key, "compares with a baseline: give check --baseline DIR");
    return *in.baseline_report;
}

GateResult time_limit(const Gate& g, const GateInputs& in) {
    const double median = time_stats(*in.report, g, "this run's").at("median").get<double>();
    return {g, median, median <= g.limit, fmt::format("median {:.3f} ms", median)};
}

GateResult time_ratio(const Gate& g, const GateInputs& in) {
    const json& now = time_stats(*in.report, g, "this run's");
    const json& then = time_stats(baseline_of(g, in), g, "the baseline's");
    const double q1 = now.at("q1").get<double>(), q3 = then.at("q3").get<double>();
    const double base_median = then.at("median").get<double>();
    const double ratio = base_median > 0.0 ? now.at("median").get<double>() / base_median
                                           : std::numeric_limits<double>::infinity();
    return {g, ratio, q1 <= g.limit * q3,
            fmt::format("median {:.3f} ms against {:.3f}; q1 {:.3f} ms against {:g} x baseline q3 {:.3f} ms",
                        now.at("median").get<double>(), base_median, q1, g.limit, q3)};
}

GateResult baseline_metric(const Gate& g, const GateInputs& in) {
    const std::string metric = g.rest.substr(g.rest.rfind('.') + 1);
    const double now = number_of(metric_at((*in.report).at("metrics"), g.rest, g.key, "this run's"), metric);
    const double then = number_of(metric_at(baseline_of(g, in).at("metrics"), g.rest, g.key, "the baseline's"), metric);
    const bool higher = higher_is_better(metric);
    const double bound = higher ? then / g.limit : then * g.limit;
    const bool held = higher ? now >= bound : now <= bound;
    const double ratio = then != 0.0 ? now / then : (now == 0.0 ? 1.0 : std::numeric_limits<double>::infinity());
    return {g, ratio, held, fmt::format("{:.6g} against the baseline's {:.6g} (bound {:.6g})", now, then, bound)};
}

GateResult baseline_image(const Gate& g, const GateInputs& in) {
    baseline_of(g, in);
    if (!in.image_metrics || !in.image_metrics->contains(g.first))
        throw InputError("", g.key, "no image '" + g.first + "' to compare with the baseline (images: " +
                                        names_of(in.image_metrics ? *in.image_metrics : json::object()) + ")");
    const json& metrics = in.image_metrics->at(g.first);
    if (!metrics.contains(g.rest))
        throw InputError("", g.key, "'" + g.rest + "' is not computed between two images (alpha_max is compare's)");
    const double v = number_of(metrics.at(g.rest), g.rest);
    const bool held = higher_is_better(g.rest) ? v >= g.limit : v <= g.limit;
    return {g, v, held, fmt::format("{} against the baseline's {}", g.first, g.first)};
}

// The effects a report's attribution has variants of.
std::string attributed_names(const json& attribution) {
    std::vector<std::string> names;
    for (const auto& [name, value] : attribution.items())
        if (effect_named(name)) names.push_back(name);
    return names.empty() ? "none" : list_text(names);
}

// The {all, masks} object an attribution gate reads.
const json& attribution_metrics(const Gate& g, const std::string& part, const GateInputs& in) {
    if (!in.report->contains("attribution"))
        throw InputError("", g.key, "this run has no attribution: give check --attribute");
    const json& a = in.report->at("attribution");
    if (g.first == "remainder") return a.at("remainder");
    if (!a.contains(g.first))
        throw InputError("", g.key, "this case's plan has no " + g.first + " to attribute (attributed: " +
                                        attributed_names(a) + ")");
    return a.at(g.first).at(part);
}

GateResult attribution_gate(const Gate& g, const GateInputs& in) {
    const auto [part, path] = attribution_part(g);
    const std::string metric = last_component(path);
    const double v = number_of(metric_at(attribution_metrics(g, part, in), path, g.key, "the attribution's"), metric);
    const bool held = higher_is_better(metric) ? v >= g.limit : v <= g.limit;
    return {g, v, held, g.first == "remainder" ? "total minus every effect's error alone" : g.first + " " + part};
}

GateResult total_error_gate(const Gate& g, const GateInputs& in) {
    if (!in.report->contains("total_error"))
        throw InputError("", g.key, "this run has no supersampled reference: give --reference supersampled or set "
                                    "truth.samples_per_pixel above 1");
    const std::string metric = last_component(g.rest);
    const double v = number_of(metric_at(in.report->at("total_error"), g.rest, g.key, "the total error's"), metric);
    const bool held = higher_is_better(metric) ? v >= g.limit : v <= g.limit;
    return {g, v, held, "raster against the supersampled reference"};
}

GateResult evaluate_kind(const Gate& g, const GateInputs& in) {
    switch (g.kind) {
    case GateKind::time_limit: return time_limit(g, in);
    case GateKind::time_ratio: return time_ratio(g, in);
    case GateKind::baseline_metric: return baseline_metric(g, in);
    case GateKind::baseline_image: return baseline_image(g, in);
    case GateKind::attribution: return attribution_gate(g, in);
    case GateKind::total_error: return total_error_gate(g, in);
    }
    return {g, 0.0, true, ""};
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// A gate whose limit and value are ratios to the baseline ("1.3x"), not values of their own.
bool is_ratio(GateKind kind) { return kind == GateKind::time_ratio || kind == GateKind::baseline_metric; }

} // namespace

bool is_gate_key(const std::string& key) {
    return starts_with(key, "baseline.") || starts_with(key, "time.") || starts_with(key, "attribution.") ||
           starts_with(key, "total_error.");
}

std::pair<std::string, std::string> split_threshold_text(const std::string& text, const std::string& option) {
    const auto eq = text.find('=');
    if (eq == std::string::npos) throw InputError("", option, "expected KEY=VALUE or KEY<=VALUE, got '" + text + "'");
    const std::size_t key_end = eq > 0 && text[eq - 1] == '<' ? eq - 1 : eq;
    return {text.substr(0, key_end), text.substr(eq + 1)};
}

Gate parse_gate(const std::string& key, const std::string& value, Severity severity, const std::string& option) {
    const auto [limit, ratio] = parse_value(value, option);
    Gate g = gate_shape(key, ratio, option);
    check_metric_name(g, option);
    check_attribution_key(g, option);
    g.limit = limit;
    g.severity = severity;
    return g;
}

bool needs_baseline(const Gate& g) {
    return g.kind == GateKind::baseline_image || g.kind == GateKind::baseline_metric || g.kind == GateKind::time_ratio;
}

GatesAndThresholds split_gates(const std::vector<std::string>& fail, const std::vector<std::string>& warn) {
    GatesAndThresholds out;
    for (const auto& [texts, severity, option, rest] : {std::tuple{&fail, Severity::fail, "--fail", &out.fail},
                                                        std::tuple{&warn, Severity::warn, "--warn", &out.warn}})
        for (const std::string& text : *texts) {
            const auto [key, value] = split_threshold_text(text, option);
            if (is_gate_key(key)) out.gates.push_back(parse_gate(key, value, severity, option));
            else rest->push_back(text);
        }
    return out;
}

// What the gate reads that `have` lacks, as the option that provides it; "" when nothing is missing.
std::string missing_source(const Gate& g, const GateSources& have) {
    if (needs_baseline(g) && !have.baseline)
        return "compares with a baseline: give check --baseline DIR (write one with --baseline DIR --update-baseline)";
    if (g.kind == GateKind::attribution && !have.attribution) return "reads the attribution: give check --attribute or run --attribute";
    if (g.kind == GateKind::total_error && !have.supersampled)
        return "reads the total error: give --reference supersampled or set truth.samples_per_pixel above 1";
    return "";
}

void require_gate_sources(const std::vector<Gate>& gates, const GateSources& have, const std::string& path) {
    for (const Gate& g : gates)
        if (const std::string missing = missing_source(g, have); !missing.empty()) throw InputError(path, g.key, missing);
}

GateResult evaluate_gate(const Gate& g, const GateInputs& in) {
    try {
        return evaluate_kind(g, in);
    } catch (const json::exception& e) {  // a report (a baseline's is a user's file) without a key it should have
        throw InputError("", g.key, std::string("a report lacks what this gate reads: ") + e.what());
    }
}

std::string gate_line(const GateResult& r) {
    const bool ratio = is_ratio(r.gate.kind);
    return fmt::format("{} {} {} {:g}{}: {:.6g}{} ({})\n", r.held ? "ok" : "EXCEEDED", r.gate.key,
                       r.gate.severity == Severity::fail ? "fail" : "warn", r.gate.limit, ratio ? "x" : "", r.value,
                       ratio ? "x" : "", r.detail);
}

json to_json(const GateResult& r) {
    const bool ratio = is_ratio(r.gate.kind);
    return {{"key", r.gate.key}, {"kind", r.gate.severity == Severity::fail ? "fail" : "warn"},
            {"limit", r.gate.limit}, {"ratio", ratio},
            {"value", number_or_null(r.value)}, {"held", r.held}, {"detail", r.detail}};
}

std::string gate_lines(const std::vector<GateResult>& results) {
    std::string out;
    for (const GateResult& r : results) out += gate_line(r);
    return out;
}

int gates_exit_code(const std::vector<GateResult>& results) {
    int code = 0;
    for (const GateResult& r : results)
        if (!r.held) code = std::max(code, r.gate.severity == Severity::fail ? 2 : 1);
    return code;
}

json check_json(const Verdict& verdict, const std::vector<GateResult>& results) {
    json out = to_json(verdict);
    for (const GateResult& r : results) out["gates"].push_back(to_json(r));
    const int code = std::max(verdict.exit_code, gates_exit_code(results));
    out["exit_code"] = code;
    out["verdict"] = verdict_name(code);
    return out;
}

} // namespace rt
