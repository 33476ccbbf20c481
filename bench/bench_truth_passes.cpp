#include "bench_truth_passes.h"

#include "bench_scenes.h"
#include "bench_timing.h"

#include "core/effect_plan.h"
#include "raytrace/raytrace.h"

#include <fmt/core.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rt::bench {

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    std::size_t n = v.size();
    return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace

void bench_truth_passes(const std::string& scene_path, int size, int runs, const std::vector<std::string>& sets) {
    std::string reason;
    std::optional<Scene> scene = load_bench_scene(scene_path, size, reason, sets);
    if (!scene) {
        fmt::print("scene {} skipped: {}\n", scene_path, reason);
        return;
    }
    EffectPlan plan = plan_effects(*scene);
    std::map<std::string, std::vector<double>> passes;
    std::vector<std::string> order;
    double ms = median_ms(runs, [&] {
        RenderResult r = render_truth(*scene, plan);
        for (const PassTime& p : r.passes) {
            if (!passes.count(p.name)) order.push_back(p.name);
            passes[p.name].push_back(p.ms);
        }
    });
    std::string line;
    for (const std::string& name : order) {
        std::vector<double>& v = passes[name];
        v.erase(v.begin());  // the warm-up run
        line += fmt::format("  {} {:.2f}", name, median(v));
    }
    fmt::print("truth_passes {} median_ms {:.2f}{}\n", scene->name, ms, line);
}

} // namespace rt::bench
