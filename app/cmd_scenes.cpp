// `rastertruth scenes`: the built-in scenes, one line each.
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/scene_library.h"

#include <fmt/format.h>

namespace rt {

void add_scenes_command(CLI::App& app, int& exit_code) {
    CLI::App* cmd = app.add_subcommand("scenes", "List the built-in scenes");
    cmd->callback([&exit_code] {
        for (const SceneEntry& s : list_scenes())
            fmt::print("{:<32} {}{}\n", s.name, s.description, s.name == default_scene_name ? " (default)" : "");
        exit_code = exit_code::pass;
    });
}

} // namespace rt
