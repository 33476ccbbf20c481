// Vertex stage (chapter 13 / 15.1): each mesh vertex becomes a clip-space position; its varyings (world
// position, normal, uv) are the mesh's own and are read from the mesh where needed.
#pragma once

#include "core/scene.h"
#include "raster/setup.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace rt::raster {

// A vertex after the vertex stage: gl_Position and the varyings, all of which are interpolated linearly in
// clip space by the clipper (and perspective-correctly, or affinely, in screen space by the rasterizer).
struct ClipVertex {
    glm::vec4 clip{0.0f};    // clip space (GL: inside when -w <= x, y, z <= w)
    glm::vec3 world{0.0f};   // world-space position
    glm::vec3 normal{0.0f};  // world-space normal, not normalised; zero when the mesh has no normals
    glm::vec2 uv{0.0f};      // texture space (core/texture.h)
    glm::vec4 tangent{0.0f}; // world-space tangent and handedness (15.2); zero when the mesh has none
};

// Linear interpolation of every component: a + t (b - a).
ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, float t);

// Mesh vertex i with its clip-space position.
ClipVertex mesh_vertex(const Mesh& mesh, std::uint32_t i, const glm::vec4& clip);

// Set in TransformedVertices::outcode for a vertex inside the view volume that cannot be projected (w = 0).
constexpr std::uint8_t unprojectable = 1u << 7;

// Clip-space positions of all vertices of all meshes, meshes concatenated in scene order (mesh_base[m] is the
// slot of mesh m's first vertex), with each vertex's outcode (clip.h) and, when that is 0, its window position,
// computed once for all the triangles that share it.
struct TransformedVertices {
    std::vector<glm::vec4> clip;
    std::vector<std::uint8_t> outcode;
    std::vector<WindowVertex> window;
    std::vector<std::uint32_t> mesh_base;
};

// Runs the vertex stage over the scene for an image of width x height pixels (in parallel; the result does not
// depend on the thread count). The meshes of `hidden_object` (View::hidden_object, -1 for none), which the view
// does not draw, get no slots: their mesh_base is the next mesh's.
TransformedVertices transform_vertices(const Scene& scene, const glm::mat4& view_projection, int width, int height,
                                       int hidden_object = -1);

} // namespace rt::raster
