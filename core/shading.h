// Chapter 14's shading, shared by both renderers so that their difference is only the approximation's.
//   colour = ambient * k_d  +  sum over lights of  visibility * E * ( k_d max(0, n.l) + k_s max(0, n.h)^s [n.l > 0] )
// with k_d = material diffuse times the texture at uv, E = intensity * colour / distance^2 (linear RGB),
// h the half vector of l and v (Blinn-Phong). All vectors in world space, unit length.
// Projectors (15.4) add, per projector j, the diffuse term of a point light at the projector's position:
//   + k_d max(0, n.l_j) intensity_j / d_j^2 * projected_j
// where projected_j is the projector image's linear RGB that reaches the point (core/projector.h), found by each
// renderer's own technique (interpolated varying, or exact point and visibility ray); no specular term.
#pragma once

#include "core/effect_kind.h"
#include "core/scene.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace rt {

// What a renderer found at one pixel: the visible surface point and its texture footprint.
struct SurfacePoint {
    glm::vec3 position{0.0f};  // world space
    glm::vec3 normal{0.0f, 0.0f, 1.0f};  // unit shading normal, world space, already facing the viewer
    glm::vec2 uv{0.0f};        // texture space (texture.h)
    glm::vec2 duv_dx{0.0f};    // derivative of uv per pixel step in x (raster: 2x2 quads; truth: ray differentials)
    glm::vec2 duv_dy{0.0f};    // derivative of uv per pixel step in y
    int material = 0;
    int object_id = 0;
    bool footprint_mean = false;  // the truth's truth.texture_filter = reference: the texture's mean over the
                                  // footprint (core/texture_reference.h) instead of the material's filter
    float diffuse_lod = no_lod;   // texture_lod() of the diffuse texture for duv_dx, duv_dy, when the renderer
                                  // computed it once for several uses (the truth's hits); no_lod: not computed

    static constexpr float no_lod = std::numeric_limits<float>::quiet_NaN();  // texture_lod() is never NaN
};

// p.diffuse_lod when it was computed, else texture_lod() of `tex` (the material's diffuse texture) for p's
// footprint: the same value either way. Inline: the truth asks it at every textured hit.
inline float diffuse_lod(const Texture& tex, const SurfacePoint& p) {
    return std::isnan(p.diffuse_lod) ? texture_lod(tex, p.duv_dx, p.duv_dy) : p.diffuse_lod;
}

// Diffuse colour k_d at the point: material diffuse times its texture (filtered with the material's sampler
// at the LOD of the footprint, or its mean over the footprint when p.footprint_mean), linear RGB.
glm::vec3 diffuse_albedo(const Scene& scene, const SurfacePoint& p);

// A double-sided material's shading normal (15.2: a normal map's, or the interpolated one) turned towards the
// viewer at `eye` when the surface normal n (the interpolated one, before any map) faces away from it; `shading`
// unchanged otherwise and for a one-sided material. Both renderers call it; raster/quad_fragments.cpp's
// unit_normal is its four-lane form.
inline glm::vec3 facing_viewer(glm::vec3 shading, glm::vec3 n, glm::vec3 position, glm::vec3 eye, bool double_sided) {
    return double_sided && glm::dot(n, eye - position) < 0.0f ? -shading : shading;
}

// The way from a surface point to a light (KHR_lights_punctual): `l` the unit direction towards it (-direction for
// a directional light) and the squared distance, scene units squared (infinity for a directional light). A point
// at a point or spot light's position gets l = 0: no light reaches it from there. Shading (core/shading.cpp, and
// core/shade_quad.cpp in four lanes) and the truth's shadow rays (raytrace/shadow_rays.cpp) all take it from here.
struct ToLight {
    glm::vec3 l{0.0f};
    float distance2 = std::numeric_limits<float>::infinity();
    float distance() const { return std::sqrt(distance2); }
};

inline ToLight to_light(const Light& light, glm::vec3 position) {
    if (light.type == LightType::directional) return {-light.direction};
    glm::vec3 d = light.position - position;
    float distance2 = glm::dot(d, d);
    return {d / std::sqrt(std::max(distance2, 1e-12f)), distance2};
}

// A mirror's reflected direction (15.3, eq. 14.1 for a perfect mirror): reflect(d, n) = d - 2 (d . n) n for the
// incoming unit direction d (towards the surface; the chapter's -v) and unit normal n, renormalised so it stays
// unit length under rounding. Both renderers call it; a non-finite or zero result gives n.
glm::vec3 mirror_reflect(glm::vec3 d, glm::vec3 n);

// The radiance of the scene's environment at infinity (15.3) along world-space `direction` (any length), times
// its intensity; the background colour without an environment. What both renderers show where nothing is hit,
// and what their mirrors reflect of it. The two evaluators of 15.3:
//   approx: the cube map a real-time renderer looks up (environment.size texels a face), with the environment's
//           filter at lod 0;
//   exact:  the image the scene names at its own resolution, bilinear: the lat-long panorama along the
//           direction, or the strip's own faces. For six faces (or a strip at its own size) that is the cube
//           itself, so exact equals approx when the filter is bilinear.
glm::vec3 environment_radiance(const Scene& scene, glm::vec3 direction, Evaluator lookup);

// Shaded linear RGB radiance seen from `eye`. light_visibility holds one factor in [0,1] per scene light
// (1 = unoccluded); empty means every light is visible (no shadow effect in the plan). projected holds one
// colour per scene projector (above); empty means no projector light (no projector effect in the plan).
glm::vec3 shade(const Scene& scene, const SurfacePoint& p, glm::vec3 eye,
                std::span<const float> light_visibility = {}, std::span<const glm::vec3> projected = {});

} // namespace rt
