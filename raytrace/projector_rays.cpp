#include "raytrace/projector_rays.h"

#include "core/projector.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace rt {

namespace {

glm::dvec3 exact_point(const SurfaceHit& h) {
    return glm::dvec3(h.ray.origin) + double(h.hit.t) * glm::dvec3(h.ray.direction);
}

// Queues the visibility ray of hit i towards projector j (intensity > 0) when the point is in its light's reach.
void queue_ray(const Scene& scene, const glm::dmat4& matrix, std::size_t j, const SurfaceHit& h, std::size_t i,
               ProjectorBatch& out) {
    const Projector& proj = scene.projectors[j];
    glm::dvec3 position = exact_point(h);
    glm::dvec4 q = matrix * glm::dvec4(position, 1.0);
    if (!in_projector_frustum(q)) return;
    glm::vec3 p(position);
    glm::vec3 d = proj.position - p;
    float distance = glm::length(d);
    if (!(distance > 0.0f) || !(glm::dot(h.point.normal, d) > 0.0f)) return;
    glm::vec3 l = d / distance;
    OcclusionRay& ray = out.queued.emplace_back();  // member by member: no struct copied through memory
    ray.origin = offset_origin(p, h.geometric_normal, l);
    ray.direction = l;
    ray.t_far = distance;
    out.slot.push_back(std::uint32_t(i * out.projectors + j));
    out.mapped.push_back(q);
}

// The projected texels of the rays that reach their projector (out.reached, queued projector by projector) into
// out.projected, each projector's looked up four at a time (projected_texels()).
void projected_light(const Scene& scene, ProjectorBatch& out) {
    out.texels.resize(out.reached.size());
    for (std::size_t k0 = 0; k0 < out.reached.size();) {
        std::size_t j = out.reached_slot[k0] % out.projectors, k1 = k0 + 1;
        while (k1 < out.reached.size() && out.reached_slot[k1] % out.projectors == j) ++k1;
        projected_texels(scene, scene.projectors[j], std::span<const glm::dvec4>(out.reached).subspan(k0, k1 - k0),
                         std::span<glm::vec3>(out.texels).subspan(k0, k1 - k0));
        k0 = k1;
    }
    for (std::size_t k = 0; k < out.reached.size(); ++k) out.projected[out.reached_slot[k]] = out.texels[k];
}

} // namespace

void trace_projector_rays(const EmbreeScene& embree, const Scene& scene, std::span<const glm::dmat4> matrices,
                          std::span<const SurfaceHit> hits, ProjectorBatch& out) {
    out.projectors = std::min({scene.projectors.size(), max_projectors, matrices.size()});
    out.projected.assign(hits.size() * out.projectors, glm::vec3(0.0f));
    out.lit.assign(hits.size(), 0);
    out.occluded.assign(hits.size(), 0);
    out.queued.clear();
    out.slot.clear();
    out.mapped.clear();
    for (std::size_t j = 0; j < out.projectors; ++j) {  // projector by projector: coherent rays
        if (!(scene.projectors[j].intensity > 0.0f)) continue;  // it throws no light
        for (std::size_t i = 0; i < hits.size(); ++i) queue_ray(scene, matrices[j], j, hits[i], i, out);
    }
    occluded_packets(embree, out.queued, out.blocked);
    out.reached.clear();
    out.reached_slot.clear();
    for (std::size_t k = 0; k < out.queued.size(); ++k) {
        std::size_t i = out.slot[k] / out.projectors;
        if (out.blocked[k]) {
            out.occluded[i] = 1;
            continue;
        }
        out.reached.push_back(out.mapped[k]);
        out.reached_slot.push_back(out.slot[k]);
        out.lit[i] = 1;
    }
    projected_light(scene, out);
    out.rays = out.queued.size();
}

} // namespace rt
