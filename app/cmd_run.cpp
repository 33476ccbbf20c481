// `rastertruth run [SCENE] [-o DIR] [--set k=v]... [--fail M=V]... [--warn M=V]... [--repeat N]
// [--reference pixel_centre|supersampled]`: load, plan, render both (each warmed up once, then timed N times),
// compare, report; with a supersampled reference (app/reference.h) also the total error and aliasing. --fail and
// --warn take metric thresholds and the gates that need no baseline (app/gates.h: time.R.P=MS, attribution.*,
// total_error.*). Exit 0, or idiff's 1 (a warn threshold or gate exceeded) / 2 (a fail one, or NaN / Inf pixels).
#include "app/commands.h"
#include "app/attribution.h"
#include "app/comparison.h"
#include "app/exit_codes.h"
#include "app/gl_renderer.h"
#include "app/gates.h"
#include "app/gl_run.h"
#include "app/metric_flags.h"
#include "app/progress.h"
#include "app/reference.h"
#include "app/report_json.h"
#include "app/run_outputs.h"
#include "app/scene_library.h"
#include "app/scene_options.h"
#include "app/threads.h"
#include "app/threshold_options.h"
#include "app/timing_json.h"
#include "compare/heatmap.h"

#include <fmt/format.h>

#include <filesystem>

