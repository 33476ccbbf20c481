// The ground truth of projector texture mapping (15.4), beside raster/projector.cpp: the projector's mapping
// B P_s M_s (core/projector.h) evaluated at the exact hit point in double precision, and a visibility ray
// (rtcOccluded1) from the hit to the projector, its origin offset along the geometric normal as shadow rays'
// are (raytrace/shadow_rays.h). So occlusion between the projector and the point, which the raster side cannot
// see, shows up as error. The truth never back-projects: a projector throws no light behind itself
// (Projector::back_projection is the raster side's option only).
#pragma once

#include "core/scene.h"
#include "raytrace/embree_scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <span>

namespace rt {

// What the projector rays found at one point.
struct ProjectorSample {
    bool lit_any = false;       // mask "projector_lit": some projector's light reaches the point
    bool occluded_any = false;  // mask "projector_occluded": inside some projector's frustum (w_t > 0, (x_t, y_t)
                                // in [0,1]^2), facing it, but blocked
    std::uint32_t rays = 0;     // visibility rays cast
};

// Fills projected[j] (the projector image's linear RGB that reaches the point, 0 where none does) for every
// scene projector j with intensity > 0. One ray per projector whose frustum holds the point and that the
// surface faces (n.l > 0); elsewhere the light is 0 without a ray.
// position: the exact hit point, world space, double; normal: unit shading normal (facing the viewer);
// geometric_normal: unit normal of the hit triangle; matrices: projector_matrix() of each scene projector.
ProjectorSample trace_projector_rays(const EmbreeScene& embree, const Scene& scene,
                                     std::span<const glm::dmat4> matrices, glm::dvec3 position, glm::vec3 normal,
                                     glm::vec3 geometric_normal, std::span<glm::vec3> projected);

} // namespace rt
