// The ground truth of shadow mapping (15.5.2): a shadow ray from the exact hit point to each shadow-casting
// light (rtcOccluded1), beside raster/shadow_map.cpp.
//
// Origin offset: the hit point is moved off its triangle along the geometric normal (turned to the light's
// side) by shadow_ray_offset(p), a few float ulps of the point's largest coordinate (and at least an
// absolute floor near the origin), so the ray neither re-hits its own triangle nor, far from the origin (a
// scene translated by 1e4), starts inside it: float spacing grows with |p|, and so does the offset.
#pragma once

#include "core/image.h"
#include "core/scene.h"
#include "raytrace/embree_scene.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <span>

namespace rt {

// Offset of a shadow ray's origin along the geometric normal, scene units: 32 ulps of max(|p_i|), at least
// 1e-5 (so that a point at the origin is offset too).
float shadow_ray_offset(glm::vec3 p);

// Whether the light faces the point at all (n.l > 0 and, for a spot, inside its outer cone): only then is a
// shadow ray worth casting, and only then can the point be "in shadow" of that light.
bool light_reaches(const Light& light, glm::vec3 position, glm::vec3 normal);

// What the shadow rays found at one point.
struct ShadowSample {
    bool occluded_any = false;  // some shadow-casting light that reaches the point is occluded (mask "shadow")
    std::uint32_t rays = 0;     // shadow rays cast
};

// Fills visibility[i] (0 occluded, 1 visible) for every shadow-casting light i that reaches the point, by one
// occlusion ray from the offset origin to the light (a directional light: to infinity against its direction).
// position: world space; normal: unit shading normal; geometric_normal: unit normal of the hit triangle.
ShadowSample trace_shadow_rays(const EmbreeScene& embree, const Scene& scene, glm::vec3 position, glm::vec3 normal,
                               glm::vec3 geometric_normal, std::span<float> visibility);

// Whether the segment from `origin` along unit `direction` up to distance t_far is blocked (rtcOccluded1).
bool occluded1(const EmbreeScene& embree, glm::vec3 origin, glm::vec3 direction, float t_far);

// The mask "shadow_boundary" of the mask "shadow" (1 channel, in the same image): 1 at every covered pixel
// (alpha 1) within `radius` pixels (a (2 radius + 1)^2 window) of covered pixels of both shadow values, 0
// elsewhere. Silhouettes against the background are not shadow boundaries.
void add_shadow_boundary(Image& image, int radius = 2);

} // namespace rt
