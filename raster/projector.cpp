#include "raster/projector.h"

#include "core/projector.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace rt::raster {

namespace {

glm::dvec4 corner_q(const glm::dmat4& m, glm::vec3 world) { return m * glm::dvec4(glm::dvec3(world), 1.0); }

// The three functions below over corners given by at(i), the world-space corner i (a fragment's TriangleRef or a
// lent batch's corners), with the same arithmetic either way.
template <class CornerAt> glm::dvec4 varying_at(const glm::dmat4& m, const CornerAt& at, glm::dvec3 w) {
    return w.x * corner_q(m, at(0)) + w.y * corner_q(m, at(1)) + w.z * corner_q(m, at(2));
}

template <class CornerAt> glm::dvec2 per_vertex_st_at(const glm::dmat4& m, const CornerAt& at, glm::dvec3 w) {
    glm::dvec2 st(0.0);
    for (int i = 0; i < 3; ++i) {
        glm::dvec4 q = corner_q(m, at(i));
        st += w[i] * (glm::dvec2(q.x, q.y) / q.w);
    }
    return st;
}

template <class CornerAt>
glm::vec3 projected_at(const Scene& scene, const Projector& p, const glm::dmat4& m, const CornerAt& at,
                       glm::dvec3 w) {
    glm::dvec4 q = varying_at(m, at, w);
    if (p.divide == ProjectorDivide::per_fragment) return projected_texel(scene, p, q, p.back_projection);
    if (!(q.w > 0.0) && !(p.back_projection && q.w != 0.0)) return glm::vec3(0.0f);
    return projector_texel(scene, p, per_vertex_st_at(m, at, w));
}

auto corners_of(const TriangleRef& t) {
    return [&t](int i) { return t.corner[i].world; };
}

auto corners_of(std::span<const glm::vec3, 3> corner) {
    return [corner](int i) { return corner[std::size_t(i)]; };
}

} // namespace

std::uint64_t ProjectorStage::evaluations() const { return evaluated.combine(std::plus<std::uint64_t>()); }

ProjectorStage setup_projectors(const Scene& scene) {
    ProjectorStage stage;
    for (const Projector& p : scene.projectors) stage.matrices.push_back(projector_matrix(p));
    return stage;
}

glm::dvec4 projector_varying(const glm::dmat4& m, std::span<const glm::vec3, 3> corner, glm::dvec3 w) {
    return varying_at(m, corners_of(corner), w);
}

glm::dvec4 projector_varying(const glm::dmat4& m, const TriangleRef& t, glm::dvec3 w) {
    return varying_at(m, corners_of(t), w);
}

glm::dvec2 per_vertex_st(const glm::dmat4& m, std::span<const glm::vec3, 3> corner, glm::dvec3 w) {
    return per_vertex_st_at(m, corners_of(corner), w);
}

glm::dvec2 per_vertex_st(const glm::dmat4& m, const TriangleRef& t, glm::dvec3 w) {
    return per_vertex_st_at(m, corners_of(t), w);
}

glm::vec3 raster_projected(const Scene& scene, const Projector& p, const glm::dmat4& m,
                           std::span<const glm::vec3, 3> corner, glm::dvec3 weights) {
    return projected_at(scene, p, m, corners_of(corner), weights);
}

glm::vec3 raster_projected(const Scene& scene, const Projector& p, const glm::dmat4& m, const Fragment& f) {
    return projected_at(scene, p, m, corners_of(*f.corners), f.weights);
}

namespace {

struct ProjectorContext {
    const Scene* scene = nullptr;
    const ProjectorStage* stage = nullptr;
};

void projected_batch(const ProjectorContext& c, const FragmentBatch& batch, std::span<glm::vec3> out) {
    std::size_t n = std::min(c.scene->projectors.size(), max_projectors);
    for (std::size_t k = 0; k < batch.size(); ++k) {
        Fragment f = batch.fragment(k);
        for (std::size_t j = 0; j < n; ++j)
            out[k * max_projectors + j] = raster_projected(*c.scene, c.scene->projectors[j], c.stage->matrices[j], f);
    }
    c.stage->evaluated.local() += batch.size() * n;
}

} // namespace

BatchEvaluator<std::span<glm::vec3>> projector_evaluator(const Scene& scene, const ProjectorStage& stage) {
    return make_evaluator<std::span<glm::vec3>>(ProjectorContext{&scene, &stage}, &projected_batch);
}

namespace {

struct ProjectorPointContext {
    const Scene* scene = nullptr;
    std::shared_ptr<const ProjectorStage> stage;
};

void projected_points(const ProjectorPointContext& c, const TrianglePointBatch& batch, std::span<glm::vec3> out) {
    std::size_t n = std::min(c.scene->projectors.size(), max_projectors), points = batch.weights.size();
    for (std::size_t k = 0; k < points; ++k) {
        std::span<const glm::vec3, 3> corner(batch.corner.subspan(3 * k, 3));
        for (std::size_t j = 0; j < n; ++j)
            out[k * max_projectors + j] =
                raster_projected(*c.scene, c.scene->projectors[j], c.stage->matrices[j], corner, batch.weights[k]);
    }
    c.stage->evaluated.local() += points * n;
}

} // namespace

ProjectorLookupEvaluator projector_point_evaluator(const Scene& scene) {
    auto stage = std::make_shared<ProjectorStage>(setup_projectors(scene));
    ProjectorLookupEvaluator e;
    e.stage = stage;
    e.light = make_lent_evaluator<TrianglePointBatch, std::span<glm::vec3>, ProjectorPointContext>(
        std::make_shared<const ProjectorPointContext>(ProjectorPointContext{&scene, stage}), &projected_points);
    return e;
}

} // namespace rt::raster
