#include "app/sweep/sweep_run.h"

#include "app/comparison.h"
#include "app/gl_run.h"
#include "app/report_json.h"
#include "app/scene_library.h"
#include "app/sweep/truth_config.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"

#include <algorithm>
#include <chrono>

namespace rt {

namespace {

SweepTiming timing_of(const RenderResult& r) {
    SweepTiming t;
    t.total_ms = r.total_ms;
    for (const PassTime& p : r.passes) t.passes_ms[p.name] += p.ms;
    return t;
}

Scene load_point(const SweepSpec& spec, const SweepPoint& point) {
    return load_scene(resolve_scene(spec.scene), point_overrides(spec, point));
}

// Truth configuration index of every point (by first appearance); loading each point validates it.
std::vector<int> truth_configs_of(const SweepSpec& spec, const std::vector<SweepPoint>& points, int& distinct) {
    std::map<std::string, int> ids;
    std::vector<int> out;
    for (const SweepPoint& p : points) {
        auto [it, added] = ids.emplace(truth_config_key(load_point(spec, p).resolved), int(ids.size()));
        out.push_back(it->second);
    }
    distinct = int(ids.size());
    return out;
}

// One warm-up render (thread pool, caches), then `repeat` timed ones; returns the last render with the median timings.
RenderResult render_raster_timed(const std::string& renderer, const Scene& scene, const EffectPlan& plan, int repeat,
                                 SweepTiming& timing) {
    RenderResult r = render_approximation(renderer, scene, plan);
    std::vector<SweepTiming> runs;
    for (int i = 0; i < repeat; ++i) {
        r = render_approximation(renderer, scene, plan);
        runs.push_back(timing_of(r));
    }
    timing = median_timing(runs);
    return r;
}

// Truth renders of this run by configuration, each kept until the last point that uses it is done.
struct TruthCache {
    std::map<int, RenderResult> truths;
    std::map<int, int> uses_left;  // points of this shard still to run, per configuration
    bool warmed = false;
};

// The truth of a configuration, rendered on first use. The very first truth render of a process pays Embree's
// one-time start-up (about 10 ms here, against 1 ms for the next BVH build), so it is rendered twice and the
// second one is kept.
const RenderResult& cached_truth(TruthCache& cache, int config, const Scene& scene, const EffectPlan& plan) {
    if (!cache.warmed) render_truth(scene, plan);
    cache.warmed = true;
    auto it = cache.truths.find(config);
    if (it == cache.truths.end()) it = cache.truths.emplace(config, render_truth(scene, plan)).first;
    return it->second;
}

void release_truth(TruthCache& cache, int config) {
    if (--cache.uses_left[config] <= 0) cache.truths.erase(config);
}

SweepRow run_point(const SweepSpec& spec, const SweepPoint& point, int config, TruthCache& cache) {
    Scene scene = load_point(spec, point);
    EffectPlan plan = plan_effects(scene);
    SweepRow row{point.index, point.values, config, {}, {}, {}};
    RenderResult raster = render_raster_timed(spec.renderer, scene, plan, spec.repeat, row.raster);
    const RenderResult& truth = cached_truth(cache, config, scene, plan);
    row.truth = timing_of(truth);
    row.metrics = metrics_json(compare_renders(scene, plan, std::move(raster), truth));
    release_truth(cache, config);
    return row;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

SweepTiming median_timing(const std::vector<SweepTiming>& runs) {
    std::vector<double> totals;
    std::map<std::string, std::vector<double>> passes;
    for (const SweepTiming& r : runs) {
        totals.push_back(r.total_ms);
        for (const auto& [name, ms] : r.passes_ms) passes[name].push_back(ms);
    }
    SweepTiming t;
    t.total_ms = median(totals);
    for (auto& [name, ms] : passes) t.passes_ms[name] = median(ms);
    return t;
}

SweepTable run_sweep(const SweepSpec& spec, const SweepProgress& on_point) {
    validate_spec(spec);
    auto t0 = std::chrono::steady_clock::now();
    SweepTable table{spec, 0, 0, {}};
    std::vector<SweepPoint> all = expand_points(spec);
    table.points_total = int(all.size());
    std::vector<int> configs = truth_configs_of(spec, all, table.truth_configs);
    std::vector<SweepPoint> mine = shard_points(all, spec.shard);
    TruthCache cache;
    for (const SweepPoint& p : mine) cache.uses_left[configs[std::size_t(p.index)]]++;
    for (const SweepPoint& p : mine) {
        table.rows.push_back(run_point(spec, p, configs[std::size_t(p.index)], cache));
        if (on_point) on_point(int(table.rows.size()), int(mine.size()), table.rows.back(), seconds_since(t0));
    }
    return table;
}

} // namespace rt
