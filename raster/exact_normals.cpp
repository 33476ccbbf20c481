#include "raster/exact_normals.h"

#include "core/height_field.h"
#include "core/shading.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <functional>

namespace rt::raster {

std::uint64_t ExactNormalStage::evaluations() const { return evaluated.combine(std::plus<std::uint64_t>()); }

ExactNormalStage setup_exact_normals(const Scene& scene) {
    ExactNormalStage stage;
    stage.field_of_mesh.assign(scene.meshes.size(), -1);
    for (const GeometryBuild::CoarseMesh& c : scene.built.coarse_meshes) {
        ExactNormalStage::Field f;
        f.params = &c.params;
        f.normal_matrix = glm::transpose(glm::inverse(glm::dmat3(glm::dmat4(c.object_to_world))));
        f.rectangle_normal = glm::vec3(glm::normalize(f.normal_matrix * glm::dvec3(0.0, 1.0, 0.0)));
        const Mesh& mesh = scene.meshes[std::size_t(c.mesh)];
        f.double_sided = scene.materials[std::size_t(mesh.material)].double_sided;
        stage.field_of_mesh[std::size_t(c.mesh)] = int(stage.fields.size());
        stage.fields.push_back(f);
    }
    return stage;
}

glm::vec3 exact_normal(const ExactNormalStage::Field& f, glm::vec2 uv, glm::vec3 position, glm::vec3 eye) {
    glm::vec3 n(glm::normalize(f.normal_matrix * height_normal(*f.params, glm::dvec2(uv))));
    return facing_viewer(n, f.rectangle_normal, position, eye, f.double_sided);
}

namespace {

struct ExactNormalContext {
    const ExactNormalStage* stage = nullptr;
    glm::vec3 eye{0.0f};
};

// The field fragment k of the batch lies on, or null.
const ExactNormalStage::Field* field_at(const ExactNormalStage& stage, const FragmentBatch& batch, std::size_t k) {
    int mesh = batch.triangles[batch.corners[k]].tri.mesh;
    int f = stage.field_of_mesh[std::size_t(mesh)];
    return f < 0 ? nullptr : &stage.fields[std::size_t(f)];
}

void exact_normal_batch(const ExactNormalContext& c, const FragmentBatch& batch, NormalsOut out) {
    std::uint64_t n = 0;
    for (std::size_t k = 0; k < batch.size(); ++k)
        if (const ExactNormalStage::Field* f = field_at(*c.stage, batch, k))
            out.normal[k] = exact_normal(*f, batch.uv[k], batch.position[k], c.eye), ++n;
    for (FragmentBatch::PartialQuad& p : out.partial_quads)
        if (const ExactNormalStage::Field* f = field_at(*c.stage, batch, p.first))
            for (int lane = 0; lane < 4; ++lane)
                p.normal[lane] = exact_normal(*f, p.uv[lane], p.position[lane], c.eye);
    c.stage->evaluated.local() += n;
}

} // namespace

BatchEvaluator<NormalsOut> exact_normal_evaluator(const ExactNormalStage& stage, glm::vec3 eye) {
    return make_evaluator<NormalsOut>(ExactNormalContext{&stage, eye}, &exact_normal_batch);
}

} // namespace rt::raster
