// rastertruth_bench: what the ground truth costs, and what the rasterizer costs on the same scenes.
//   - primary rays/s of each trace mode (trace only, no shading) and BVH build time, per BVH configuration;
//   - full render_truth and render_raster times with their passes (the raster's image without AOVs: its colour
//     alone, as gl_bench.c's main pass writes one colour target).
// Each figure is the median of --runs runs after one warm-up run, with all TBB threads or --threads N.
// Prints a table to stdout and, with --json FILE, writes every figure as data with the machine (core/machine.h);
// it is a benchmark, not a test (nothing is checked). side_by_side.sh (../shared/perf) reads the text lines
// `render_truth ... (last run: ... primary_rays X ...)` and `render_raster ... (shadow X main Y)`: keep their form.
// --truth-passes prints only the truth's pass medians on --scene (for A/B runs of two builds).
// --gl prints only the gl renderer's pass medians (bench/gl_vs_llvmpipe.sh reads its `render_gl` line).
// Freed render targets stay in the heap (core/memory_reuse.h), so the timed runs after the warm-up do not pay
// the first touch of their pages (~11 us a page on the team's VM), as a GPU driver's frames do not.
#include "bench_compare.h"
#include "bench_gl.h"
#include "bench_raster_scaling.h"
#include "bench_scenes.h"
#include "bench_timing.h"
#include "bench_truth_passes.h"

#include "core/effect_plan.h"
#include "core/image_io.h"
#include "core/machine.h"
#include "core/memory_reuse.h"
#include "raytrace/embree_scene.h"
#include "raytrace/primary_rays.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"

#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace rt;
using nlohmann::json;

struct BenchOptions {
    std::string scene_path = RT_SOURCE_DIR "/scenes/fig15_1_basic_texturing.json";
    std::string json_path;  // empty: no JSON
    int threads = 0;        // 0: all cores
    int size = 1024;
    int runs = 5;
    std::size_t sphere_triangles = 1'000'000;
    bool raster_scaling = false;
    bool gl = false;
    std::vector<std::string> sets;  // --set key=value, applied to --scene
    bool raster_passes = false;
    bool truth_passes = false;
};

struct BvhConfig {
    const char* name;
    BvhOptions options;
};

const std::vector<BvhConfig> bvh_configs = {
    {"medium+robust (truth)", {RTC_BUILD_QUALITY_MEDIUM, true}},
    {"medium", {RTC_BUILD_QUALITY_MEDIUM, false}},
    {"high+robust", {RTC_BUILD_QUALITY_HIGH, true}},
    {"high", {RTC_BUILD_QUALITY_HIGH, false}},
};

const TraceMode trace_modes[] = {TraceMode::single, TraceMode::packet8, TraceMode::packet16, TraceMode::stream};

void print_trace_header() {
    fmt::print("  {:<22} {:>9} {:<10} {:>9} {:>9} {:>9} {:>9} {:>7}\n", "BVH", "build ms", "rays", "single",
               "packet8", "packet16", "stream", "hits %");
}

// M rays/s of each trace mode, for rays generated per block (what the truth pays) or pre-generated (Embree alone);
// returns {mode: M rays/s, ..., "hit_fraction"}.
json print_trace_row(const EmbreeScene& embree, const RayCamera& camera, const std::vector<TracedRay>* rays,
                     int runs) {
    const Camera& c = camera.camera;
    double count = double(c.width) * double(c.height);
    std::uint64_t hits = 0;
    json row;
    for (TraceMode mode : trace_modes) {
        TraceOptions options{mode, 32};
        double ms = bench::median_ms(runs, [&] {
            hits = rays ? trace_rays(embree, *rays, c.width, c.height, options) : trace_primary(embree, camera, options);
        });
        fmt::print(" {:>9.2f}", count / ms / 1e3);
        row[to_string(mode)] = count / ms / 1e3;
    }
    fmt::print(" {:>7.1f}\n", 100.0 * double(hits) / count);
    row["hit_fraction"] = double(hits) / count;
    return row;
}

