// The ground truth of projector texture mapping (15.4), beside raster/projector.cpp: the projector's mapping
// B P_s M_s (core/projector.h) evaluated at the exact hit point in double precision, and a visibility ray from
// the hit to the projector, its origin offset along the geometric normal as shadow rays' are
// (raytrace/shadow_rays.h). So occlusion between the projector and the point, which the raster side cannot
// see, shows up as error. The truth never back-projects: a projector throws no light behind itself
// (Projector::back_projection is the raster side's option only).
// The evaluator takes a batch of hits and traces their visibility rays in packets of 16 (occluded_packets()).
#pragma once

#include "core/scene.h"
#include "raytrace/embree_scene.h"
#include "raytrace/hit.h"
#include "raytrace/shadow_rays.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace rt {

// The projector rays of one batch of hits, and reusable scratch space.
struct ProjectorBatch {
    std::size_t projectors = 0;         // min(scene projectors, max_projectors): entries per hit
    std::vector<glm::vec3> projected;   // [i * projectors + j]: projector j's linear RGB reaching hit i, 0 where
                                        // none does
    std::vector<std::uint8_t> lit;       // [i]: mask "projector_lit", some projector's light reaches hit i
    std::vector<std::uint8_t> occluded;  // [i]: mask "projector_occluded", inside some projector's frustum
                                         // (w_t > 0, (x_t, y_t) in [0,1]^2), facing it, but blocked
    std::uint64_t rays = 0;              // visibility rays cast
    std::vector<OcclusionRay> queued;    // scratch
    std::vector<std::uint32_t> slot;     // scratch: the `projected` entry of each queued ray
    std::vector<glm::dvec4> mapped;      // scratch: B P_s M_s x of each queued ray's point
    std::vector<std::uint8_t> blocked;   // scratch
    std::vector<glm::dvec4> reached;     // scratch: `mapped` of the rays not blocked, projector by projector
    std::vector<std::uint32_t> reached_slot;  // scratch: their `projected` entries
    std::vector<glm::vec3> texels;       // scratch: their projected texels
};

// Fills `out` for the batch. One ray per hit and projector with intensity > 0 whose frustum holds the point and
// that the surface faces (n.l > 0); elsewhere the light is 0 without a ray. The point is the exact hit in
// double (ray origin + t direction); normal: the unit shading normal; the hits' geometric normals must have
// been computed. matrices: projector_matrix() of each scene projector.
void trace_projector_rays(const EmbreeScene& embree, const Scene& scene, std::span<const glm::dmat4> matrices,
                          std::span<const SurfaceHit> hits, ProjectorBatch& out);

} // namespace rt
