// Normal mapping (section 15.2), the part both renderers share: decoding a normal-map texel and turning the
// interpolated normal into the mapped one. The raster calls it per fragment (raster/fragment.cpp), the truth
// per hit (raytrace/hit.cpp), so a normal-mapped glTF renders the same in both.
//
// Decoding (glTF 2.0 material.normalTexture, OpenGL convention): the texel's rgb in [0,1], read as stored
// (no sRGB decoding), gives n = 2 rgb - 1; n.xy *= scale; n is renormalised. Its frame:
//   tangent space: x along T (dP/du), y along B = cross(N, T) * w (the image's "up"), z along N;
//   object space:  the mesh's object space, taken to world space by Mesh::object_normal_matrix.
// A texel that decodes to (nearly) the zero vector, e.g. (0.5, 0.5, 0.5), carries no direction: the
// interpolated (geometric) normal is kept. A zero, non-finite or normal-parallel tangent is replaced by an
// arbitrary one perpendicular to the normal, so the result is always a finite unit vector.
#pragma once

#include "core/scene.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace rt {

// 2 rgb - 1 with xy scaled by `scale`, normalised; the zero vector when its length is below 1e-6 (or not finite).
glm::vec3 decode_normal(glm::vec3 rgb, float scale);

// The tangent-space vector `m` (decode_normal's result) in world space, on the frame of the unit normal n and
// the tangent t (xyz, handedness w; w = 0 counts as +1). Returns n when m is the zero vector.
glm::vec3 tangent_to_world(glm::vec3 n, glm::vec4 t, glm::vec3 m);

// True when the mesh's material has a normal map the mesh can use (a normal texture and uvs). Inline: the truth
// asks it at every hit.
inline bool is_normal_mapped(const Scene& scene, const Mesh& mesh) {
    return scene.materials[std::size_t(mesh.material)].normal_texture >= 0 && !mesh.uvs.empty();
}

// What a renderer knows at the visible point, before normal mapping (world space).
struct NormalMapInput {
    glm::vec3 normal{0.0f, 0.0f, 1.0f};  // the interpolated unit normal, NOT yet turned towards the viewer
    glm::vec4 tangent{0.0f};             // the interpolated tangent (not normalised); zero when the mesh has none
    glm::vec2 uv{0.0f};
    glm::vec2 duv_dx{0.0f}, duv_dy{0.0f};  // the texture footprint, for the lookup's level of detail
};

// The normal-mapped unit normal of `mesh` at the point (its material's normal texture sampled with its
// normal_sampler at the footprint's lod); `in.normal` itself when the mesh is not normal-mapped.
glm::vec3 mapped_normal(const Scene& scene, const Mesh& mesh, const NormalMapInput& in);

} // namespace rt
