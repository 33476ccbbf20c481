// `rastertruth sweep SCENE --vary KEY=V1,V2,... [--vary ...] [--repeat N] [--shard I/N] [-o DIR]`: what accuracy
// costs in time over the cartesian product of the varied values (docs/sweep.md).
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/scene_library.h"
#include "app/sweep/sweep_outputs.h"
#include "app/sweep/sweep_run.h"
#include "app/threads.h"
#include "core/scene_load.h"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

namespace rt {

namespace {

struct SweepOptions {
    SceneOptions scene;
    std::vector<std::string> vary;  // --vary KEY=V1,V2,...
    int repeat = default_repeat;
    std::string renderer = "raster";
    std::string shard = "0/1";
    bool attribute = false;
    std::string out_dir;  // default: out/sweep-<scene name>
};

SweepSpec spec_of(const SweepOptions& o) {
    SweepSpec spec;
    spec.scene = o.scene.scene;
    spec.sets = o.scene.sets;
    for (const std::string& v : o.vary) spec.vary.push_back(parse_vary(v));
    spec.repeat = o.repeat;
    spec.shard = parse_shard(o.shard);
    spec.renderer = o.renderer;
    spec.attribute = o.attribute;
    return spec;
}

// "[sweep] point 3/6 (nearest, affine): raster 12.3 ms; about 8 s left" on stderr (gl's time named gl).
void print_progress(const std::string& renderer, int done, int total, const SweepRow& row, double elapsed_s) {
    double left_s = elapsed_s / done * (total - done);
    std::fprintf(stderr, "%s", fmt::format("[sweep] point {}/{} ({}): {} {:.3g} ms, truth {:.3g} ms; about {:.0f} s left\n",
                                           done, total, fmt::join(row.values, ", "), renderer, row.raster.total.median,
                                           row.truth.total.median, left_s).c_str());
}

std::string default_dir(const SweepSpec& spec) {
    return (std::filesystem::path("out") / ("sweep-" + std::filesystem::path(spec.scene).stem().string())).string();
}

int run(const SweepOptions& o) {
    ThreadLimit limit(o.scene.threads);
    SweepSpec spec = spec_of(o);
    SweepTable table = run_sweep(spec, [&](int done, int total, const SweepRow& row, double elapsed_s) {
        print_progress(spec.renderer, done, total, row, elapsed_s);
    });
    std::string dir = o.out_dir.empty() ? default_dir(spec) : o.out_dir;
    nlohmann::json extra = sweep_extra_json(table, limit.threads());
    extra["renderer"] = spec.renderer;
    std::string html = write_sweep_outputs(dir, table, extra);
    fmt::print("sweep: {} of {} points, {} truth configuration(s)\nreport: {}\n", table.rows.size(), table.points_total,
               table.truth_configs, html);
    return exit_code::pass;
}

} // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<SweepOptions>();
    o->scene.scene = default_scene_name;
    CLI::App* cmd = app.add_subcommand("sweep", "Render SCENE over the product of --vary values: error against time");
    cmd->add_option("scene", o->scene.scene, "Scene file (JSON or glTF) or built-in scene name")->capture_default_str();
    cmd->add_option("--vary", o->vary, "KEY=V1,V2,...: a key and its values (repeatable; the product is swept)")
        ->expected(1)
        ->take_all()
        ->required();
    cmd->add_flag("--attribute", o->attribute,
                  "Also split each point's error per effect (columns attribution.<effect>.alone.*, "
                  ".removed_by_exact.*, attribution.remainder.*; see run --attribute)");
    cmd->add_option("--repeat", o->repeat,
                    "Timed renders per point (raster) and per truth configuration, after one warm-up; sweep.json "
                    "keeps every time, sweep.csv the median and quartiles")
        ->capture_default_str();
    cmd->add_option("--shard", o->shard, "I/N: run only the points p with p % N == I (0 <= I < N)")->capture_default_str();
    cmd->add_option("-o,--out", o->out_dir, "Output folder (default: out/sweep-<scene>)")->check(non_empty_path());
    cmd->add_option("--renderer", o->renderer, "The approximation swept against the truth (its time columns are named after it: raster.*, gl.*)")
        ->check(CLI::IsMember({"raster", "gl"}))
        ->capture_default_str();
    add_scene_options(*cmd, o->scene);
    cmd->callback([o, &exit_code] { exit_code = run(*o); });
}

} // namespace rt
