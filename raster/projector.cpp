#include "raster/projector.h"

#include "core/projector.h"

#include <cmath>
#include <functional>

namespace rt::raster {

namespace {

glm::dvec4 corner_q(const glm::dmat4& m, const ClipVertex& c) { return m * glm::dvec4(glm::dvec3(c.world), 1.0); }

} // namespace

std::uint64_t ProjectorStage::evaluations() const { return evaluated.combine(std::plus<std::uint64_t>()); }

ProjectorStage setup_projectors(const Scene& scene) {
    ProjectorStage stage;
    for (const Projector& p : scene.projectors) stage.matrices.push_back(projector_matrix(p));
    return stage;
}

glm::dvec4 projector_varying(const glm::dmat4& m, const TriangleRef& t, glm::dvec3 w) {
    return w.x * corner_q(m, t.corner[0]) + w.y * corner_q(m, t.corner[1]) + w.z * corner_q(m, t.corner[2]);
}

glm::dvec2 per_vertex_st(const glm::dmat4& m, const TriangleRef& t, glm::dvec3 w) {
    glm::dvec2 st(0.0);
    for (int i = 0; i < 3; ++i) {
        glm::dvec4 q = corner_q(m, t.corner[i]);
        st += w[i] * (glm::dvec2(q.x, q.y) / q.w);
    }
    return st;
}

glm::vec3 raster_projected(const Scene& scene, const Projector& p, const glm::dmat4& m, const Fragment& f) {
    glm::dvec4 q = projector_varying(m, *f.corners, f.weights);
    if (p.divide == ProjectorDivide::per_fragment) return projected_texel(scene, p, q, p.back_projection);
    if (!(q.w > 0.0) && !(p.back_projection && q.w != 0.0)) return glm::vec3(0.0f);
    return projector_texel(scene, p, per_vertex_st(m, *f.corners, f.weights));
}

void raster_projected_all(const Scene& scene, const ProjectorStage& stage, const Fragment& f,
                          std::span<glm::vec3> projected) {
    for (std::size_t j = 0; j < projected.size(); ++j)
        projected[j] = raster_projected(scene, scene.projectors[j], stage.matrices[j], f);
    stage.evaluated.local() += projected.size();
}

} // namespace rt::raster
