// glTF 2.0 files (ASCII .gltf and binary .glb) through tinygltf, turned into this project's plain data.
//
// What is read: the default scene's node hierarchy (node matrix or TRS), triangle primitives (mode 4; strips
// and fans are converted; points and lines are rejected), POSITION, NORMAL (flat normals when absent, as glTF
// asks), TEXCOORD_0; materials' pbrMetallicRoughness.baseColorFactor (rgb, linear) -> diffuse,
// baseColorTexture -> diffuse_texture (8/16-bit images decoded from sRGB), its sampler's wrapS/wrapT/minFilter
// -> Sampler, doubleSided; normalTexture (read as stored, no sRGB decoding) with its sampler and scale ->
// normal_texture (15.2), TANGENT (ignored without NORMAL, as glTF asks); the first perspective camera met
// walking the scene; KHR_lights_punctual lights. Everything else (PBR metal/roughness, occlusion, skins, morph
// targets, animations, TEXCOORD_1) is ignored for now.
// Accessors are checked to lie within their buffer views and buffers, indices within the vertex count; any
// problem throws InputError naming the glTF file, the glTF key path ("meshes.0.primitives.0.indices") and,
// for .gltf files, the line.
#pragma once

#include "core/model_asset.h"

#include <string>

namespace rt {

ModelAsset load_gltf(const std::string& path);

} // namespace rt
