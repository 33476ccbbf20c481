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

#include "core/scene.h"

#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace rt {

// A perspective camera of the glTF scene, placed by its node (it looks down its local -z, up is local +y).
struct GltfCamera {
    glm::vec3 eye{0.0f};
    glm::vec3 forward{0.0f, 0.0f, -1.0f};  // unit, world space
    glm::vec3 up{0.0f, 1.0f, 0.0f};        // unit, world space
    float yfov_deg = 45.0f;                 // vertical field of view, degrees
    float znear = 0.1f;
    float zfar = 0.0f;                      // 0: infinite (absent in the file)
    float aspect = 0.0f;                    // width / height; 0: absent in the file
};

// A glTF file's content in the world space of its scene (node transforms applied).
struct GltfAsset {
    std::string path;
    std::vector<Mesh> meshes;          // one per primitive; Mesh::material indexes `materials`, -1 for none
    std::vector<Material> materials;   // Material::diffuse_texture indexes `textures`
    std::vector<Texture> textures;     // one per glTF image used as a base colour or (as stored) normal texture
    std::vector<Light> lights;         // one per node carrying a KHR_lights_punctual light
    std::optional<GltfCamera> camera;  // the first perspective camera in depth-first node order
};

GltfAsset load_gltf(const std::string& path);

} // namespace rt