// BVH build time, then M primary rays/s per trace mode.
json bench_bvh_config(const Scene& scene, const BvhConfig& config, const std::vector<TracedRay>& rays, int runs) {
    std::unique_ptr<EmbreeScene> embree;
    double build_ms = bench::median_ms(runs, [&] {
        embree.reset();
        embree = std::make_unique<EmbreeScene>(scene, config.options);
    });
    RayCamera camera = make_ray_camera(scene.camera);
    const char* quality = config.options.quality == RTC_BUILD_QUALITY_HIGH ? "high" : "medium";
    json figures{{"bvh", config.name}, {"build_quality", quality}, {"robust", config.options.robust},
                 {"build_ms", build_ms}};
    fmt::print("  {:<22} {:>9.1f} {:<10}", config.name, build_ms, "gen+trace");
    figures["primary_mrays_per_s"]["gen+trace"] = print_trace_row(*embree, camera, nullptr, runs);
    fmt::print("  {:<22} {:>9} {:<10}", "", "", "pre-gen");
    figures["primary_mrays_per_s"]["pre-gen"] = print_trace_row(*embree, camera, &rays, runs);
    return figures;
}

// Ray generation alone: every pixel's pixel_ray(), rounded to float and summed (no stores, no allocation);
// returns M rays/s.
double bench_ray_generation(const Scene& scene, int runs) {
    RayCamera camera = make_ray_camera(scene.camera);
    const Camera& c = scene.camera;
    std::atomic<double> sink{0.0};
    double ms = bench::median_ms(runs, [&] {
        tbb::parallel_for(0, c.height, [&](int y) {
            float sum = 0.0f;
            for (int x = 0; x < c.width; ++x) sum += to_traced(pixel_center_ray(camera, x, y)).direction.x;
            sink = sink + double(sum);
        });
    });
    double count = double(c.width) * double(c.height);
    fmt::print("  ray generation alone (pixel_ray(), double, all threads): {:.1f} M rays/s\n", count / ms / 1e3);
    return count / ms / 1e3;
}

// A render's figures: {"median_ms", "last_run": {"total_ms", "passes": {name: ms}, "counters": {name: n}}}.
json render_figures(double median_ms, const RenderResult& last) {
    json passes = json::object(), counters = json::object();
    for (const PassTime& p : last.passes) passes[p.name] = p.ms;
    for (const auto& [name, n] : last.counters) counters[name] = n;
    json last_run{{"total_ms", last.total_ms}, {"passes", passes}, {"counters", counters}};
    return {{"median_ms", median_ms}, {"last_run", last_run}};
}

// The truth's rays of each kind per second of the pass that casts them (last run), M rays/s: the primary pass's
// own rays ("rays.primary" over "primary_rays"), and "rays.<kind>" over "<kind>_rays" for secondary kinds.
json truth_ray_rates(const RenderResult& last) {
    json rates = json::object();
    for (const PassTime& p : last.passes) {
        std::string kind = p.name.size() > 5 && p.name.ends_with("_rays") ? p.name.substr(0, p.name.size() - 5) : "";
        auto n = last.counters.find("rays." + kind);
        if (kind.empty() || n == last.counters.end() || !(p.ms > 0.0)) continue;
        rates[kind] = double(n->second) / p.ms / 1e3;
    }
    return rates;
}

json bench_render_truth(const Scene& scene, int runs) {
    EffectPlan plan = plan_effects(scene);
    RenderResult last;
    double ms = bench::median_ms(runs, [&] { last = render_truth(scene, plan); });
    std::string passes;
    for (const PassTime& p : last.passes) passes += fmt::format("  {} {:.1f}", p.name, p.ms);
    fmt::print("  render_truth     {:>8.1f} ms   (last run: total_ms {:.1f}:{})\n", ms, last.total_ms, passes);
    json figures = render_figures(ms, last);
    figures["mrays_per_s"] = truth_ray_rates(last);
    std::string rates;
    for (const auto& [kind, rate] : figures["mrays_per_s"].items())
        rates += fmt::format("  {} {:.2f}", kind, rate.get<double>());
    fmt::print("  truth M rays/s per pass (last run):{}\n", rates);
    return figures;
}

json bench_render_raster(const Scene& scene, int runs) {
    EffectPlan plan = plan_effects(scene);
    RenderResult last;
    double ms = bench::median_ms(runs, [&] { last = render_raster(scene, plan, std::move(last), {}, false); });
    std::string passes;
    for (const PassTime& p : last.passes) passes += fmt::format("  {} {:.1f}", p.name, p.ms);
    fmt::print("  render_raster    {:>8.1f} ms   (last run: total_ms {:.1f}:{})\n", ms, last.total_ms, passes);
    return render_figures(ms, last);
}

