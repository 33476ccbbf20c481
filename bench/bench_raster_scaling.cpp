#include "bench_raster_scaling.h"

#include "bench_scenes.h"
#include "bench_timing.h"

#include "core/effect_plan.h"
#include "raster/raster.h"

#include <fmt/core.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace rt::bench {

namespace {

struct RasterTime {
    double ms = 0.0;          // median main-pass time
    double shadow_ms = 0.0;   // median shadow pass (0 without shadows)
    double reflection_ms = 0.0;  // median reflection pass: the cube faces of 15.5.1 (0 without)
    RenderResult last;
};

double pass_ms(const RenderResult& r, const char* name) {
    for (const PassTime& p : r.passes)
        if (p.name == name) return p.ms;
    return 0.0;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// Median of the main pass's own time (not the whole render) over `runs` runs after a warm-up, the image without
// AOVs (its colour alone, as llvmpipe's main pass in gl_bench.c).
RasterTime time_raster(const Scene& scene, int runs) {
    EffectPlan plan = plan_effects(scene);
    RasterTime t;
    std::vector<double> main, shadow, reflection;
    t.last = render_raster(scene, plan, RenderResult{}, {}, false);
    for (int i = 0; i < runs; ++i) {
        t.last = render_raster(scene, plan, std::move(t.last), {}, false);
        main.push_back(pass_ms(t.last, "main"));
        shadow.push_back(pass_ms(t.last, "shadow"));
        reflection.push_back(pass_ms(t.last, "reflection"));
    }
    t.ms = median(main);
    t.shadow_ms = median(shadow);
    t.reflection_ms = median(reflection);
    return t;
}

std::uint64_t counter(const RenderResult& r, const char* name) {
    auto it = r.counters.find(name);
    return it == r.counters.end() ? 0 : it->second;
}

void print_scene_passes(const std::string& path, int size, int runs, const std::vector<std::string>& sets) {
    std::string reason;
    std::optional<Scene> scene = load_bench_scene(path, size, reason, sets);
    if (!scene) {
        fmt::print("raster scaling: scene {} skipped: {}\n", path, reason);
        return;
    }
    RasterTime t = time_raster(*scene, runs);
    fmt::print("{}: {}x{}, raster shadow {:.1f} ms, reflection {:.1f} ms ({} cube faces), main {:.1f} ms (medians of "
               "{})\n",
               scene->name, size, size, t.shadow_ms, t.reflection_ms, counter(t.last, "passes.reflection"), t.ms, runs);
}

void print_row(std::size_t triangles, int size, int runs) {
    Scene scene = sphere_scene(triangles, size);
    RasterTime t = time_raster(scene, runs);
    double submitted = double(counter(t.last, "triangles.submitted"));
    double shaded = double(counter(t.last, "fragments.shaded"));
    fmt::print("  {:>10.0f} {:>6} {:>10.1f} {:>12.1f} {:>12.2f}\n", submitted, size, t.ms, 1e6 * t.ms / submitted,
               1e6 * t.ms / shaded);
}

} // namespace

void bench_raster_scaling(const std::string& scene_path, int size, int runs, bool table,
                          const std::vector<std::string>& sets) {
    print_scene_passes(scene_path, size, runs, sets);
    if (!table) return;
    fmt::print("raster main pass against triangles and pixels (generated sphere, median of {} runs):\n", runs);
    fmt::print("  {:>10} {:>6} {:>10} {:>12} {:>12}\n", "triangles", "size", "main ms", "ns/triangle", "ns/pixel");
    for (std::size_t triangles : {1'000u, 10'000u, 100'000u, 1'000'000u})
        for (int side : {256, 512, 1024}) print_row(triangles, side, runs);
}

} // namespace rt::bench
