// The truth-cache rule (docs/sweep.md): which of a scene's resolved parameters the ground truth depends on.
// A sweep renders the truth once per distinct truth configuration and reuses it for every point that shares it.
//
// Rule: every key of the resolved scene document affects the truth, except
//   - everything under `raster.` (the rasterizer's own settings),
//   - everything under `compare.` (it changes the metrics, not the rendered image), and
//   - each technique's raster-only parameters, listed by raster_only_keys() (e.g. a shadow map's size).
// Material keys such as `materials.N.filter` DO affect the truth: both renderers sample textures with the same
// sampler, the truth at the exact hit with its ray-differential footprint.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rt {

// Dotted key paths, '*' standing for any array index or object key ("lights.*.shadow"), of the parameters only
// the rasterizer reads: the effect table's raster_only_keys (core/effects.h), then "effects".
const std::vector<std::string>& raster_only_keys();

// True when a change of `key_path` (dotted, e.g. "raster.interpolation") can change the truth image.
bool affects_truth(const std::string& key_path);

// The resolved document with every key that does not affect the truth removed, serialized: equal strings
// mean the same truth image.
std::string truth_config_key(const nlohmann::json& resolved);

} // namespace rt
