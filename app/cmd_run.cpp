// `rastertruth run [SCENE] [-o DIR] [--set k=v]...`: load, plan, render both, compare, report.
#include "app/commands.h"
#include "app/comparison.h"
#include "app/exit_codes.h"
#include "app/progress.h"
#include "app/report_json.h"
#include "app/run_outputs.h"
#include "app/scene_library.h"
#include "app/scene_options.h"
#include "app/threads.h"

#include <fmt/format.h>

#include <filesystem>

namespace rt {

namespace {

struct RunOptions {
    SceneOptions scene;
    std::string out_dir;  // default: out/<scene name>
};

void print_plan(const EffectPlan& plan) {
    std::vector<std::string> names = plan.names();
    fmt::print("effects: {}\n", names.empty() ? "(none)" : fmt::format("{}", fmt::join(names, ", ")));
}

void print_summary(const Comparison& c, const std::string& html) {
    const Metrics& m = c.metrics;
    fmt::print("raster: {:.1f} ms   truth: {:.1f} ms\n", c.raster.total_ms, c.truth.total_ms);
    fmt::print("error (truth vs raster, RGB): mae {:.6g}  rmse {:.6g}  psnr {:.2f} dB  max {:.4g} at ({}, {})  "
               "over {:g}: {:.2f}%\n",
               m.mae, m.rmse, m.psnr, m.max, m.max_x, m.max_y, m.threshold, m.percent_over);
    fmt::print("error map: {} scale 0 .. {:g}\n", c.heatmap_map, c.heatmap_max);
    fmt::print("report: {}\n", html);
}

int run(const RunOptions& o) {
    ThreadLimit limit(o.scene.threads);
    Scene scene = load_scene_from_options(o.scene);
    std::string dir = o.out_dir.empty() ? (std::filesystem::path("out") / scene.name).string() : o.out_dir;
    fmt::print("scene: {} ({} x {}, {} triangles)\n", scene.name, scene.camera.width, scene.camera.height,
               triangle_count(scene));
    Comparison c;
    {
        ProgressLine progress;
        c = run_comparison(scene, [&](const std::string& stage) { progress.stage(stage); });
    }
    print_plan(c.plan);
    nlohmann::json report = report_json(scene, c, RunInfo{o.scene.sets, limit.threads()});
    print_summary(c, write_run_outputs(dir, c, report));
    return exit_code::pass;
}

} // namespace

void add_run_command(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<RunOptions>();
    options->scene.scene = default_scene_name;
    CLI::App* cmd = app.add_subcommand("run", "Render SCENE with both renderers, compare them, write the report");
    cmd->add_option("scene", options->scene.scene, "Scene file (JSON or glTF) or built-in scene name")
        ->capture_default_str();
    cmd->add_option("-o,--out", options->out_dir, "Output folder (default: out/<scene name>)");
    add_scene_options(*cmd, options->scene);
    cmd->callback([options, &exit_code] { exit_code = run(*options); });
}

} // namespace rt
