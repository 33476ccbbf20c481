#include "core/projector.h"

#include "core/texture.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace rt {

namespace {

bool inside_unit_square(glm::dvec2 st) { return st.x >= 0.0 && st.x <= 1.0 && st.y >= 0.0 && st.y <= 1.0; }

// Bilinear at level 0, clamp-to-edge: the same filter in both renderers (docs/scene-format.md, projectors).
const Sampler projector_sampler{Filter::bilinear, Wrap::clamp, Wrap::clamp};

} // namespace

glm::dmat4 projector_matrix(const Projector& p) {
    glm::dmat4 view = glm::lookAt(glm::dvec3(p.position), glm::dvec3(p.target), glm::dvec3(p.up));
    glm::dmat4 projection = glm::perspective(glm::radians(double(p.fov_y_deg)), double(p.aspect), 0.05, 1e4);
    glm::dmat4 bias = glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(0.5)), glm::dvec3(0.5, 0.5, 1.0));
    return bias * projection * view;
}

glm::vec3 projector_texel(const Scene& scene, const Projector& p, glm::dvec2 st) {
    if (!inside_unit_square(st) || p.image < 0) return glm::vec3(0.0f);  // NaN fails inside_unit_square too
    const Texture& tex = scene.textures[std::size_t(p.image)];
    glm::vec2 uv(float(st.x), float(1.0 - st.y));  // texture space: v = 0 at the top row
    return glm::vec3(sample(tex, projector_sampler, uv, 0.0f));
}

glm::vec3 projected_texel(const Scene& scene, const Projector& p, glm::dvec4 q, bool back_projection) {
    if (!(q.w > 0.0) && !(back_projection && q.w != 0.0)) return glm::vec3(0.0f);
    return projector_texel(scene, p, glm::dvec2(q.x, q.y) / q.w);
}

bool in_projector_frustum(glm::dvec4 q) {
    return q.w > 0.0 && inside_unit_square(glm::dvec2(q.x, q.y) / q.w);
}

} // namespace rt
