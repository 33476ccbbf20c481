// The resolved scene document (scene_schema.h) -> Scene: textures baked or read, materials linked by index,
// built-in shapes tessellated and glTF and OBJ files loaded, all transformed to world space.
#pragma once

#include "core/model_asset.h"
#include "core/scene.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>

namespace rt {

// Where the document came from: relative file names resolve against `folder`.
struct SceneSource {
    std::filesystem::path folder;
    std::map<std::string, ModelAsset> model_cache;  // glTF and OBJ files already loaded, by normalised absolute path
};

// Builds the scene from a document that resolve_scene_document() accepted. Problems of the document itself
// (a texture, glTF or OBJ file missing or unreadable) throw KeyError at the key naming the file; problems inside
// a glTF or OBJ file throw InputError naming that file.
Scene build_scene(const nlohmann::json& doc, SceneSource& source);

// The name of the material given to objects without one (light grey, as Material's defaults).
inline constexpr const char* default_material_name = "(default)";

} // namespace rt
