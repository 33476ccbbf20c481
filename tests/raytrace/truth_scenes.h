// Scenes built in memory for the ray tracer's tests: a tessellated unit sphere with a closed-form error bound,
// a single triangle, a square facing the camera.
#pragma once

#include "core/scene.h"
#include "core/texture.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>
#include <cstdint>

namespace rt::test {

// A UV sphere of radius 1 centred at the origin: `segments` steps in longitude, `rings` bands in latitude,
// vertices on the sphere with the analytic normals, uv = (longitude, latitude) / (2 pi, pi).
// Each band cell is an isosceles trapezoid, so it is planar and its two triangles share its plane; projecting a
// cell onto its plane of symmetry (the mid-meridian) shows every point of it is at least
//     r_min = cos(pi / segments) * cos(pi / (2 rings))
// from the centre: the mesh lies between the spheres of radius r_min and 1. With rings = segments / 2 this is
// 1 - cos^2(pi / N), twice the chord error 1 - cos(pi / N) of an N-gon, to first order.
inline Mesh unit_sphere(int segments, int rings) {
    Mesh m;
    m.name = "unit_sphere";
    const double pi = glm::pi<double>();
    for (int j = 0; j <= rings; ++j) {
        double theta = pi * double(j) / double(rings);
        for (int i = 0; i <= segments; ++i) {
            double phi = 2.0 * pi * double(i) / double(segments);
            glm::dvec3 p(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
            m.positions.push_back(glm::vec3(p));
            m.normals.push_back(glm::vec3(p));
            m.uvs.push_back(glm::vec2(float(i) / float(segments), float(j) / float(rings)));
        }
    }
    auto id = [&](int i, int j) { return std::uint32_t(j * (segments + 1) + i); };
    for (int j = 0; j < rings; ++j) {
        for (int i = 0; i < segments; ++i) {
            // counter-clockwise seen from outside
            if (j > 0) m.indices.insert(m.indices.end(), {id(i, j), id(i + 1, j), id(i, j + 1)});
            if (j < rings - 1) m.indices.insert(m.indices.end(), {id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    }
    return m;
}

inline double sphere_min_radius(int segments, int rings) {
    const double pi = glm::pi<double>();
    return std::cos(pi / double(segments)) * std::cos(pi / (2.0 * double(rings)));
}

// Closed-form first hit of the ray o + t d (d unit) with the sphere of radius r at the origin; -1 for a miss.
inline double ray_sphere(glm::dvec3 o, glm::dvec3 d, double r) {
    double b = glm::dot(o, d);
    double disc = b * b - (glm::dot(o, o) - r * r);
    return disc < 0.0 ? -1.0 : -b - std::sqrt(disc);
}

// A square of side `size` in the plane z = z0, facing +z, with uv = uv_of(x, y).
template <class UvOf>
Mesh square_z(float size, float z0, UvOf uv_of) {
    Mesh m;
    m.name = "square";
    float h = 0.5f * size;
    m.positions = {{-h, -h, z0}, {h, -h, z0}, {h, h, z0}, {-h, h, z0}};
    m.normals.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));
    for (const glm::vec3& p : m.positions) m.uvs.push_back(uv_of(p.x, p.y));
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

// A square of side `size` in the plane z = z0 facing +z, split into n x n cells of two triangles each.
inline Mesh grid_z(float size, float z0, int n) {
    Mesh m;
    m.name = "grid";
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            m.positions.push_back({size * (float(i) / float(n) - 0.5f), size * (float(j) / float(n) - 0.5f), z0});
    auto id = [&](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            m.indices.insert(m.indices.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.indices.insert(m.indices.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    }
    return m;
}

// A scene with one white Lambertian material and the camera at the origin looking down -z.
inline Scene camera_scene(int width, int height, float fov_y_deg = 60.0f) {
    Scene s;
    s.name = "test";
    s.camera.eye = {0.0f, 0.0f, 0.0f};
    s.camera.target = {0.0f, 0.0f, -1.0f};
    s.camera.up = {0.0f, 1.0f, 0.0f};
    s.camera.fov_y_deg = fov_y_deg;
    s.camera.near = 0.1f;
    s.camera.far = 100.0f;
    s.camera.width = width;
    s.camera.height = height;
    Material white;
    white.name = "white";
    white.diffuse = glm::vec3(1.0f);
    s.materials.push_back(white);
    return s;
}

// A textured unit sphere (`segments` in longitude, half as many rings) in front of a large plane, lit by a point
// light, seen from an oblique camera; part of the image is background.
inline Scene sphere_on_plane(int width, int height, int segments) {
    Scene s = camera_scene(width, height, 45.0f);
    s.camera.eye = {0.4f, 1.2f, 4.0f};
    s.camera.target = {0.0f, 0.0f, 0.0f};
    s.textures.push_back(make_checkerboard("checks", 256, 16, glm::vec4(0.9f, 0.2f, 0.1f, 1.0f), glm::vec4(0.1f, 0.8f, 0.9f, 1.0f)));
    Material textured;
    textured.name = "textured";
    textured.diffuse_texture = 0;
    textured.specular = glm::vec3(0.3f);
    s.materials.push_back(textured);
    Mesh sphere = unit_sphere(segments, segments / 2);
    sphere.material = 1;
    sphere.object_id = 0;
    s.meshes.push_back(sphere);
    Mesh plane = square_z(3.0f, -1.5f, [](float x, float y) { return glm::vec2(x, -y); });
    plane.material = 1;
    plane.object_id = 1;
    s.meshes.push_back(plane);
    Light light;
    light.position = {2.0f, 3.0f, 3.0f};
    s.lights.push_back(light);
    s.background = {0.2f, 0.3f, 0.4f};
    return s;
}

} // namespace rt::test
