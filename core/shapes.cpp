#include "core/shapes.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <cmath>
#include <utility>

namespace rt {

namespace {

// A face of n x n quads starting at `corner` (the corner seen top-left from the front), spanned by `right`
// (u from 0 to 1) and `down` (v from 0 to 1). Its front side is cross(down, right).
void add_grid(Mesh& mesh, glm::vec3 corner, glm::vec3 right, glm::vec3 down, int n, glm::vec2 uv_scale) {
    auto base = std::uint32_t(mesh.positions.size());
    glm::vec3 normal = glm::normalize(glm::cross(down, right));
    for (int t = 0; t <= n; ++t) {
        for (int s = 0; s <= n; ++s) {
            glm::vec2 st(float(s) / float(n), float(t) / float(n));
            mesh.positions.push_back(corner + st.x * right + st.y * down);
            mesh.normals.push_back(normal);
            mesh.uvs.push_back(st * uv_scale);
        }
    }
    auto at = [&](int s, int t) { return base + std::uint32_t(t * (n + 1) + s); };
    for (int t = 0; t < n; ++t) {
        for (int s = 0; s < n; ++s) {
            // (s,t) -> (s,t+1) -> (s+1,t) turns from down to right: counter-clockwise seen from the front.
            mesh.indices.insert(mesh.indices.end(), {at(s, t), at(s, t + 1), at(s + 1, t)});
            mesh.indices.insert(mesh.indices.end(), {at(s + 1, t), at(s, t + 1), at(s + 1, t + 1)});
        }
    }
}

// Point on the unit sphere at longitude u and latitude v (both in [0, 1], see shapes.h).
glm::vec3 sphere_point(float u, float v) {
    float theta = glm::pi<float>() * v, phi = glm::two_pi<float>() * u;
    return glm::vec3(-std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
}

void sphere_vertices(Mesh& mesh, float radius, int segments, int rings, glm::vec2 uv_scale) {
    for (int j = 0; j <= rings; ++j) {
        for (int i = 0; i <= segments; ++i) {
            float v = float(j) / float(rings);
            // At the poles each segment gets its own vertex, its u in the middle of the segment.
            bool pole = j == 0 || j == rings;
            float u = (float(i) + (pole ? 0.5f : 0.0f)) / float(segments);
            glm::vec3 n = pole ? glm::vec3(0.0f, j == 0 ? 1.0f : -1.0f, 0.0f) : sphere_point(u, v);
            mesh.positions.push_back(radius * n);
            mesh.normals.push_back(n);
            mesh.uvs.push_back(glm::vec2(u, v) * uv_scale);
        }
    }
}

} // namespace

Mesh make_plane(glm::vec2 size, glm::vec2 uv_scale, int subdivisions) {
    Mesh mesh;
    glm::vec3 corner(-0.5f * size.x, 0.0f, -0.5f * size.y);
    add_grid(mesh, corner, {size.x, 0.0f, 0.0f}, {0.0f, 0.0f, size.y}, subdivisions, uv_scale);
    return mesh;
}

Mesh make_box(glm::vec3 size, glm::vec2 uv_scale, int n) {
    Mesh mesh;
    glm::vec3 h = 0.5f * size;
    glm::vec3 x(size.x, 0, 0), y(0, size.y, 0), z(0, 0, size.z);
    add_grid(mesh, {-h.x, h.y, h.z}, x, -y, n, uv_scale);    // +z, seen from the front
    add_grid(mesh, {h.x, h.y, -h.z}, -x, -y, n, uv_scale);   // -z
    add_grid(mesh, {h.x, h.y, h.z}, -z, -y, n, uv_scale);    // +x
    add_grid(mesh, {-h.x, h.y, -h.z}, z, -y, n, uv_scale);   // -x
    add_grid(mesh, {-h.x, h.y, -h.z}, x, z, n, uv_scale);    // +y, -z edge at the top of the image
    add_grid(mesh, {-h.x, -h.y, h.z}, x, -z, n, uv_scale);   // -y, +z edge at the top of the image
    return mesh;
}

Mesh make_sphere(float radius, int segments, int rings, glm::vec2 uv_scale) {
    Mesh mesh;
    sphere_vertices(mesh, radius, segments, rings, uv_scale);
    auto at = [&](int i, int j) { return std::uint32_t(j * (segments + 1) + i); };
    for (int j = 0; j < rings; ++j) {
        for (int i = 0; i < segments; ++i) {
            // Quad (i..i+1, j..j+1); u grows to the right, v downwards, as in add_grid.
            if (j > 0) mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j)});
            if (j < rings - 1) mesh.indices.insert(mesh.indices.end(), {at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)});
        }
    }
    return mesh;
}

