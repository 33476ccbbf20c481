// Normal mapping's exact evaluator in the raster (section 15.2): the raster still draws a height field's coarse
// rectangle (core/height_field.h, GeometryFor::raster_exact_normals: no baked map), but each fragment's shading
// normal is the exact normal of the height field at its uv, height_normal(params, uv) (object space), taken to
// world space by the normal matrix of the field's placement (inverse transpose of object_to_world's 3x3) and
// turned to face the viewer for double-sided materials (core/shading.h facing_viewer, decided on the rectangle's
// own normal). So raster(exact) vs truth is only silhouettes, parallax and self-shadowing, and raster(approx) vs
// raster(exact) the bake's resolution and quantisation.
#pragma once

#include "core/scene.h"
#include "raster/fragment.h"

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <tbb/enumerable_thread_specific.h>

#include <cstdint>
#include <vector>

namespace rt::raster {

// The coarse meshes of the built scene (Scene::built.coarse_meshes) indexed by mesh, set up once per render,
// and the count of exact normals computed.
struct ExactNormalStage {
    struct Field {
        const HeightFieldParams* params = nullptr;  // into the scene's built.coarse_meshes
        glm::dmat3 normal_matrix{1.0};              // object -> world for normals
        glm::vec3 rectangle_normal{0.0f, 1.0f, 0.0f};  // world-space unit normal of the flat rectangle (+y)
        bool double_sided = false;
    };
    std::vector<int> field_of_mesh;  // per Scene::meshes entry: index into `fields`, -1 for other meshes
    std::vector<Field> fields;
    // Fragments given an exact normal, per thread (value-initialised: 0); helper lanes are not counted.
    mutable tbb::enumerable_thread_specific<std::uint64_t> evaluated;

    std::uint64_t evaluations() const;  // the sum over threads ("normal_map.exact_normals")
};

// The stage of `scene` (a scene built with GeometryFor::raster_exact_normals); `scene` must outlive it.
ExactNormalStage setup_exact_normals(const Scene& scene);

// The world-space exact normal of field f at uv, facing the viewer at `eye` from `position`.
glm::vec3 exact_normal(const ExactNormalStage::Field& f, glm::vec2 uv, glm::vec3 position, glm::vec3 eye);

// EffectEvaluators::shading_normal: exact_normal at every fragment of a coarse mesh in the batch (and every lane
// of its partly covered quads), seen from `eye` (the camera's, or a reflection probe's). One call per batch.
// `stage` must outlive the evaluator.
BatchEvaluator<NormalsOut> exact_normal_evaluator(const ExactNormalStage& stage, glm::vec3 eye);

} // namespace rt::raster