json bench_scene(const Scene& scene, const BenchOptions& options) {
    fmt::print("\n{}: {} triangles, {}x{}\n", scene.name, triangle_count(scene), scene.camera.width,
               scene.camera.height);
    fmt::print("  primary rays, no shading (M rays/s; gen+trace: rays generated per block, as the truth pays;\n"
               "  pre-gen: rays generated beforehand, Embree alone):\n");
    print_trace_header();
    json figures{{"name", scene.name}, {"triangles", triangle_count(scene)}, {"width", scene.camera.width},
                 {"height", scene.camera.height}, {"primary_trace", json::array()}};
    std::vector<TracedRay> rays = generate_primary_rays(make_ray_camera(scene.camera));
    for (const BvhConfig& config : bvh_configs)
        figures["primary_trace"].push_back(bench_bvh_config(scene, config, rays, options.runs));
    figures["ray_generation_mrays_per_s"] = bench_ray_generation(scene, options.runs);
    figures["render_truth"] = bench_render_truth(scene, options.runs);
    figures["render_raster"] = bench_render_raster(scene, options.runs);
    return figures;
}

// The document of --json: settings, machine and every scene's figures (its machine from core/machine.h).
json bench_document(const BenchOptions& options, int threads, double device_ms) {
    return {{"tool", "rastertruth_bench"}, {"embree", RTC_VERSION_STRING}, {"threads", threads},
            {"runs", options.runs}, {"size", options.size}, {"machine", machine_json()},
            {"embree_device_ms", device_ms}, {"scenes", json::array()}};
}

int run(const BenchOptions& options) {
    if (options.gl) return bench::bench_gl_passes(options.scene_path, options.size, options.runs, options.sets);
    if (options.truth_passes) {
        bench::bench_truth_passes(options.scene_path, options.size, options.runs, options.sets);
        return 0;
    }
    if (options.raster_scaling || options.raster_passes) {
        bench::bench_raster_scaling(options.scene_path, options.size, options.runs, options.raster_scaling,
                                    options.sets);
        return 0;
    }
    int threads = int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
    fmt::print("rastertruth_bench: Embree {}, {} threads (TBB), median of {} runs after a warm-up\n",
               RTC_VERSION_STRING, threads, options.runs);
    double device_ms = bench::median_ms(options.runs, [] { EmbreeDevice device; });
    fmt::print("Embree device creation: {:.2f} ms (included in 'build ms' and in bvh_build)\n", device_ms);
    json doc = bench_document(options, threads, device_ms);
    std::string reason;
    if (auto scene = bench::load_bench_scene(options.scene_path, options.size, reason, options.sets))
        doc["scenes"].push_back(bench_scene(*scene, options));
    else
        fmt::print("\nscene {} skipped: {}\n", options.scene_path, reason);
    doc["scenes"].push_back(bench_scene(bench::sphere_scene(options.sphere_triangles, options.size), options));
    bench::bench_compare(options.runs);
    if (!options.json_path.empty()) write_file_atomic(options.json_path, doc.dump(2) + "\n");
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    rt::keep_freed_memory_for_reuse();
    BenchOptions options;
    CLI::App app{"rastertruth_bench: primary rays/s, BVH build and render times of the ground truth"};
    app.add_option("--scene", options.scene_path, "scene file to benchmark besides the sphere");
    app.add_option("--json", options.json_path, "also write every figure to this JSON file");
    app.add_option("--threads", options.threads, "worker threads (0: all cores)")->check(CLI::NonNegativeNumber);
    app.add_option("--size", options.size, "image width and height in pixels")->check(CLI::PositiveNumber);
    app.add_option("--runs", options.runs, "timed runs per figure (median)")->check(CLI::PositiveNumber);
    app.add_option("--sphere-triangles", options.sphere_triangles, "triangles of the generated sphere");
    app.add_flag("--raster-scaling", options.raster_scaling,
                 "only the rasterizer: the scene's passes, then main-pass time against triangles and pixels");
    app.add_flag("--gl", options.gl,
                 "only the gl renderer (llvmpipe where there is no GPU): the scene's pass medians, wall clock and "
                 "GL_TIME_ELAPSED");
    app.add_option("--set", options.sets, "override a key of the --scene scene, key=value (repeatable)");
    app.add_flag("--raster-passes", options.raster_passes,
                 "only the rasterizer's passes on the scene (--raster-scaling without its table)");
    app.add_flag("--truth-passes", options.truth_passes,
                 "only the truth on the scene: the median of render_truth and of each of its passes");
    CLI11_PARSE(app, argc, argv);
    std::optional<tbb::global_control> threads;
    if (options.threads > 0)
        threads.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(options.threads));
    try {
        return run(options);
    } catch (const std::exception& e) {
        fmt::print(stderr, "rastertruth_bench: {}\n", e.what());
        return 1;
    }
}
