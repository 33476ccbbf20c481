#include "core/projector.h"

#include "core/error.h"
#include "core/texture.h"
#include "core/texture_quad.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace rt {

namespace {

bool inside_unit_square(glm::dvec2 st) { return st.x >= 0.0 && st.x <= 1.0 && st.y >= 0.0 && st.y <= 1.0; }

// Bilinear at level 0, clamp-to-edge: the same filter in both renderers (docs/scene-format.md, projectors).
const Sampler projector_sampler{Filter::bilinear, Wrap::clamp, Wrap::clamp};

// The texture-space uv at which projector_texel(scene, p, st) samples the projector image (v = 0 at the top row);
// false where it samples nothing (black).
bool projector_uv(const Projector& p, glm::dvec2 st, glm::vec2& uv) {
    if (!inside_unit_square(st) || p.image < 0) return false;  // NaN fails inside_unit_square too
    uv = glm::vec2(float(st.x), float(1.0 - st.y));
    return true;
}

// The same for projected_texel(scene, p, q) without back-projection.
bool projected_uv(const Projector& p, glm::dvec4 q, glm::vec2& uv) {
    return q.w > 0.0 && projector_uv(p, glm::dvec2(q.x, q.y) / q.w, uv);
}

} // namespace

glm::dmat4 projector_matrix(const Projector& p) {
    glm::dmat4 view = glm::lookAt(glm::dvec3(p.position), glm::dvec3(p.target), glm::dvec3(p.up));
    glm::dmat4 projection = glm::perspective(glm::radians(double(p.fov_y_deg)), double(p.aspect), 0.05, 1e4);
    glm::dmat4 bias = glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(0.5)), glm::dvec3(0.5, 0.5, 1.0));
    return bias * projection * view;
}

glm::vec3 projector_texel(const Scene& scene, const Projector& p, glm::dvec2 st) {
    glm::vec2 uv;
    if (!projector_uv(p, st, uv)) return glm::vec3(0.0f);
    return glm::vec3(sample(scene.textures[std::size_t(p.image)], projector_sampler, uv, 0.0f));
}

glm::vec3 projected_texel(const Scene& scene, const Projector& p, glm::dvec4 q, bool back_projection) {
    if (!(q.w > 0.0) && !(back_projection && q.w != 0.0)) return glm::vec3(0.0f);
    return projector_texel(scene, p, glm::dvec2(q.x, q.y) / q.w);
}

void projected_texels(const Scene& scene, const Projector& p, std::span<const glm::dvec4> q,
                      std::span<glm::vec3> out) {
    RT_CHECK(out.size() == q.size());
    std::size_t k = 0;
    for (; p.image >= 0 && k + 4 <= q.size(); k += 4) {
        glm::vec2 uv[4];
        bool inside = true;
        for (std::size_t i = 0; i < 4; ++i) inside = projected_uv(p, q[k + i], uv[i]) && inside;
        if (!inside) {
            for (std::size_t i = 0; i < 4; ++i) out[k + i] = projected_texel(scene, p, q[k + i]);
            continue;
        }
        glm::vec4 texel[4];
        sample_quad(scene.textures[std::size_t(p.image)], projector_sampler, uv, 0.0f, texel);
        for (std::size_t i = 0; i < 4; ++i) out[k + i] = glm::vec3(texel[i]);
    }
    for (; k < q.size(); ++k) out[k] = projected_texel(scene, p, q[k]);
}

bool in_projector_frustum(glm::dvec4 q) {
    return q.w > 0.0 && inside_unit_square(glm::dvec2(q.x, q.y) / q.w);
}

} // namespace rt
