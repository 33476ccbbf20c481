// The subcommands of `rastertruth`, one file each (app/cmd_*.cpp). Each registers itself on the CLI11 app and,
// when chosen, runs and stores its exit code (exit_codes.h) in `exit_code`. Errors are thrown, not printed:
// cli.cpp turns them into a message and a code.
#pragma once

#include "core/scene.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

namespace rt {

void add_run_command(CLI::App& app, int& exit_code);
void add_render_command(CLI::App& app, int& exit_code);
void add_compare_command(CLI::App& app, int& exit_code);
void add_scenes_command(CLI::App& app, int& exit_code);
void add_check_command(CLI::App& app, int& exit_code);
void add_sweep_command(CLI::App& app, int& exit_code);
void add_sweep_merge_command(CLI::App& app, int& exit_code);
void add_figures_command(CLI::App& app, int& exit_code);
void add_schema_command(CLI::App& app, int& exit_code);

// Rejects an empty path ("-o ''" would silently mean the current folder or a default).
inline CLI::Validator non_empty_path() {
    return CLI::Validator([](std::string& s) { return s.empty() ? std::string("must not be empty") : std::string(); },
                          "PATH", "non-empty");
}

// Options shared by the subcommands that load a scene.
struct SceneOptions {
    std::string scene;               // path or built-in scene name
    std::vector<std::string> sets;   // --set key=value, in order
    int threads = 0;                 // 0: all cores
};

// Adds --set and --threads to a subcommand.
void add_scene_options(CLI::App& cmd, SceneOptions& options);

// Adds --repeat N (N >= 1): timed runs of each renderer after one warm-up (core/timing.h repeat_render).
void add_repeat_option(CLI::App& cmd, int& repeat);

// Adds --heatmap-scale linear|log: the error map's scale (compare/heatmap.h; log over [1e-4, 1]).
void add_heatmap_scale_option(CLI::App& cmd, HeatmapScale& scale);

} // namespace rt
