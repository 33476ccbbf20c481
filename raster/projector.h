// Projector texture mapping (section 15.4), the raster side. As the chapter's vertex shader does, each corner of
// the triangle gets the vec4 varying
//   q_i = (x_t w_t, y_t w_t, z_t w_t, w_t)_i = B P_s M_s x_i   (core/projector.h, x_i the corner in world space),
// interpolated with the same perspective-correct weights as every other varying (Fragment::weights), then
//   per_fragment: divided by w_t per fragment (texture2DProj): exact, since q is linear in x;
//   per_vertex:   (x_t, y_t) divided at the corners and the quotients interpolated: the chapter's warning,
//                 wrong wherever w_t varies over the triangle (the projection bends along its edges).
// Points with w_t <= 0 (interpolated) get nothing unless Projector::back_projection. The raster side sees no
// occluder between the projector and the point: that is the error the truth's visibility rays show.
#pragma once

#include "core/evaluators.h"
#include "core/scene.h"
#include "raster/fragment.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <tbb/enumerable_thread_specific.h>

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace rt::raster {

// The projectors' matrices, computed once per render, and the count of per-fragment evaluations.
struct ProjectorStage {
    std::vector<glm::dmat4> matrices;  // B P_s M_s per scene projector (world -> q)
    // Fragment x projector lookups, per thread (value-initialised: 0).
    mutable tbb::enumerable_thread_specific<std::uint64_t> evaluated;

    std::uint64_t evaluations() const;  // the sum over threads ("fragments.projector")
};

ProjectorStage setup_projectors(const Scene& scene);

// The vec4 varying q at the fragment: sum_i weights_i q_i, q_i of the world-space corner i.
glm::dvec4 projector_varying(const glm::dmat4& m, std::span<const glm::vec3, 3> corner, glm::dvec3 weights);
glm::dvec4 projector_varying(const glm::dmat4& m, const TriangleRef& t, glm::dvec3 weights);

// (x_t, y_t) the per_vertex way: sum_i weights_i (q_i.xy / q_i.w); not finite when a corner has w_t = 0.
glm::dvec2 per_vertex_st(const glm::dmat4& m, std::span<const glm::vec3, 3> corner, glm::dvec3 weights);
glm::dvec2 per_vertex_st(const glm::dmat4& m, const TriangleRef& t, glm::dvec3 weights);

// The projected colour of projector p (matrix m) at the point with `weights` on the triangle with world-space
// corners `corner`, per its divide mode (black when the guard or the image border says so).
glm::vec3 raster_projected(const Scene& scene, const Projector& p, const glm::dmat4& m,
                           std::span<const glm::vec3, 3> corner, glm::dvec3 weights);
// The same at a fragment.
glm::vec3 raster_projected(const Scene& scene, const Projector& p, const glm::dmat4& m, const Fragment& f);

// EffectEvaluators::projector_light (15.4): raster_projected of every projector at every fragment of the batch,
// counted in stage.evaluated. `scene` and `stage` must outlive the evaluator.
BatchEvaluator<std::span<glm::vec3>> projector_evaluator(const Scene& scene, const ProjectorStage& stage);

// The raster's projective lookup lent to another renderer (core/evaluators.h ProjectorLight): raster_projected
// at each point of the batch from its triangle's corners and weights, so the truth's hits get the raster's
// divide (per fragment or per vertex, with its back-projection option) and no visibility ray: the error of 15.4's
// approximation alone. stage->evaluations(): points x projectors looked up so far. `scene` must outlive it.
struct ProjectorLookupEvaluator {
    ProjectorLight light;
    std::shared_ptr<const ProjectorStage> stage;
};
ProjectorLookupEvaluator projector_point_evaluator(const Scene& scene);

} // namespace rt::raster
