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

Scene load_scene_from_options(const SceneOptions& options) {
    std::vector<Override> overrides;
    for (const std::string& s : options.sets) overrides.push_back(parse_override(s));
    return load_scene(resolve_scene(options.scene), overrides);
}

} // namespace rt
