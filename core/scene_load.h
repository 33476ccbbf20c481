// Loading a scene: a JSON scene file (docs/scene-format.md), which may reference glTF 2.0 meshes, or a glTF
// file given directly (its camera and KHR_lights_punctual lights become the scene's).
// `--set key=value` overrides are applied to the document before it is validated, so every parameter can be
// changed from the command line. Any problem with the input throws InputError (exit code 4) naming the file,
// the key path and, where known, the line.
#pragma once

#include "core/scene.h"

#include <string>
#include <vector>

namespace rt {

struct Override {
    std::string key_path;  // dotted, array elements by index: "camera.width", "objects.0.material"
    std::string value;     // parsed as JSON when it parses (numbers, true, [1,2,3]), else taken as a string
};

// Parses "key=value"; throws InputError for text without '='.
Override parse_override(const std::string& text);

Scene load_scene(const std::string& path, const std::vector<Override>& overrides = {});

} // namespace rt
