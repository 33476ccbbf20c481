// The built-in scenes: the JSON files of scenes/, found without the user having to say where.
// Search order: $RASTERTRUTH_SCENES, then scenes/ of the source tree the binary was built from.
#pragma once

#include <string>
#include <vector>

namespace rt {

struct SceneEntry {
    std::string name;         // file stem, e.g. "fig15_1_basic_texturing"
    std::string path;         // absolute path of the JSON file
    std::string description;  // the scene's "description" key, or "" when it has none
};

// The scene `run` and `sweep` use without SCENE: reflection mapping with the cube near the mirror, the one that
// shows Figure 15.9's single-viewpoint error best.
inline constexpr const char* default_scene_name = "fig15_8_moved_cube";

std::string scenes_directory();
std::vector<SceneEntry> list_scenes();

// A path that exists is returned as is; otherwise a built-in scene's name resolves to its file.
// Throws InputError when neither exists.
std::string resolve_scene(const std::string& name_or_path);

} // namespace rt
