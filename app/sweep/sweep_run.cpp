#include "app/sweep/sweep_run.h"

#include "app/attribution.h"
#include "app/comparison.h"
#include "app/gl_run.h"
#include "app/report_json.h"
#include "app/scene_library.h"
#include "app/sweep/truth_config.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"

namespace rt {

namespace {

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

// Truth renders of this run by configuration, each kept until the last point that uses it is done.
struct TruthCache {
    std::map<int, TimedRender> truths;
    std::map<int, int> uses_left;  // points of this shard still to run, per configuration
};

// The truth of a configuration, warmed up and timed `repeat` times on first use. The very first truth render of
// a process also pays Embree's one-time start-up: that is in the first configuration's cold time.
const TimedRender& cached_truth(TruthCache& cache, int config, const Scene& scene, const EffectPlan& plan, int repeat) {
    auto it = cache.truths.find(config);
    if (it == cache.truths.end())
        it = cache.truths.emplace(config, repeat_render([&] { return render_truth(scene, plan); }, repeat)).first;
    return it->second;
}

void release_truth(TruthCache& cache, int config) {
    if (--cache.uses_left[config] <= 0) cache.truths.erase(config);
}

SweepRow run_point(const SweepSpec& spec, const SweepPoint& point, int config, TruthCache& cache) {
    Scene scene = load_point(spec, point);
    EffectPlan plan = plan_effects(scene);
    SweepRow row{point.index, point.values, config, {}, {}, {}};
    TimedRender raster =
        repeat_render([&] { return render_approximation(spec.renderer, scene, plan, "auto", false); }, spec.repeat);
    row.raster = std::move(raster.timing);
    const TimedRender& truth = cached_truth(cache, config, scene, plan, spec.repeat);
    row.truth = truth.timing;
    Comparison c = compare_renders(scene, plan, std::move(raster.result), truth.result);
    row.metrics = metrics_json(c);
    if (spec.attribute) row.metrics["attribution"] = attribution_summary_json(c, run_attribution(scene, c, spec.repeat));
    release_truth(cache, config);
    return row;
}

} // namespace

SweepTable run_sweep(const SweepSpec& spec, const SweepProgress& on_point) {
    validate_spec(spec);
    const Clock::time_point t0 = Clock::now();
    SweepTable table{spec, 0, 0, {}};
    std::vector<SweepPoint> all = expand_points(spec);
    table.points_total = int(all.size());
    std::vector<int> configs = truth_configs_of(spec, all, table.truth_configs);
    std::vector<SweepPoint> mine = shard_points(all, spec.shard);
    TruthCache cache;
    for (const SweepPoint& p : mine) cache.uses_left[configs[std::size_t(p.index)]]++;
    for (const SweepPoint& p : mine) {
        table.rows.push_back(run_point(spec, p, configs[std::size_t(p.index)], cache));
        if (on_point) on_point(int(table.rows.size()), int(mine.size()), table.rows.back(), ms_since(t0) / 1000.0);
    }
    return table;
}

} // namespace rt
