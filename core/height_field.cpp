#include "core/height_field.h"

#include "core/shapes.h"

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rt {

namespace {

constexpr double pi = std::numbers::pi;

// Catmull-Rom weights of the four samples around a point at fraction t in [0, 1] between samples 1 and 2,
// and their derivatives d/dt.
void catmull_rom(double t, double w[4], double dw[4]) {
    double t2 = t * t, t3 = t2 * t;
    w[0] = 0.5 * (-t3 + 2 * t2 - t), w[1] = 0.5 * (3 * t3 - 5 * t2 + 2);
    w[2] = 0.5 * (-3 * t3 + 4 * t2 + t), w[3] = 0.5 * (t3 - t2);
    dw[0] = 0.5 * (-3 * t2 + 4 * t - 1), dw[1] = 0.5 * (9 * t2 - 10 * t);
    dw[2] = 0.5 * (-9 * t2 + 8 * t + 1), dw[3] = 0.5 * (3 * t2 - 2 * t);
}

struct ImageSample {
    double value = 0.0;
    glm::dvec2 d_uv{0.0};  // (dg/du, dg/dv)
};

// g and its uv gradient at uv: bicubic Catmull-Rom through the texel centres ((i + 0.5) / width, ...), indices
// clamped at the borders.
ImageSample sample_image(const HeightImage& img, glm::dvec2 uv) {
    ImageSample s;
    if (img.width <= 0 || img.height <= 0) return s;
    double x = uv.x * img.width - 0.5, y = uv.y * img.height - 0.5;
    double fx = std::floor(x), fy = std::floor(y);
    double wx[4], dwx[4], wy[4], dwy[4];
    catmull_rom(x - fx, wx, dwx);
    catmull_rom(y - fy, wy, dwy);
    for (int b = 0; b < 4; ++b) {
        int j = std::clamp(int(fy) - 1 + b, 0, img.height - 1);
        for (int a = 0; a < 4; ++a) {
            int i = std::clamp(int(fx) - 1 + a, 0, img.width - 1);
            double g = img.values[std::size_t(j) * std::size_t(img.width) + std::size_t(i)];
            s.value += wx[a] * wy[b] * g;
            s.d_uv.x += dwx[a] * wy[b] * g * img.width;   // dx/du = width
            s.d_uv.y += wx[a] * dwy[b] * g * img.height;  // dy/dv = height
        }
    }
    return s;
}

// (dh/du, dh/dv) of the pattern.
glm::dvec2 uv_gradient(const HeightFieldParams& p, glm::dvec2 uv) {
    double A = p.amplitude, f = p.frequency;
    if (p.pattern == HeightPattern::image) return A * sample_image(p.image, uv).d_uv;
    if (p.pattern == HeightPattern::sinusoid) {
        double su = std::sin(2 * pi * f * uv.x), sv = std::sin(2 * pi * f * uv.y);
        double cu = std::cos(2 * pi * f * uv.x), cv = std::cos(2 * pi * f * uv.y);
        return {A * 2 * pi * f * cu * sv, A * 2 * pi * f * su * cv};
    }
    double su = std::sin(pi * f * uv.x), sv = std::sin(pi * f * uv.y);
    // d/du sin^2(pi f u) = pi f sin(2 pi f u)
    return {A * pi * f * std::sin(2 * pi * f * uv.x) * sv * sv, A * pi * f * std::sin(2 * pi * f * uv.y) * su * su};
}

glm::vec3 tangent_space_normal(const HeightFieldParams& p, glm::dvec2 uv) {
    glm::dvec2 g = height_gradient(p, uv);
    return glm::vec3(glm::normalize(glm::dvec3(-g.x, g.y, 1.0)));
}

} // namespace

double height(const HeightFieldParams& p, glm::dvec2 uv) {
    double A = p.amplitude, f = p.frequency;
    if (p.pattern == HeightPattern::image) return A * sample_image(p.image, uv).value;
    if (p.pattern == HeightPattern::sinusoid) return A * std::sin(2 * pi * f * uv.x) * std::sin(2 * pi * f * uv.y);
    double su = std::sin(pi * f * uv.x), sv = std::sin(pi * f * uv.y);
    return A * su * su * sv * sv;
}

glm::dvec2 height_gradient(const HeightFieldParams& p, glm::dvec2 uv) {
    glm::dvec2 g = uv_gradient(p, uv);
    return {g.x / double(p.size.x), g.y / double(p.size.y)};  // du/dx = 1 / size.x, dv/dz = 1 / size.y
}

glm::dvec3 height_normal(const HeightFieldParams& p, glm::dvec2 uv) {
    glm::dvec2 g = height_gradient(p, uv);
    return glm::normalize(glm::dvec3(-g.x, 1.0, -g.y));
}

Mesh make_fine_mesh(const HeightFieldParams& p) {
    Mesh mesh = make_plane(p.size, glm::vec2(1.0f), p.fine_subdivisions);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        glm::dvec2 uv(mesh.uvs[i]);
        mesh.positions[i].y = float(height(p, uv));
        mesh.normals[i] = glm::vec3(height_normal(p, uv));
    }
    return mesh;
}

float quantise(float c, int bits) {
    float levels = float((1u << unsigned(bits)) - 1u);
    return std::round(std::clamp(c, 0.0f, 1.0f) * levels) / levels;
}

Texture bake_normal_map(const HeightFieldParams& p, const std::string& name) {
    int res = p.map_resolution;
    Image image(res, res);
    tbb::parallel_for(0, res, [&](int j) {
        for (int i = 0; i < res; ++i) {
            glm::dvec2 uv((i + 0.5) / res, (j + 0.5) / res);
            glm::vec3 c = 0.5f * (tangent_space_normal(p, uv) + 1.0f);
            image.rgba[image.index(i, j)] =
                glm::vec4(quantise(c.x, p.bit_depth), quantise(c.y, p.bit_depth), quantise(c.z, p.bit_depth), 1.0f);
        }
    });
    return make_texture(name, image);
}

} // namespace rt
