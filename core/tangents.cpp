#include "core/tangents.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace rt {

namespace {

// v made orthogonal to unit n; zero when v is (nearly) parallel to n.
glm::dvec3 orthogonal_part(glm::dvec3 v, glm::dvec3 n) { return v - n * glm::dot(n, v); }

glm::dvec3 unit_or_zero(glm::dvec3 v) {
    double len = glm::length(v);
    return len > 1e-20 && std::isfinite(len) ? v / len : glm::dvec3(0.0);
}

// Angle of the triangle at corner p between the edges to a and b, radians; 0 for a zero-length edge.
double corner_angle(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b) {
    glm::dvec3 u = unit_or_zero(a - p), v = unit_or_zero(b - p);
    if (u == glm::dvec3(0.0) || v == glm::dvec3(0.0)) return 0.0;
    return std::acos(std::clamp(glm::dot(u, v), -1.0, 1.0));
}

struct TriangleFrame {
    glm::dvec3 t{0.0};  // dP/du
    glm::dvec3 b{0.0};  // -dP/dv (towards the image's top row)
    bool usable = false;
};

TriangleFrame triangle_frame(const Mesh& mesh, const std::uint32_t* v) {
    glm::dvec3 p0(mesh.positions[v[0]]), p1(mesh.positions[v[1]]), p2(mesh.positions[v[2]]);
    glm::dvec2 w0(mesh.uvs[v[0]]), w1(mesh.uvs[v[1]]), w2(mesh.uvs[v[2]]);
    glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
    glm::dvec2 d1 = w1 - w0, d2 = w2 - w0;
    double det = d1.x * d2.y - d2.x * d1.y;
    TriangleFrame f;
    if (!(std::abs(det) > 1e-20) || glm::length(glm::cross(e1, e2)) == 0.0) return f;
    f.t = (e1 * d2.y - e2 * d1.y) / det;
    f.b = -(e2 * d1.x - e1 * d2.x) / det;
    f.usable = std::isfinite(glm::dot(f.t, f.t)) && std::isfinite(glm::dot(f.b, f.b));
    return f;
}

glm::dvec3 vertex_normal(const Mesh& mesh, const std::uint32_t* v, int k) {
    if (!mesh.normals.empty()) return unit_or_zero(glm::dvec3(mesh.normals[v[k]]));
    glm::dvec3 p0(mesh.positions[v[0]]), p1(mesh.positions[v[1]]), p2(mesh.positions[v[2]]);
    return unit_or_zero(glm::cross(p1 - p0, p2 - p0));
}

glm::vec4 finish(glm::dvec3 n, glm::dvec3 t_sum, glm::dvec3 b_sum) {
    if (n == glm::dvec3(0.0)) n = glm::dvec3(0.0, 0.0, 1.0);
    glm::dvec3 t = unit_or_zero(orthogonal_part(t_sum, n));
    if (t == glm::dvec3(0.0)) return glm::vec4(any_perpendicular(glm::vec3(n)), 1.0f);
    double w = glm::dot(glm::cross(n, t), b_sum) < 0.0 ? -1.0 : 1.0;
    return glm::vec4(glm::vec3(t), float(w));
}

bool needs_tangents(const Scene& scene, const Mesh& mesh) {
    const Material& m = scene.materials[std::size_t(mesh.material)];
    return m.normal_texture >= 0 && m.normal_space == NormalSpace::tangent && !mesh.uvs.empty() &&
           mesh.tangents.empty();
}

} // namespace

glm::vec3 any_perpendicular(glm::vec3 n) {
    // Duff et al. 2017, "Building an orthonormal basis, revisited": continuous except at n.z = -1 exactly.
    float sign = std::copysign(1.0f, n.z);
    float a = -1.0f / (sign + n.z);
    float b = n.x * n.y * a;
    return glm::normalize(glm::vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x));
}

void generate_tangents(Mesh& mesh) {
    std::size_t n = mesh.positions.size();
    std::vector<glm::dvec3> t_sum(n, glm::dvec3(0.0)), b_sum(n, glm::dvec3(0.0));
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const std::uint32_t* v = &mesh.indices[i];
        TriangleFrame f = triangle_frame(mesh, v);
        if (!f.usable) continue;
        for (int k = 0; k < 3; ++k) {
            glm::dvec3 nk = vertex_normal(mesh, v, k);
            glm::dvec3 p(mesh.positions[v[k]]), a(mesh.positions[v[(k + 1) % 3]]), b(mesh.positions[v[(k + 2) % 3]]);
            double angle = corner_angle(p, a, b);
            t_sum[v[k]] += angle * unit_or_zero(orthogonal_part(f.t, nk));
            b_sum[v[k]] += angle * unit_or_zero(orthogonal_part(f.b, nk));
        }
    }
    mesh.tangents.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        glm::dvec3 nv = mesh.normals.empty() ? glm::dvec3(0.0) : unit_or_zero(glm::dvec3(mesh.normals[i]));
        if (nv == glm::dvec3(0.0)) nv = unit_or_zero(glm::cross(t_sum[i], b_sum[i]));
        mesh.tangents[i] = finish(nv, t_sum[i], b_sum[i]);
    }
}

void generate_missing_tangents(Scene& scene) {
    for (Mesh& mesh : scene.meshes)
        if (needs_tangents(scene, mesh)) generate_tangents(mesh);
}

} // namespace rt
