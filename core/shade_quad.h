// shade() (shading.h, chapter 14's Blinn-Phong with 15.1's texturing) of the four fragments of a raster 2x2 quad at
// once: the texture's level of detail found once from the derivatives the quad's pixels share, the four texture
// lookups batched (texture_quad.h) and the lighting in 4-lane vectors. Each lane does shade()'s float
// operations in the same order, so every colour is shade()'s to the bit.
#pragma once

#include "core/scene.h"
#include "core/shading.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <span>

namespace rt {

// Four surface points of one material with one texture footprint (a quad's), read where they are stored (a
// fragment batch's consecutive entries): position[0..3], normal[0..3] and uv[0..3]. Spaces and units are
// SurfacePoint's (shading.h): world-space positions and unit normals facing the viewer, texture-space uv and its
// derivatives per pixel step.
struct SurfaceQuad {
    const glm::vec3* position = nullptr;
    const glm::vec3* normal = nullptr;
    const glm::vec2* uv = nullptr;
    glm::vec2 duv_dx{0.0f};
    glm::vec2 duv_dy{0.0f};
    int material = 0;
};

// out[k] = shade(scene, point k, eye, its light visibilities) without projector light. light_visibility holds one
// factor in [0, 1] per scene light and point, point k's at [k * lights, (k + 1) * lights), or is empty (every light
// visible).
void shade_quad(const Scene& scene, const SurfaceQuad& q, glm::vec3 eye, std::span<const float> light_visibility,
                glm::vec3 (&out)[4]);

// shade_quad() of two quads a and b of one material (a.material == b.material), to the bit: out_a[k] for a's point
// k, out_b[k] for b's. light_visibility holds a's factors as shade_quad() reads them, then b's (b's point k's at
// (4 + k) * lights), or is empty. Where the CPU has AVX2 and max_lanes >= 8, the lighting of both quads goes in 8
// lanes (two quads a vector, as llvmpipe's 8-wide fragment code); max_lanes 4 calls shade_quad() twice (the tests
// compare the two).
void shade_quad_pair(const Scene& scene, const SurfaceQuad& a, const SurfaceQuad& b, glm::vec3 eye,
                     std::span<const float> light_visibility, glm::vec3 (&out_a)[4], glm::vec3 (&out_b)[4],
                     int max_lanes = 8);

// out[k] = shade(scene, *points[k], eye, its light visibilities) without projector light, for four points of one
// material seen from one eye, each with its own uv, footprint and lod (the truth's hits): the four texture lookups
// batched (texture_quad.h sample_four) and the lighting in 4-lane vectors, to the bit. light_visibility as for
// shade_quad().
void shade_points(const Scene& scene, const SurfacePoint* const (&points)[4], glm::vec3 eye,
                  std::span<const float> light_visibility, glm::vec3 (&out)[4]);

// The same for four points each seen from its own eye (the hits of reflected rays, each seen from the mirror point
// its ray left), with projector light (15.4) where `projected` is not empty: out[k] = shade(scene, *points[k],
// eyes[k], its light visibilities, its projected texels), to the bit, point k's texels being projected[k * n, (k + 1)
// * n) with n = projected.size() / 4.
void shade_points(const Scene& scene, const SurfacePoint* const (&points)[4], const glm::vec3 (&eyes)[4],
                  std::span<const float> light_visibility, glm::vec3 (&out)[4],
                  std::span<const glm::vec3> projected = {});

} // namespace rt
