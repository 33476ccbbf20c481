// Loading an environment map (15.3) from the scene document's `environment` section (docs/scene-format.md):
// OpenEXR's one-strip cube layout, six face images, or a latitude-longitude image resampled to a cube.
#pragma once

#include "core/cubemap.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace rt {

// Builds the Environment from a resolved `environment` section; relative file names resolve against `folder`.
// Unreadable files, unknown layouts and mismatched sizes throw KeyError at the key at fault
// ("environment.image", "environment.faces.3", "environment.layout", "environment.size").
Environment load_environment(const nlohmann::json& section, const std::filesystem::path& folder);

// Which layout an image of `width` x `height` with OpenImageIO's "textureformat" attribute has, for
// layout "auto": "cube" (OpenEXR's strip, "CubeFace Environment" or height = 6 width), "latlong"
// ("LatLong Environment" or width = 2 height), or "" when it cannot tell.
std::string environment_layout(int width, int height, const std::string& texture_format);

} // namespace rt
