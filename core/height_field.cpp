#include "core/height_field.h"

#include "core/shapes.h"
#include "core/timing.h"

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

namespace {

// (a) for the truth: the fine displaced mesh in world space.
Mesh fine_mesh_of(const HeightField& h) {
    Mesh fine = make_fine_mesh(h.params);
    transform_mesh(fine, h.object_to_world);
    fine.name = h.name + "/fine";
    fine.material = h.material, fine.object_id = h.object_id;
    return fine;
}

// The coarse mesh's material: the object's, with the baked map (texture index `texture`) as its tangent-space
// normal texture.
Material baked_material(const Scene& scene, const HeightField& h, int texture) {
    Material m = scene.materials[std::size_t(h.material)];
    m.name = h.name + "/normal_mapped";
    m.normal_texture = texture;
    m.normal_sampler = Sampler{h.normal_filter, Wrap::clamp, Wrap::clamp};
    m.normal_scale = 1.0f;
    m.normal_space = NormalSpace::tangent;
    return m;
}

// The coarse mesh's material for the raster's exact normals: the object's, without a normal map.
Material unmapped_material(const Scene& scene, const HeightField& h) {
    Material m = scene.materials[std::size_t(h.material)];
    m.name = h.name + "/exact_normals";
    m.normal_texture = -1;
    return m;
}

// (b) for the raster: the baked map (unless `bake` is false), its material and the coarse rectangle in world
// space, added to `out`.
void add_coarse_mesh(Scene& out, const HeightField& h, bool bake) {
    if (bake) {
        out.textures.push_back(bake_normal_map(h.params, h.name + "/normal_map"));
        out.materials.push_back(baked_material(out, h, int(out.textures.size() - 1)));
    } else {
        out.materials.push_back(unmapped_material(out, h));
    }
    Mesh coarse = make_plane(h.params.size, glm::vec2(1.0f), h.params.subdivisions);
    coarse.tangents.assign(coarse.positions.size(), glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));  // T = +x, B = -z (above)
    transform_mesh(coarse, h.object_to_world);
    coarse.name = h.name + "/coarse";
    coarse.material = int(out.materials.size() - 1), coarse.object_id = h.object_id;
    out.meshes.push_back(std::move(coarse));
    out.built.coarse_meshes.push_back({int(out.meshes.size() - 1), h.params, h.object_to_world});
}

} // namespace

Scene with_height_field_geometry(const Scene& scene, GeometryFor r) {
    Scene out = scene;
    out.height_fields.clear();
    for (const HeightField& h : scene.height_fields) {
        Clock::time_point start = Clock::now();
        if (r == GeometryFor::truth) {
            out.meshes.push_back(fine_mesh_of(h));
            out.built.fine_mesh_triangles += out.meshes.back().indices.size() / 3;
            out.built.fine_mesh_ms += ms_since(start);
        } else if (r == GeometryFor::raster) {
            add_coarse_mesh(out, h, true);
            out.built.baked_texels += std::uint64_t(h.params.map_resolution) * std::uint64_t(h.params.map_resolution);
            out.built.normal_map_bake_ms += ms_since(start);
        } else {
            add_coarse_mesh(out, h, false);
        }
        out.built.height_field_objects.push_back(h.object_id);
    }
    std::sort(out.built.height_field_objects.begin(), out.built.height_field_objects.end());
    return out;
}

const Scene& height_field_geometry(const Scene& scene, GeometryFor r, Scene& storage) {
    if (scene.height_fields.empty()) return scene;
    storage = with_height_field_geometry(scene, r);
    return storage;
}

bool has_height_fields(const Scene& scene) {
    return !scene.height_fields.empty() || !scene.built.height_field_objects.empty();
}

} // namespace rt
