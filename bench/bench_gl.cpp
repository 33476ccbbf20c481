#include "bench_gl.h"

#include "bench_scenes.h"

#include "core/effect_plan.h"
#include "core/error.h"
#include "core/timing.h"
#include "gl/gl.h"

#include <fmt/core.h>

#include <algorithm>
#include <map>
#include <optional>
#include <vector>

namespace rt::bench {

namespace {

double median_of(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return quantile(v, 0.5);
}

} // namespace

int bench_gl_passes(const std::string& scene_path, int size, int runs, const std::vector<std::string>& sets) {
    std::string reason;
    std::optional<Scene> scene = load_bench_scene(scene_path, size, reason, sets);
    if (!scene) {
        fmt::print("render_gl: scene {} skipped: {}\n", scene_path, reason);
        return 4;
    }
    EffectPlan plan = plan_effects(*scene);
    try {
        const gl::GlInfo& info = gl_info();
        fmt::print("render_gl on {} ({}), {}x{}, median of {} runs after a warm-up, without AOVs as run renders\n",
                   info.renderer, info.version, scene->camera.width, scene->camera.height, runs);
        const bool aovs = false;
        render_gl(*scene, plan, "auto", aovs);  // warm-up: compilation, llvmpipe's shader variants
        std::map<std::string, std::vector<double>> wall, gpu, cpu;
        std::vector<double> total;
        for (int i = 0; i < runs; ++i) {
            RenderResult r = render_gl(*scene, plan, "auto", aovs);
            total.push_back(r.total_ms);
            for (const PassTime& p : r.passes) {
                wall[p.name].push_back(p.ms);
                auto g = r.counters.find("gl.gpu_us." + p.name);
                if (g != r.counters.end()) gpu[p.name].push_back(double(g->second) / 1000.0);
                auto c = r.counters.find("gl.cpu_us." + p.name);
                if (c != r.counters.end()) cpu[p.name].push_back(double(c->second) / 1000.0);
            }
        }
        std::string passes, queries, cpu_ms;
        for (const auto& [name, ms] : cpu) cpu_ms += fmt::format("  {} {:.2f}", name, median_of(ms));
        for (const auto& [name, ms] : wall) passes += fmt::format("  {} {:.2f}", name, median_of(ms));
        for (const auto& [name, ms] : gpu) queries += fmt::format("  {} {:.2f}", name, median_of(ms));
        fmt::print("  render_gl        {:>8.1f} ms   (passes:{})\n", median_of(total), passes);
        fmt::print("  GL_TIME_ELAPSED  (passes:{})\n", queries.empty() ? " none reported" : queries);
        fmt::print("  process CPU ms   (passes:{})\n", cpu_ms);
    } catch (const InputError& e) {
        fmt::print("render_gl: {}\n", e.what());
        return 4;
    }
    return 0;
}

} // namespace rt::bench
