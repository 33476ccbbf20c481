#include "raytrace/projector_rays.h"

#include "core/projector.h"
#include "raytrace/shadow_rays.h"

#include <glm/geometric.hpp>

namespace rt {

namespace {

// Whether the segment from the (offset) point to the projector's centre is blocked.
bool blocked(const EmbreeScene& embree, glm::vec3 p, glm::vec3 geometric_normal, glm::vec3 to_projector,
             float distance) {
    glm::vec3 offset = shadow_ray_offset(p) * geometric_normal;
    glm::vec3 origin = p + (glm::dot(geometric_normal, to_projector) >= 0.0f ? offset : -offset);
    return occluded1(embree, origin, to_projector, distance);
}

} // namespace

ProjectorSample trace_projector_rays(const EmbreeScene& embree, const Scene& scene,
                                     std::span<const glm::dmat4> matrices, glm::dvec3 position, glm::vec3 normal,
                                     glm::vec3 geometric_normal, std::span<glm::vec3> projected) {
    ProjectorSample s;
    glm::vec3 p(position);
    for (std::size_t j = 0; j < scene.projectors.size() && j < projected.size() && j < matrices.size(); ++j) {
        const Projector& proj = scene.projectors[j];
        projected[j] = glm::vec3(0.0f);
        glm::dvec4 q = matrices[j] * glm::dvec4(position, 1.0);
        if (!(proj.intensity > 0.0f) || !in_projector_frustum(q)) continue;
        glm::vec3 d = proj.position - p;
        float distance = glm::length(d);
        if (!(distance > 0.0f) || !(glm::dot(normal, d) > 0.0f)) continue;
        ++s.rays;
        if (blocked(embree, p, geometric_normal, d / distance, distance)) {
            s.occluded_any = true;
            continue;
        }
        projected[j] = projected_texel(scene, proj, q);
        s.lit_any = true;
    }
    return s;
}

} // namespace rt
