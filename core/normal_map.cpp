#include "core/normal_map.h"

#include "core/tangents.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include <cmath>

namespace rt {

namespace {

bool usable(glm::vec3 v) {
    float len2 = glm::dot(v, v);
    return len2 > 1e-12f && std::isfinite(len2);
}

// T made orthogonal to unit n (Gram-Schmidt) and normalised; an arbitrary perpendicular when that fails.
glm::vec3 orthonormal_tangent(glm::vec3 n, glm::vec3 t) {
    glm::vec3 o = t - n * glm::dot(n, t);
    return usable(o) ? glm::normalize(o) : any_perpendicular(n);
}

} // namespace

glm::vec3 decode_normal(glm::vec3 rgb, float scale) {
    glm::vec3 m = 2.0f * rgb - 1.0f;
    m.x *= scale;
    m.y *= scale;
    return usable(m) ? glm::normalize(m) : glm::vec3(0.0f);
}

glm::vec3 tangent_to_world(glm::vec3 n, glm::vec4 t, glm::vec3 m) {
    if (!usable(m)) return n;
    glm::vec3 T = orthonormal_tangent(n, glm::vec3(t));
    float w = t.w < 0.0f ? -1.0f : 1.0f;
    glm::vec3 B = glm::cross(n, T) * w;
    glm::vec3 r = m.x * T + m.y * B + m.z * n;
    return usable(r) ? glm::normalize(r) : n;
}

glm::vec3 mapped_normal(const Scene& scene, const Mesh& mesh, const NormalMapInput& in) {
    if (!is_normal_mapped(scene, mesh)) return in.normal;
    const Material& mat = scene.materials[std::size_t(mesh.material)];
    const Texture& tex = scene.textures[std::size_t(mat.normal_texture)];
    glm::vec3 rgb(sample(tex, mat.normal_sampler, in.uv, texture_lod(tex, in.duv_dx, in.duv_dy)));
    glm::vec3 m = decode_normal(rgb, mat.normal_scale);
    if (!usable(m)) return in.normal;
    if (mat.normal_space == NormalSpace::tangent) return tangent_to_world(in.normal, in.tangent, m);
    glm::vec3 r = mesh.object_normal_matrix * m;
    return usable(r) ? glm::normalize(r) : in.normal;
}

} // namespace rt
