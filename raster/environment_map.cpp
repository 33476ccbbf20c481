#include "raster/environment_map.h"

#include "core/camera_rays.h"
#include "core/shading.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <cmath>

namespace rt::raster {

glm::vec3 mirror_direction(glm::vec3 position, glm::vec3 normal, glm::vec3 eye) {
    glm::vec3 to_eye = eye - position;
    float len = glm::length(to_eye);
    glm::vec3 v = (len > 0.0f && std::isfinite(len)) ? to_eye / len : normal;
    return mirror_reflect(-v, normal);  // reflect(-v, n), core/shading.h
}

glm::vec3 environment_mirror_radiance(const Scene& scene, const Material& m, glm::vec3 position, glm::vec3 normal,
                                      glm::vec3 eye, Evaluator lookup) {
    return m.reflectance * environment_radiance(scene, mirror_direction(position, normal, eye), lookup);
}

namespace {

struct MirrorView {
    const Scene* scene = nullptr;
    glm::vec3 eye{0.0f};
    Evaluator lookup = Evaluator::approx;
};

void environment_mirrors(const MirrorView& v, const FragmentBatch& batch, RadianceOut out) {
    for (std::size_t k = 0; k < batch.size(); ++k) {
        const Material& m = v.scene->materials[std::size_t(batch.material[k])];
        if (!m.mirror) continue;
        out.radiance[k] = environment_mirror_radiance(*v.scene, m, batch.position[k], batch.normal[k], v.eye, v.lookup);
        out.override[k] = 1;
    }
}

} // namespace

BatchEvaluator<RadianceOut> environment_mirror_evaluator(const Scene& scene, glm::vec3 eye, Evaluator lookup) {
    return make_evaluator<RadianceOut>(MirrorView{&scene, eye, lookup}, &environment_mirrors);
}

void draw_environment_background(const Scene& scene, const View& view, Image& image, Evaluator lookup) {
    if (!scene.environment.present()) return;
    glm::dmat4 inverse_vp = glm::inverse(glm::dmat4(view.view_projection));
    auto it = image.aovs.find("object_id");
    const float* object_id = it == image.aovs.end() ? nullptr : it->second.data.data();
    tbb::parallel_for(0, image.height, [&](int y) {
        for (int x = 0; x < image.width; ++x) {
            std::size_t i = image.index(x, y);
            if (object_id ? object_id[i] >= 0.0f : image.rgba[i].a != 0.0f) continue;
            glm::vec3 c = environment_background(scene, inverse_vp, x, y, image.width, image.height, lookup);
            image.rgba[i] = glm::vec4(c, 0.0f);
        }
    });
}

glm::vec3 environment_background(const Scene& scene, const glm::dmat4& inverse_view_projection, int x, int y,
                                 int width, int height, Evaluator lookup) {
    glm::dvec2 ndc = pixel_to_ndc(double(x) + 0.5, double(y) + 0.5, width, height);
    glm::vec3 d(primary_direction(inverse_view_projection, ndc));
    return environment_radiance(scene, d, lookup);
}

} // namespace rt::raster
