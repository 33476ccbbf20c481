#include "core/scene.h"

#include <glm/gtc/matrix_transform.hpp>

namespace rt {

glm::mat4 view_matrix(const Camera& c) {
    return glm::lookAt(c.eye, c.target, c.up);
}

glm::mat4 projection_matrix(const Camera& c) {
    float aspect = float(c.width) / float(c.height);
    return glm::perspective(glm::radians(c.fov_y_deg), aspect, c.near, c.far);
}

bool all_meshes_cast_shadows(const Scene& s) {
    for (const Mesh& m : s.meshes)
        if (!m.casts_shadows) return false;
    return true;
}

Scene shadow_casters(const Scene& s) {
    Scene casters;
    casters.materials = s.materials;
    casters.meshes = s.meshes;
    for (Mesh& m : casters.meshes)
        if (!m.casts_shadows) m.indices.clear();
    return casters;
}

std::size_t triangle_count(const Scene& s) {
    std::size_t n = 0;
    for (const Mesh& m : s.meshes) n += m.indices.size() / 3;
    for (const HeightField& h : s.height_fields)
        n += 2 * std::size_t(h.params.subdivisions) * std::size_t(h.params.subdivisions);  // make_plane's
    return n;
}

} // namespace rt