Mesh make_shape(const ShapeParams& shape) {
    switch (shape.type) {
    case ShapeType::plane: return make_plane(shape.plane_size, shape.uv_scale, shape.subdivisions);
    case ShapeType::box: return make_box(shape.box_size, shape.uv_scale, shape.subdivisions);
    case ShapeType::sphere: return make_sphere(shape.radius, shape.segments, shape.rings, shape.uv_scale);
    }
    return {};
}

glm::mat4 object_matrix(const Placement& p) { return object_matrix(p.translate, p.rotate_deg, p.scale); }

glm::mat4 object_matrix(glm::vec3 translate, glm::vec3 rotate_deg, glm::vec3 scale) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), translate);
    m = glm::rotate(m, glm::radians(rotate_deg.z), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(rotate_deg.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(rotate_deg.x), glm::vec3(1, 0, 0));
    return glm::scale(m, scale);
}

void transform_mesh(Mesh& mesh, const glm::mat4& m) {
    glm::mat3 linear(m);
    glm::mat3 normal_matrix = glm::transpose(glm::inverse(linear));
    for (glm::vec3& p : mesh.positions) p = glm::vec3(m * glm::vec4(p, 1.0f));
    for (glm::vec3& n : mesh.normals) {
        glm::vec3 t = normal_matrix * n;
        float len = glm::length(t);
        n = len > 0.0f ? t / len : n;
    }
    // Tangents are directions along the surface: they transform with m itself. A mirror reverses the frame's
    // handedness, so w flips and bitangent = cross(n, t) * w still points along the transformed -dP/dv.
    float handedness = glm::determinant(linear) < 0.0f ? -1.0f : 1.0f;
    for (glm::vec4& t : mesh.tangents) {
        glm::vec3 d = linear * glm::vec3(t);
        float len = glm::length(d);
        t = glm::vec4(len > 0.0f ? d / len : glm::vec3(t), t.w * handedness);
    }
    mesh.object_normal_matrix = normal_matrix * mesh.object_normal_matrix;
    if (glm::determinant(linear) < 0.0f)
        for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
}

void make_flat_normals(Mesh& mesh) {
    Mesh flat;
    flat.name = mesh.name, flat.material = mesh.material, flat.object_id = mesh.object_id;
    flat.casts_shadows = mesh.casts_shadows, flat.object_normal_matrix = mesh.object_normal_matrix;
    // Tangents are dropped: glTF 2.0 says supplied tangents are ignored when normals are absent.
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        glm::vec3 p[3];
        for (int k = 0; k < 3; ++k) p[k] = mesh.positions[mesh.indices[i + std::size_t(k)]];
        glm::vec3 c = glm::cross(p[1] - p[0], p[2] - p[0]);
        glm::vec3 n = glm::length(c) > 0.0f ? glm::normalize(c) : glm::vec3(0, 0, 1);
        for (int k = 0; k < 3; ++k) {
            flat.indices.push_back(std::uint32_t(flat.positions.size()));
            flat.positions.push_back(p[k]);
            flat.normals.push_back(n);
            if (!mesh.uvs.empty()) flat.uvs.push_back(mesh.uvs[mesh.indices[i + std::size_t(k)]]);
        }
    }
    mesh = std::move(flat);
}

void extend(Bounds& b, const Mesh& mesh) {
    for (const glm::vec3& p : mesh.positions) b.lo = glm::min(b.lo, p), b.hi = glm::max(b.hi, p);
}

Bounds scene_bounds(const Scene& scene) {
    Bounds b;
    for (const Mesh& mesh : scene.meshes) extend(b, mesh);
    return b;
}

Bounds object_bounds(const Scene& scene, int object) {
    Bounds b;
    for (const Mesh& mesh : scene.meshes)
        if (mesh.object_id == object) extend(b, mesh);
    return b;
}

} // namespace rt
