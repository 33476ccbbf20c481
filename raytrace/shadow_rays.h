// The ground truth of shadow mapping (15.5.2): a shadow ray from the exact hit point to each shadow-casting
// light, beside raster/shadow_map.cpp. The evaluator takes a batch of hits (a tile's, or a batch of reflected
// rays' hits) and traces their shadow rays light by light in packets of 16 (rtcOccluded16): the rays of
// neighbouring pixels towards one light are coherent. Whether a ray is blocked does not depend on the packet
// it travels in, so the result is the same for any batch and any thread count.
//
// Origin offset: the hit point is moved off its triangle along the geometric normal (turned to the light's
// side) by shadow_ray_offset(p), a few float ulps of the point's largest coordinate (and at least an
// absolute floor near the origin), so the ray neither re-hits its own triangle nor, far from the origin (a
// scene translated by 1e4), starts inside it: float spacing grows with |p|, and so does the offset.
#pragma once

#include "core/evaluators.h"
#include "core/image.h"
#include "core/scene.h"
#include "raytrace/embree_scene.h"
#include "raytrace/hit.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace rt {

// One occlusion ray (a shadow ray, or a projector's visibility ray): from `origin` along unit `direction` up to
// distance t_far (infinity for a directional light).
struct OcclusionRay {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, 1.0f};
    float t_far = 0.0f;
};

// Offset of a shadow ray's origin along the geometric normal, scene units: 32 ulps of max(|p_i|), at least
// 1e-5 (so that a point at the origin is offset too).
inline float shadow_ray_offset(glm::vec3 p) {
    float m = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    return std::max(32.0f * std::numeric_limits<float>::epsilon() * m, 1e-5f);
}

// The origin of a secondary ray leaving the point p along `direction`: p moved by shadow_ray_offset(p) along
// the unit geometric normal, to the side the ray leaves on. Inline: it runs once per secondary ray, and a call
// passes its vectors through memory.
inline glm::vec3 offset_origin(glm::vec3 p, glm::vec3 geometric_normal, glm::vec3 direction) {
    glm::vec3 offset = shadow_ray_offset(p) * geometric_normal;
    return p + (glm::dot(geometric_normal, direction) >= 0.0f ? offset : -offset);
}

// Whether the light faces the point at all (n.l > 0 and, for a spot, inside its outer cone): only then is a
// shadow ray worth casting, and only then can the point be "in shadow" of that light.
bool light_reaches(const Light& light, glm::vec3 position, glm::vec3 normal);

// The shadow rays of one batch of hits, and reusable scratch space (no allocation once it has grown).
struct ShadowBatch {
    std::vector<float> visibility;      // [i * lights + l]: 0 occluded, 1 visible (also where no ray was cast)
    std::vector<std::uint8_t> shadowed;  // [i]: 1 when some shadow-casting light that reaches hit i is occluded
                                         // (mask "shadow")
    std::uint64_t rays = 0;              // shadow rays cast
    std::vector<OcclusionRay> queued;    // scratch
    std::vector<std::uint32_t> slot;     // scratch: the visibility entry of each queued ray
    std::vector<std::uint8_t> blocked;   // scratch
};

// Fills `out` for the batch: one occlusion ray from each hit's offset point to every shadow-casting light that
// reaches it (light_reaches; a directional light: to infinity against its direction). The hits' geometric
// normals must have been computed (surface_hit(..., true)).
// `order` (a permutation of the hits' indices, or empty for 0, 1, ...) is the order their rays are queued in,
// and so which rays share a packet: a batch in 4x4 pixel blocks makes each packet's rays neighbours in both
// directions, more coherent than 16 pixels of one row. It never changes a result.
void trace_shadow_rays(const EmbreeScene& embree, const Scene& scene, std::span<const SurfaceHit> hits,
                       ShadowBatch& out, std::span<const std::uint32_t> order = {});

// The truth's shadow rays lent to another renderer (core/evaluators.h): the raster's fragments then get exact
// shadows in a rasterized frame, the hybrid renderer engines ship. The occluders are what the raster draws that
// casts shadows (a height field's coarse mesh, not the truth's fine one), in their own Embree scene. Each point's
// rays are trace_shadow_rays()'s, offset along the batch's geometric normals.
struct ShadowRayEvaluator {
    ShadowVisibility visibility;                        // 0 or 1 per point and shadow-casting light
    std::shared_ptr<std::atomic<std::uint64_t>> rays;   // shadow rays cast so far, by every thread
    double bvh_ms = 0.0;                                // building the occluders' Embree scene, milliseconds
};

// `scene` must outlive the evaluator.
ShadowRayEvaluator shadow_ray_evaluator(const Scene& scene);

// What the raster draws that casts shadows, the occluders of rays lent to it: core's shadow_casters() with a
// height field's coarse mesh (15.2) instead of the truth's fine one.
Scene raster_shadow_casters(const Scene& scene);

// Whether the segment from `origin` along unit `direction` up to distance t_far is blocked (rtcOccluded1).
bool occluded1(const EmbreeScene& embree, glm::vec3 origin, glm::vec3 direction, float t_far);

// Traces `rays` 16 at a time (rtcOccluded16, coherent context; tnear 0): blocked[k] = 1 where rays[k] is
// blocked, else 0. Each ray's answer is occluded1()'s. `blocked` is resized to rays.size().
void occluded_packets(const EmbreeScene& embree, std::span<const OcclusionRay> rays,
                      std::vector<std::uint8_t>& blocked);

// The mask "shadow_boundary" of the mask "shadow" (1 channel, in the same image): 1 at every covered pixel
// (alpha 1) within `radius` pixels (a (2 radius + 1)^2 window) of covered pixels of both shadow values, 0
// elsewhere. Silhouettes against the background are not shadow boundaries, and mirror pixels (mask "mirror")
// are left out: what they show has its own masks (add_mirror_shadow_boundary).
void add_shadow_boundary(Image& image, int radius = 2);

// The same for what mirrors show: mask "mirror_shadow_boundary", 1 at mirror pixels (mask "mirror") within
// `radius` pixels of mirror pixels of both values of mask "mirror_shadow" (where the surface a mirror pixel's
// reflected path reaches is in shadow). The shadow boundaries seen in a mirror.
void add_mirror_shadow_boundary(Image& image, int radius = 2);

} // namespace rt
