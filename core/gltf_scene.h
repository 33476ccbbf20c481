// A model file (glTF, OBJ) given directly as the scene: the equivalent scene document (docs/scene-format.md), so
// that defaults, --set overrides and validation work exactly as for a JSON scene file.
//   camera: the first perspective camera of the file (yfov -> fov_y_deg, znear, zfar; zfar absent ->
//           max(100 znear, twice the distance to the farthest corner of the bounds); aspectRatio -> width
//           512, height round(512 / aspect)); eye/up from its node, target on its view axis at the distance
//           of the scene's centre. Without one: the bounds framed from +z (fov 45 degrees, 512 x 512).
//   lights: its KHR_lights_punctual lights; without any, one point "headlight" at the eye whose intensity
//           gives irradiance 1 at the target.
//   objects: one object of type `object_type` ("gltf" or "obj") naming the file.
#pragma once

#include "core/gltf_load.h"

#include <nlohmann/json.hpp>

#include <string>

namespace rt {

// `file_name`: how the document refers to the file (relative to the file's own folder, i.e. its name).
// `format`: how the description names the file's format ("glTF", "OBJ").
nlohmann::json model_scene_document(const ModelAsset& asset, const std::string& file_name,
                                    const std::string& object_type, const std::string& format);

} // namespace rt
