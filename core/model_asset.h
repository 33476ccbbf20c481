// What a model file (glTF 2.0, Wavefront OBJ) holds, as this project's plain data: meshes, their materials and
// textures, and the lights and camera the format can carry. A scene object of type gltf or obj adds its meshes;
// a model file given as the whole scene also supplies the camera and lights (core/gltf_scene.h).
#pragma once

#include "core/scene.h"

#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace rt {

// A perspective camera of a model file (glTF), placed by its node (it looks down its local -z, up is local +y).
struct ModelCamera {
    glm::vec3 eye{0.0f};
    glm::vec3 forward{0.0f, 0.0f, -1.0f};  // unit, world space
    glm::vec3 up{0.0f, 1.0f, 0.0f};        // unit, world space
    float yfov_deg = 45.0f;                 // vertical field of view, degrees
    float znear = 0.1f;
    float zfar = 0.0f;                      // 0: infinite (absent in the file)
    float aspect = 0.0f;                    // width / height; 0: absent in the file
};

// A model file's content (glTF: core/gltf_load.h; OBJ: core/obj_load.h) in the world space of its scene (node
// transforms applied).
struct ModelAsset {
    std::string path;
    std::vector<Mesh> meshes;          // one per primitive; Mesh::material indexes `materials`, -1 for none
    std::vector<Material> materials;   // Material::diffuse_texture indexes `textures`
    std::vector<Texture> textures;     // one per glTF image used as a base colour or (as stored) normal texture
    std::vector<Light> lights;         // one per node carrying a KHR_lights_punctual light
    std::optional<ModelCamera> camera;  // the first perspective camera in depth-first node order
};

} // namespace rt
