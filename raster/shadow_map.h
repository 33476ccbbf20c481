// Shadow mapping (section 15.5.2): a depth-only pass from each shadow-casting light into a depth render target
// (the chapter's FBO) with the light's own P_s M_s, then, per fragment of the main pass, the point projected
// into the light's image as projector mapping does (15.4) and its light depth compared with the stored one
// within a tolerance (ShadowMapParams, core/scene.h).
//   spot:        one perspective frustum along the light's direction, field of view 2 * outer_cone_deg
//                (at most 170 degrees);
//   point:       a cube of six 90-degree frusta (+x, -x, +y, -y, +z, -z, GL's face order and up vectors);
//   directional: orthographic, fitted to the bounding sphere of the scene's geometry.
// Depths are stored linear: distance along the light's view axis, scene units; +infinity where the light saw
// nothing. Rows run top to bottom, texel (i, j) centred at window position (i + 0.5, j + 0.5) as in the main
// pass.
#pragma once

#include "core/evaluators.h"
#include "core/image.h"
#include "core/scene.h"
#include "raster/fragment.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace rt::raster {

// One depth render target and the view it was rendered from.
struct ShadowView {
    glm::mat4 view{1.0f};             // M_s: world -> light eye space (looking down -z)
    glm::mat4 view_projection{1.0f};  // P_s M_s: world -> light clip space
    bool orthographic = false;
    float near = 0.0f, far = 0.0f;    // clip planes, scene units along the view axis
    float texel_slope = 0.0f;         // world width of one texel: perspective texel_slope * depth; ortho texel_slope
    int size = 0;                     // texels per side
    std::vector<float> depth;         // size * size linear depths, row 0 at the top; +inf = empty

    float texel_width(float light_depth) const { return orthographic ? texel_slope : texel_slope * light_depth; }
};

// The shadow map of one light: one view (spot, directional) or six (point).
struct ShadowMap {
    int light = -1;  // index into Scene::lights
    std::vector<ShadowView> faces;
};

struct ShadowMaps {
    std::vector<ShadowMap> maps;  // one per shadow-casting light, in light order
    std::vector<int> of_light;    // per scene light: index into maps, or -1 (casts no shadows)
    std::uint64_t passes = 0;     // depth passes rendered (6 per point light, 1 per spot or directional)
};

// The views a light's shadow map is rendered from, fitted to the scene's bounds, with empty depth.
std::vector<ShadowView> shadow_views(const Scene& scene, const Light& light);

// Depth passes (raster/pipeline.h render_visibility) from every shadow-casting light.
ShadowMaps render_shadow_maps(const Scene& scene, int tile_size);

// Linear light depth of a world-space point in `view` (distance along its view axis, scene units).
float light_depth(const ShadowView& view, glm::vec3 position);

// Fraction in [0, 1] of the light that reaches `position` per the map: the filtered comparison of 15.5.2 with
// the light's tolerance. normal: unit surface normal (either side). 1 outside every view of the map.
float shadow_map_visibility(const ShadowMap& map, const Light& light, glm::vec3 position, glm::vec3 normal);

// Fills visibility[i] for every shadow-casting light i (others are left as they are).
void shadow_map_visibilities(const ShadowMaps& maps, const Scene& scene, glm::vec3 position, glm::vec3 normal,
                             std::span<float> visibility);

// EffectEvaluators::light_visibility (15.5.2): shadow_map_visibilities at every fragment of the batch, or at the
// points of whole quads (its evaluate_quads). A light with one face (spot, directional) is looked up a quad at a
// time in 4 lanes, or two quads at a time in 8 where the CPU has AVX2 and max_lanes is 8 (4: every CPU's road, for
// tests); the same bits either way. `maps` and `scene` must outlive the evaluator.
BatchEvaluator<std::span<float>> shadow_map_evaluator(const ShadowMaps& maps, const Scene& scene, int max_lanes = 8);

// The raster's shadow maps lent to another renderer (core/evaluators.h): the truth's hits then see 15.5.2's
// approximation while every other effect stays exact, which is the shadow map's error alone (attribution).
// Renders the depth passes of every shadow-casting light now; each point's visibility is
// shadow_map_visibilities()'s.
struct ShadowMapEvaluator {
    ShadowVisibility visibility;
    std::uint64_t passes = 0;   // depth passes rendered
};

// The maps are of the raster's geometry (a height field's coarse mesh, 15.2). `scene` must outlive the evaluator.
ShadowMapEvaluator shadow_map_point_evaluator(const Scene& scene);

// The map as an image a reader can look at (Figure 15.11, left): the faces side by side, linear depth in
// R = G = B (scene units), alpha 1 where the light saw a surface, 0 (and depth 0) where it saw nothing. Faces
// larger than max_face_size are subsampled (every k-th texel) to fit it. In `recycled`'s memory where it fits
// (core/image.h reuse_image).
inline constexpr int shadow_map_image_face_size = 1024;  // the default max_face_size
Image shadow_map_image(const ShadowMap& map, int max_face_size = shadow_map_image_face_size, Image recycled = {});

} // namespace rt::raster
