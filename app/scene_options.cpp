#include "app/scene_options.h"

#include "app/scene_library.h"
#include "core/scene_load.h"

namespace rt {

void add_scene_options(CLI::App& cmd, SceneOptions& options) {
    cmd.add_option("--set", options.sets, "Override a scene parameter, KEY=VALUE (repeatable), e.g. camera.width=256")
        ->expected(1)
        ->take_all();
    cmd.add_option("--threads", options.threads, "Worker threads (0: all cores); results do not depend on it")
        ->capture_default_str();
}

void add_repeat_option(CLI::App& cmd, int& repeat) {
    cmd.add_option("--repeat", repeat, "Timed runs of each renderer after one warm-up; reports keep every time, "
                                       "the median and the quartiles (docs/report.md)")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
}

void add_heatmap_scale_option(CLI::App& cmd, HeatmapScale& scale) {
    const std::map<std::string, HeatmapScale> names{{"linear", HeatmapScale::linear}, {"log", HeatmapScale::log}};
    cmd.add_option("--heatmap-scale", scale, "Error map scale: linear (0 .. heatmap max) or log (1e-4 .. 1)")
        ->transform(CLI::CheckedTransformer(names, CLI::ignore_case))
        ->capture_default_str();
}

Scene load_scene_from_options(const SceneOptions& options) {
    std::vector<Override> overrides;
    for (const std::string& s : options.sets) overrides.push_back(parse_override(s));
    return load_scene(resolve_scene(options.scene), overrides);
}

} // namespace rt
