#include "app/timing_json.h"

#include <fmt/format.h>

namespace rt {

using json = nlohmann::json;

const char* const quantile_method =
    "linear interpolation between order statistics (Hyndman-Fan type 7, numpy's default): h = (n - 1) p";

json time_stats_json(const TimeStats& s) {
    return {{"median", s.median}, {"min", s.min}, {"max", s.max}, {"q1", s.q1},
            {"q3", s.q3},         {"samples", s.samples}, {"cold", s.cold}};
}

TimeStats time_stats_from(const json& j) {
    TimeStats s;
    s.median = j.at("median").get<double>();
    s.min = j.at("min").get<double>();
    s.max = j.at("max").get<double>();
    s.q1 = j.at("q1").get<double>();
    s.q3 = j.at("q3").get<double>();
    s.samples = j.at("samples").get<std::vector<double>>();
    s.cold = j.at("cold").get<double>();
    return s;
}

json render_timing_json(const RenderTiming& t) {
    json passes = json::object();
    for (const auto& [name, stats] : t.passes) {
        json p = time_stats_json(stats);
        if (const PassNote* n = pass_note(name)) {
            p["estimate"] = n->estimate;
            p["note"] = std::string(n->note);
        }
        passes[name] = p;
    }
    return {{"repeat", t.repeat}, {"quantiles", quantile_method}, {"total", time_stats_json(t.total)},
            {"passes", passes}};
}

RenderTiming render_timing_from(const json& j) {
    RenderTiming t;
    t.repeat = j.at("repeat").get<int>();
    t.total = time_stats_from(j.at("total"));
    for (const auto& [name, p] : j.at("passes").items()) t.passes[name] = time_stats_from(p);
    return t;
}

json median_times_json(const RenderTiming& t) {
    json passes = json::object();
    for (const auto& [name, stats] : t.passes) passes[name] = stats.median;
    return {{"total", t.total.median}, {"passes", passes}};
}

std::string spread_text(const TimeStats& s) {
    return fmt::format("median {:.1f} ms (q1 {:.1f}, q3 {:.1f}; cold {:.1f}; {} runs)", s.median, s.q1, s.q3, s.cold,
                       s.samples.size());
}

} // namespace rt
