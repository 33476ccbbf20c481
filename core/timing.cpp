#include "core/timing.h"

#include "core/error.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace rt {

namespace {

constexpr std::array<PassNote, 3> pass_notes = {{
    {"shadow_rays", true,
     "estimate: the share of the primary pass's thread time spent casting shadow rays, taken out of primary_rays"},
    {"projector_rays", true,
     "estimate: the share of the primary pass's thread time spent on the projectors' mapping and visibility rays, "
     "taken out of primary_rays"},
    {"reflection_rays", true,
     "estimate: the share of the primary pass's thread time spent tracing reflected rays (with their recursion and "
     "the shadow rays of what they hit), taken out of primary_rays"},
}};

// Per pass name, the run's total time of every pass of that name (in first-appearance order).
std::vector<std::pair<std::string, double>> pass_sums(const RenderResult& r) {
    std::vector<std::pair<std::string, double>> out;
    for (const PassTime& p : r.passes) {
        auto it = std::find_if(out.begin(), out.end(), [&](const auto& e) { return e.first == p.name; });
        if (it == out.end()) out.emplace_back(p.name, p.ms);
        else it->second += p.ms;
    }
    return out;
}

// Cold time of each pass (0 when the warm-up lacked it) and its samples over the timed runs.
struct PassSeries {
    double cold = 0.0;
    std::vector<double> samples;
};

std::map<std::string, PassSeries> pass_series(const std::vector<RenderResult>& runs) {
    std::map<std::string, PassSeries> out;
    for (const auto& [name, ms] : pass_sums(runs[0])) out[name].cold = ms;
    for (std::size_t i = 1; i < runs.size(); ++i)
        for (const auto& [name, ms] : pass_sums(runs[i])) out[name].samples.push_back(ms);
    return out;
}

// The warm-up's passes, one per name in its order, each at its median over the timed runs.
std::vector<PassTime> median_passes(const RenderResult& cold, const RenderTiming& t) {
    std::vector<PassTime> out;
    for (const auto& [name, ms] : pass_sums(cold)) {
        auto it = t.passes.find(name);
        out.push_back({name, it == t.passes.end() ? ms : it->second.median});
    }
    return out;
}

// A run's times alone (its images dropped as soon as the run is timed).
RenderResult times_of(const RenderResult& r) {
    RenderResult t;
    t.passes = r.passes;
    t.total_ms = r.total_ms;
    return t;
}

} // namespace

double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double quantile(std::span<const double> sorted, double p) {
    RT_CHECK(!sorted.empty() && p >= 0.0 && p <= 1.0);
    double h = double(sorted.size() - 1) * p;
    std::size_t lo = std::size_t(std::floor(h));
    if (lo + 1 >= sorted.size()) return sorted[lo];
    return sorted[lo] + (h - double(lo)) * (sorted[lo + 1] - sorted[lo]);
}

TimeStats summarize(std::span<const double> samples, double cold) {
    RT_CHECK(!samples.empty());
    std::vector<double> sorted(samples.begin(), samples.end());
    std::sort(sorted.begin(), sorted.end());
    TimeStats s;
    s.median = quantile(sorted, 0.5);
    s.q1 = quantile(sorted, 0.25);
    s.q3 = quantile(sorted, 0.75);
    s.min = sorted.front();
    s.max = sorted.back();
    s.samples.assign(samples.begin(), samples.end());
    s.cold = cold;
    return s;
}

const PassNote* pass_note(std::string_view pass) {
    for (const PassNote& n : pass_notes)
        if (n.pass == pass) return &n;
    return nullptr;
}

RenderTiming aggregate_runs(const std::vector<RenderResult>& runs) {
    RT_CHECK(runs.size() >= 2);
    RenderTiming t;
    t.repeat = int(runs.size() - 1);
    std::vector<double> totals;
    for (std::size_t i = 1; i < runs.size(); ++i) totals.push_back(runs[i].total_ms);
    t.total = summarize(totals, runs[0].total_ms);
    for (const auto& [name, series] : pass_series(runs))
        if (!series.samples.empty()) t.passes[name] = summarize(series.samples, series.cold);
    return t;
}

TimedRender repeat_render(const std::function<RenderResult()>& render, int repeat, const RunCallback& on_run) {
    RT_CHECK(repeat >= 1);
    if (on_run) on_run(0, repeat + 1);
    TimedRender out{render(), {}};
    std::vector<RenderResult> runs{times_of(out.result)};
    for (int i = 1; i <= repeat; ++i) {
        if (on_run) on_run(i, repeat + 1);
        RenderResult r = render();
        runs.push_back(times_of(r));
        out.result.counters = std::move(r.counters);
    }
    out.timing = aggregate_runs(runs);
    out.result.passes = median_passes(out.result, out.timing);
    out.result.total_ms = out.timing.total.median;
    return out;
}

} // namespace rt
