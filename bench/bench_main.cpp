// rastertruth_bench: what the ground truth costs, and what the rasterizer costs on the same scenes.
//   - primary rays/s of each trace mode (trace only, no shading) and BVH build time, per BVH configuration;
//   - full render_truth time with its passes, and the rasterizer's main pass (render_raster) when it exists.
// Each figure is the median of --runs runs after one warm-up run, with all TBB threads.
// Prints a table to stdout; it is a benchmark, not a test (nothing is checked).
// Render times include the first touch of the output image's pages. On the team's VM a page fault costs ~11 us
// (32 MB: ~90 ms), ~120 ms per 1024x1024 image with its AOVs, for both renderers; running with
// GLIBC_TUNABLES=glibc.malloc.hugetlb=1 (transparent huge pages for malloc) removes most of it.
#include "bench_compare.h"
#include "bench_scenes.h"
#include "bench_timing.h"

#include "core/effect_plan.h"
#include "raytrace/embree_scene.h"
#include "raytrace/primary_rays.h"
#include "raytrace/raytrace.h"
#if RT_BENCH_HAVE_RASTER
#include "raster/raster.h"
#endif

#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>

#include <memory>
#include <string>
#include <vector>

namespace {

using namespace rt;

struct BenchOptions {
    std::string scene_path = RT_SOURCE_DIR "/scenes/fig15_1_basic_texturing.json";
    int size = 1024;
    int runs = 5;
    std::size_t sphere_triangles = 1'000'000;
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

// M rays/s of each trace mode, for rays generated per block (what the truth pays) or pre-generated (Embree alone).
void print_trace_row(const EmbreeScene& embree, const RayCamera& camera, const std::vector<TracedRay>* rays,
                     int runs) {
    const Camera& c = camera.camera;
    double count = double(c.width) * double(c.height);
    std::uint64_t hits = 0;
    for (TraceMode mode : trace_modes) {
        TraceOptions options{mode, 32};
        double ms = bench::median_ms(runs, [&] {
            hits = rays ? trace_rays(embree, *rays, c.width, c.height, options) : trace_primary(embree, camera, options);
        });
        fmt::print(" {:>9.2f}", count / ms / 1e3);
    }
    fmt::print(" {:>7.1f}\n", 100.0 * double(hits) / count);
}

// BVH build time, then M primary rays/s per trace mode.
void bench_bvh_config(const Scene& scene, const BvhConfig& config, const std::vector<TracedRay>& rays, int runs) {
    std::unique_ptr<EmbreeScene> embree;
    double build_ms = bench::median_ms(runs, [&] {
        embree.reset();
        embree = std::make_unique<EmbreeScene>(scene, config.options);
    });
    RayCamera camera = make_ray_camera(scene.camera);
    fmt::print("  {:<22} {:>9.1f} {:<10}", config.name, build_ms, "gen+trace");
    print_trace_row(*embree, camera, nullptr, runs);
    fmt::print("  {:<22} {:>9} {:<10}", "", "", "pre-gen");
    print_trace_row(*embree, camera, &rays, runs);
}

// Ray generation alone: every pixel's pixel_ray(), rounded to float and summed (no stores, no allocation).
void bench_ray_generation(const Scene& scene, int runs) {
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
}

void bench_render_truth(const Scene& scene, int runs) {
    EffectPlan plan = plan_effects(scene);
    RenderResult last;
    double ms = bench::median_ms(runs, [&] { last = render_truth(scene, plan); });
    std::string passes;
    for (const PassTime& p : last.passes) passes += fmt::format("  {} {:.1f}", p.name, p.ms);
    fmt::print("  render_truth     {:>8.1f} ms   (last run: total_ms {:.1f}:{})\n", ms, last.total_ms, passes);
}

void bench_render_raster(const Scene& scene, int runs) {
#if RT_BENCH_HAVE_RASTER
    EffectPlan plan = plan_effects(scene);
    RenderResult last;
    double ms = bench::median_ms(runs, [&] { last = render_raster(scene, plan); });
    std::string passes;
    for (const PassTime& p : last.passes) passes += fmt::format("  {} {:.1f}", p.name, p.ms);
    fmt::print("  render_raster    {:>8.1f} ms   (last run: total_ms {:.1f}:{})\n", ms, last.total_ms, passes);
#else
    // TODO(raster): time render_raster(scene, plan) here once raster/raster.h and target rt_raster exist
    // (bench/CMakeLists.txt then defines RT_BENCH_HAVE_RASTER; re-run CMake).
    (void)scene, (void)runs;
    fmt::print("  render_raster         n/a      (raster/raster.h not available when this was built)\n");
#endif
}

void bench_scene(const Scene& scene, const BenchOptions& options) {
    fmt::print("\n{}: {} triangles, {}x{}\n", scene.name, triangle_count(scene), scene.camera.width,
               scene.camera.height);
    fmt::print("  primary rays, no shading (M rays/s; gen+trace: rays generated per block, as the truth pays;\n"
               "  pre-gen: rays generated beforehand, Embree alone):\n");
    print_trace_header();
    std::vector<TracedRay> rays = generate_primary_rays(make_ray_camera(scene.camera));
    for (const BvhConfig& config : bvh_configs) bench_bvh_config(scene, config, rays, options.runs);
    bench_ray_generation(scene, options.runs);
    bench_render_truth(scene, options.runs);
    bench_render_raster(scene, options.runs);
}

int run(const BenchOptions& options) {
    fmt::print("rastertruth_bench: Embree {}, {} threads (TBB), median of {} runs after a warm-up\n",
               RTC_VERSION_STRING, tbb::this_task_arena::max_concurrency(), options.runs);
    double device_ms = bench::median_ms(options.runs, [] { EmbreeDevice device; });
    fmt::print("Embree device creation: {:.2f} ms (included in 'build ms' and in bvh_build)\n", device_ms);
    std::string reason;
    if (auto scene = bench::load_bench_scene(options.scene_path, options.size, reason))
        bench_scene(*scene, options);
    else
        fmt::print("\nscene {} skipped: {}\n", options.scene_path, reason);
    bench_scene(bench::sphere_scene(options.sphere_triangles, options.size), options);
    bench::bench_compare(options.runs);
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    BenchOptions options;
    CLI::App app{"rastertruth_bench: primary rays/s, BVH build and render times of the ground truth"};
    app.add_option("--scene", options.scene_path, "scene file to benchmark besides the sphere");
    app.add_option("--size", options.size, "image width and height in pixels")->check(CLI::PositiveNumber);
    app.add_option("--runs", options.runs, "timed runs per figure (median)")->check(CLI::PositiveNumber);
    app.add_option("--sphere-triangles", options.sphere_triangles, "triangles of the generated sphere");
    CLI11_PARSE(app, argc, argv);
    try {
        return run(options);
    } catch (const std::exception& e) {
        fmt::print(stderr, "rastertruth_bench: {}\n", e.what());
        return 1;
    }
}
