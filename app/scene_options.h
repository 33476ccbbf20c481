// Loading the scene a subcommand was given, with its --set overrides.
#pragma once

#include "app/commands.h"
#include "core/scene.h"

namespace rt {

Scene load_scene_from_options(const SceneOptions& options);

} // namespace rt