namespace rt {

namespace {

struct RunOptions {
    SceneOptions scene;
    std::string out_dir;  // default: out/<scene name>
    MetricFlags metrics;
    ThresholdOptions thresholds;
    std::vector<std::string> renderers{"raster"};
    std::string gl_device = "auto";
    int repeat = default_repeat;
    bool attribute = false;  // --attribute: each effect's share of the error (app/attribution.h)
    std::string reference;   // --reference: "" (as the scene says), pixel_centre or supersampled (app/reference.h)
    HeatmapScale heatmap_scale = HeatmapScale::linear;  // --heatmap-scale
};

void print_plan(const EffectPlan& plan) {
    std::vector<std::string> names = plan.names();
    fmt::print("effects: {}\n", names.empty() ? "(none)" : fmt::format("{}", fmt::join(names, ", ")));
}

void print_summary(const Comparison& c, const nlohmann::json& all, const std::string& html) {
    const Metrics& m = c.metrics;
    fmt::print("raster: {}\ntruth: {}\n", spread_text(c.raster_timing.total), spread_text(c.truth_timing.total));
    fmt::print("error (truth vs raster, RGB): mae {:.6g}  rmse {:.6g}  psnr {:.2f} dB  max {:.4g} at ({}, {})  "
               "over {:g}: {:.2f}%\n",
               m.mae, m.rmse, m.psnr, m.max, m.max_x, m.max_y, m.threshold, m.percent_over);
    if (all.contains("ssim") && all["ssim"].is_number()) fmt::print("ssim {:.4f}", all["ssim"].get<double>());
    if (all.contains("flip_mean")) fmt::print("   flip mean {:.4f}  max {:.4f}", all["flip_mean"].get<double>(), all["flip_max"].get<double>());
    if (all.contains("shift_mean")) fmt::print("   shift-tolerant (r = {}) max {:.4g}", all["shift_radius"].get<int>(), all["shift_max"].get<double>());
    if (c.heatmap_scale == HeatmapScale::log)
        fmt::print("\nerror map: {} log scale {:g} .. {:g}\n", c.heatmap_map, heatmap_log_min, heatmap_log_max);
    else
        fmt::print("\nerror map: {} scale 0 .. {:g}\n", c.heatmap_map, c.heatmap_max);
    fmt::print("report: {}\n", html);
}

// One line per attributed effect: its error alone and what making it exact removes (RMSE, all pixels).
// The thresholds among --fail / --warn; the gates go to `gates`.
std::vector<Threshold> thresholds_and_gates(const ThresholdOptions& options, std::vector<Gate>& gates) {
    GatesAndThresholds split = split_gates(options.fail, options.warn);
    ThresholdOptions metric_only = options;
    metric_only.fail = std::move(split.fail);
    metric_only.warn = std::move(split.warn);
    gates = std::move(split.gates);
    return thresholds_from(metric_only, mask_names());
}

int run(const RunOptions& o) {
    std::vector<Gate> gates;
    const std::vector<Threshold> thresholds = thresholds_and_gates(o.thresholds, gates);
    const bool gl = wants_gl(o.renderers);
    if (gl) gl_info(o.gl_device);  // no EGL display: exit 4 before anything is rendered
    ThreadLimit limit(o.scene.threads);
    Scene scene = load_scene_from_options(o.scene);
    scene.compare.heatmap_scale = o.heatmap_scale;
    apply_reference_option(scene, o.reference);
    require_gate_sources(gates, GateSources{false, o.attribute, wants_supersampled(scene)}, scene.source_path);
    std::string dir = o.out_dir.empty() ? (std::filesystem::path("out") / scene.name).string() : o.out_dir;
    fmt::print("scene: {} ({} x {}, {} triangles)\n", scene.name, scene.camera.width, scene.camera.height,
               triangle_count(scene));
    Comparison c;
    ReferenceRun reference;
    {
        ProgressLine progress;
        auto on_stage = [&](const std::string& stage) { progress.stage(stage); };
        c = run_comparison(scene, on_stage, metric_options(o.metrics), o.repeat);
        if (wants_supersampled(scene)) reference = run_reference(scene, c, o.repeat, on_stage);
    }
    print_plan(c.plan);
    nlohmann::json report = report_json(scene, c, RunInfo{o.scene.sets, limit.threads()});
    if (wants_supersampled(scene)) add_reference_json(c, reference, report);
    Attribution a;
    if (o.attribute) {
        {
            ProgressLine progress;
            a = run_attribution(scene, c, o.repeat, [&](const std::string& stage) { progress.stage(stage); });
        }
        report["attribution"] = attribution_json(c, a);
        fmt::print("{}", attribution_lines(report["attribution"], ""));
    }
    if (gl) add_gl_run(scene, c, o.gl_device, o.repeat, dir, report);
    const Verdict verdict = evaluate_thresholds(thresholds, report["metrics"]);
    std::vector<GateResult> gate_results;
    for (const Gate& g : gates) gate_results.push_back(evaluate_gate(g, GateInputs{&report, nullptr, nullptr}));
    report["check"] = check_json(verdict, gate_results);
    const std::string html =
        write_run_outputs(dir, c, report, {o.attribute ? &a : nullptr, &scene, wants_supersampled(scene) ? &reference : nullptr});
    print_summary(c, report["metrics"]["all"], html);
    fmt::print("{}", reference_lines(report));
    if (gl) print_gl_summary(report);
    const int exit_code = report["check"]["exit_code"].get<int>();
    std::string lines;
    for (const GateResult& g : gate_results) lines += "  " + gate_line(g);
    print_verdict(verdict, lines, exit_code);
    return exit_code;
}

} // namespace

void add_run_command(CLI::App& app, int& exit_code) {
    auto options = std::make_shared<RunOptions>();
    options->scene.scene = default_scene_name;
    CLI::App* cmd = app.add_subcommand("run", "Render SCENE with both renderers, compare them, write the report");
    cmd->add_option("scene", options->scene.scene, "Scene file (JSON or glTF) or built-in scene name")
        ->capture_default_str();
    cmd->add_option("-o,--out", options->out_dir, "Output folder (default: out/<scene name>)")->check(non_empty_path());
    cmd->add_option("--renderers", options->renderers, "Approximations to compare with the truth: raster, gl")
        ->delimiter(',')
        ->capture_default_str();
    add_gl_device_option(*cmd, options->gl_device);
    add_scene_options(*cmd, options->scene);
    add_metric_flags(*cmd, options->metrics);
    add_threshold_options(*cmd, options->thresholds);
    cmd->get_option("--fail")->description(
        "Fail (exit 2) when KEY=VALUE is exceeded: METRIC, masks.NAME.METRIC or masks.NAME?.METRIC, or a gate that "
        "needs no baseline: time.RENDERER.PASS=MS, attribution.EFFECT.alone|removed_by_exact.METRIC (with "
        "--attribute), total_error.METRIC (with a supersampled reference); docs/ci.md");
    add_repeat_option(*cmd, options->repeat);
    cmd->add_flag("--attribute", options->attribute,
                  "Also split the error between the effects: each one alone approximated, each one alone exact "
                  "(report.json \"attribution\")");
    cmd->add_option("--reference", options->reference,
                    "What the raster is also compared with: pixel_centre (the truth alone) or supersampled (the "
                    "anti-aliased truth, truth.samples_per_pixel or " + std::to_string(default_reference_spp) +
                    "; report.json \"total_error\" and \"aliasing\")")
        ->check(CLI::IsMember({"pixel_centre", "supersampled"}));
    add_heatmap_scale_option(*cmd, options->heatmap_scale);
    cmd->callback([options, &exit_code] { exit_code = run(*options); });
}

} // namespace rt
