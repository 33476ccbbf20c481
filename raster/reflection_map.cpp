#include "raster/reflection_map.h"

#include "core/shapes.h"
#include "raster/environment_map.h"
#include "raster/pipeline.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <utility>

namespace rt::raster {

namespace {

// GL's cube faces +x, -x, +y, -y, +z, -z: the axis each view looks along and its up vector. With these ups a
// right-handed view's image is table 8.19's face upside down (t grows upwards on screen), see face_job.
const glm::vec3 face_axis[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
const glm::vec3 face_up[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};

bool is_mirror_mesh(const Scene& scene, const Mesh& mesh) {
    return scene.materials[std::size_t(mesh.material)].mirror && !mesh.indices.empty();
}

// Bounds of the geometry of every object that is not a mirror: the default proxy of box_projected.
Bounds non_mirror_bounds(const Scene& scene, const std::vector<int>& mirrors) {
    Bounds b;
    for (const Mesh& mesh : scene.meshes)
        if (!std::binary_search(mirrors.begin(), mirrors.end(), mesh.object_id)) extend(b, mesh);
    return b;
}

// Far plane: just past the scene's farthest corner from the probe, and beyond the near plane.
float far_plane(const Scene& scene, glm::vec3 probe, float near) {
    Bounds b = scene_bounds(scene);
    float far = b.empty() ? 1.0f : glm::length(glm::max(glm::abs(b.lo - probe), glm::abs(b.hi - probe))) * 1.01f;
    return std::max(far, 2.0f * near);
}

// A probe before its faces are rendered: where it looks from, and what shades its faces.
struct ProbeSetup {
    ReflectionProbe probe;
    float far = 1.0f;
    EffectEvaluators evaluators;
};

ProbeSetup setup_probe(const Scene& scene, int object, const Bounds& proxy, const EvaluatorsFrom& evaluators_from) {
    const ReflectionParams& params = scene.reflection;
    ProbeSetup s;
    s.probe.object = object;
    s.probe.centre = params.has_probe ? params.probe : object_bounds(scene, object).centre();
    s.probe.proxy_min = params.has_proxy ? params.proxy_min : proxy.lo;
    s.probe.proxy_max = params.has_proxy ? params.proxy_max : proxy.hi;
    s.far = far_plane(scene, s.probe.centre, params.near);
    if (evaluators_from) s.evaluators = evaluators_from(s.probe.centre);
    return s;
}

// A face's texels in the memory of the last block of `spare` when there is one (a previous render's face: its
// pages are mapped, and no element is cleared unless the block was smaller), else new. Either way the texels'
// values are left to the face's pass, which writes every one.
std::vector<glm::vec4> face_texels(std::vector<std::vector<glm::vec4>>& spare, std::size_t count) {
    std::vector<glm::vec4> texels;
    if (!spare.empty()) texels = std::move(spare.back()), spare.pop_back();
    texels.resize(count);
    return texels;
}

// The cube map of level 0 alone, its six faces sized for rendering: the mirror looks it up bilinearly at level
// 0, so a mip chain would be built for nothing (as a GL program that never samples a lower level does not
// generate one).
CubeMap level0_cube(const std::string& name, int size, std::vector<std::vector<glm::vec4>>& spare) {
    CubeMap cube;
    cube.name = name;
    cube.size = size;
    for (std::size_t f = 0; f < 6; ++f) {
        cube.faces[f].name = name + ".face" + std::to_string(f);
        cube.faces[f].levels.push_back(MipLevel{size, size, face_texels(spare, std::size_t(size) * std::size_t(size))});
    }
    return cube;
}

// Face f's pass, straight into the cube's texels, as GL attaches each face of the cube to the framebuffer: the
// view's image rows run bottom-up in cube-map t (cube_face_view), so row y is texel row size - 1 - y (table
// 8.19's t = 0 at the top), and every texel's alpha is 1.
ViewJob face_job(const Scene& scene, ProbeSetup& s, int f) {
    const ReflectionParams& params = scene.reflection;
    int n = params.cube_size;
    ViewJob job;
    job.view = cube_face_view(s.probe.centre, f, n, params.near, s.far, s.probe.object);
    job.evaluators = &s.evaluators;
    std::vector<glm::vec4>& texels = s.probe.cube.faces[std::size_t(f)].levels[0].texels;
    job.out.width = n;
    job.out.row_stride = -std::ptrdiff_t(n);
    job.out.rgba = texels.data() + std::ptrdiff_t(n - 1) * n;
    return job;
}

// Where the ray p + t r (t >= 0) leaves the box [lo, hi] containing p: the smallest exit distance over the axes.
float exit_distance(glm::vec3 lo, glm::vec3 hi, glm::vec3 p, glm::vec3 r) {
    float t = std::numeric_limits<float>::infinity();
    for (int i = 0; i < 3; ++i) {
        if (r[i] > 0.0f) t = std::min(t, (hi[i] - p[i]) / r[i]);
        if (r[i] < 0.0f) t = std::min(t, (lo[i] - p[i]) / r[i]);
    }
    return t;
}

bool inside(glm::vec3 lo, glm::vec3 hi, glm::vec3 p) {
    return glm::all(glm::greaterThanEqual(p, lo)) && glm::all(glm::lessThanEqual(p, hi));
}

} // namespace

View cube_face_view(glm::vec3 probe, int face, int size, float near, float far, int hidden_object) {
    glm::mat4 view = glm::lookAt(probe, probe + face_axis[face], face_up[face]);
    glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, near, far);
    return {projection * view, size, size, probe, hidden_object};
}

const ReflectionProbe* ReflectionMaps::probe_of(int object) const {
    for (const ReflectionProbe& p : probes)
        if (p.object == object) return &p;
    return nullptr;
}

std::vector<int> mirror_objects(const Scene& scene) {
    std::vector<int> out;
    for (const Mesh& mesh : scene.meshes)
        if (is_mirror_mesh(scene, mesh)) out.push_back(mesh.object_id);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

bool sees_other_geometry(const Scene& scene, int object) {
    for (const Mesh& mesh : scene.meshes)
        if (mesh.object_id != object && !mesh.indices.empty()) return true;
    return false;
}

// Every probe's six faces are rendered as one parallel job (pipeline.h render_views).
ReflectionMaps render_reflection_maps(const Scene& scene, const EvaluatorsFrom& evaluators_from,
                                      std::vector<std::vector<glm::vec4>> spare) {
    std::vector<int> mirrors = mirror_objects(scene);
    Bounds proxy = non_mirror_bounds(scene, mirrors);
    std::vector<ProbeSetup> setups;
    for (int object : mirrors)
        if (sees_other_geometry(scene, object)) setups.push_back(setup_probe(scene, object, proxy, evaluators_from));
    // A probe's faces hide its own mirror: with no other mirror in the scene they show none, and need no mirror
    // radiance (15.3's environment lookup, itself a reflection) per fragment.
    if (mirrors.size() == 1)
        for (ProbeSetup& s : setups) s.evaluators.radiance = {};
    std::vector<ViewJob> jobs;
    for (ProbeSetup& s : setups) {
        s.probe.cube = level0_cube("reflection_" + scene.object_names[std::size_t(s.probe.object)],
                                   scene.reflection.cube_size, spare);
        for (int f = 0; f < 6; ++f) jobs.push_back(face_job(scene, s, f));
    }
    render_views(scene, scene.raster, jobs);
    ReflectionMaps maps;
    for (ProbeSetup& s : setups) maps.probes.push_back(std::move(s.probe));
    maps.passes = 6 * std::uint64_t(setups.size());
    return maps;
}

std::vector<std::vector<glm::vec4>> release_cube_memory(ReflectionMaps& maps) {
    std::vector<std::vector<glm::vec4>> memory;
    for (ReflectionProbe& probe : maps.probes)
        for (Texture& face : probe.cube.faces)
            for (MipLevel& level : face.levels) memory.push_back(std::move(level.texels));
    return memory;
}

glm::vec3 reflection_lookup_direction(const ReflectionProbe& probe, ReflectionMode mode, glm::vec3 position,
                                      glm::vec3 r) {
    if (mode == ReflectionMode::single_viewpoint || !inside(probe.proxy_min, probe.proxy_max, position)) return r;
    float t = exit_distance(probe.proxy_min, probe.proxy_max, position, r);
    if (!std::isfinite(t)) return r;
    glm::vec3 d = position + t * r - probe.centre;
    return glm::dot(d, d) > 1e-20f && std::isfinite(glm::dot(d, d)) ? d : r;
}

glm::vec3 reflection_radiance(const ReflectionProbe& probe, const ReflectionParams& params, const Material& material,
                              glm::vec3 position, glm::vec3 normal, glm::vec3 eye) {
    glm::vec3 r = mirror_direction(position, normal, eye);  // B(v) = reflect(-v, n), eq. 14.1
    glm::vec3 d = reflection_lookup_direction(probe, params.mode, position, r);
    return material.reflectance * glm::vec3(sample_cube(probe.cube, d, Filter::bilinear, 0.0f));
}

Image reflection_map_image(const ReflectionProbe& probe, int max_face_size, Image recycled) {
    int size = std::max(probe.cube.size, 1);
    int step = (size + max_face_size - 1) / max_face_size;
    int out = (size + step - 1) / step;
    Image image = reuse_image(6 * out, out, std::move(recycled));  // every pixel is written below
    for (int f = 0; f < 6; ++f) {
        const std::vector<glm::vec4>& texels = probe.cube.faces[std::size_t(f)].levels[0].texels;
        for (int j = 0; j < out; ++j) {
            const glm::vec4* from = texels.data() + std::size_t(j * step) * std::size_t(size);
            glm::vec4* to = image.rgba.data() + image.index(f * out, j);
            for (int i = 0; i < out; ++i) to[i] = glm::vec4(glm::vec3(from[std::size_t(i * step)]), 1.0f);
        }
    }
    return image;
}

} // namespace rt::raster

namespace rt::raster {

namespace {

struct ReflectionView {
    const Scene* scene = nullptr;
    const ReflectionMaps* maps = nullptr;
    Evaluator environment = Evaluator::approx;
};

void reflection_mirrors(const ReflectionView& v, const FragmentBatch& batch, RadianceOut out) {
    const Scene& scene = *v.scene;
    for (std::size_t k = 0; k < batch.size(); ++k) {
        const Material& m = scene.materials[std::size_t(batch.material[k])];
        if (!m.mirror) continue;
        out.radiance[k] = mapped_mirror_radiance(scene, *v.maps, m, batch.object_id[k], batch.position[k],
                                                 batch.normal[k], scene.camera.eye, v.environment);
        out.override[k] = 1;
    }
}

struct LentMaps {
    const Scene* scene = nullptr;
    ReflectionMaps maps;
    Evaluator environment = Evaluator::approx;
};

void mapped_points(const LentMaps& v, const MirrorBatch& batch, std::span<glm::vec3> out) {
    for (std::size_t k = 0; k < out.size(); ++k) {
        const Material& m = v.scene->materials[std::size_t(batch.material[k])];
        out[k] = mapped_mirror_radiance(*v.scene, v.maps, m, batch.object_id[k], batch.points.position[k],
                                        batch.points.normal[k], batch.eye[k], v.environment);
    }
}

} // namespace

BatchEvaluator<RadianceOut> reflection_map_evaluator(const Scene& scene, const ReflectionMaps& maps,
                                                     Evaluator environment) {
    return make_evaluator<RadianceOut>(ReflectionView{&scene, &maps, environment}, &reflection_mirrors);
}

glm::vec3 mapped_mirror_radiance(const Scene& scene, const ReflectionMaps& maps, const Material& m, int object,
                                 glm::vec3 position, glm::vec3 normal, glm::vec3 eye, Evaluator environment) {
    const ReflectionProbe* probe = maps.probe_of(object);
    return probe ? reflection_radiance(*probe, scene.reflection, m, position, normal, eye)
                 : environment_mirror_radiance(scene, m, position, normal, eye, environment);
}

MirrorRadiance reflection_map_point_evaluator(const Scene& scene, ReflectionMaps maps, Evaluator environment) {
    auto context = std::make_shared<const LentMaps>(LentMaps{&scene, std::move(maps), environment});
    return make_lent_evaluator<MirrorBatch, std::span<glm::vec3>, LentMaps>(context, &mapped_points);
}

} // namespace rt::raster
