#include "core/shading.h"

#include "core/texture_reference.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace rt {

namespace {

struct Incidence {
    glm::vec3 l{0.0f};  // unit direction from the point towards the light
    glm::vec3 E{0.0f};  // irradiance on a surface facing the light, linear RGB
};

// glTF KHR_lights_punctual spot falloff: 1 inside the inner cone, 0 outside the outer, smooth in between.
float spot_factor(const Light& light, glm::vec3 l) {
    float cos_outer = std::cos(glm::radians(light.outer_cone_deg));
    float cos_inner = std::cos(glm::radians(light.inner_cone_deg));
    float cd = glm::dot(-l, light.direction);
    float t = std::clamp((cd - cos_outer) / std::max(cos_inner - cos_outer, 1e-4f), 0.0f, 1.0f);
    return t * t;
}

Incidence incidence(const Light& light, glm::vec3 position) {
    glm::vec3 radiance = light.intensity * light.color;
    ToLight t = to_light(light, position);
    if (light.type == LightType::directional) return {t.l, radiance};
    float dist2 = std::max(t.distance2, 1e-12f);
    float falloff = light.type == LightType::spot ? spot_factor(light, t.l) : 1.0f;
    return {t.l, radiance * (falloff / dist2)};
}

// Diffuse light of the projectors (15.4): each a point light at its position with radiant colour
// intensity * projected[j].
glm::vec3 projector_light(const Scene& scene, const SurfacePoint& p, glm::vec3 kd,
                          std::span<const glm::vec3> projected) {
    glm::vec3 sum(0.0f);
    for (std::size_t j = 0; j < projected.size() && j < scene.projectors.size(); ++j) {
        if (projected[j] == glm::vec3(0.0f)) continue;
        glm::vec3 d = scene.projectors[j].position - p.position;
        float dist2 = std::max(glm::dot(d, d), 1e-12f);
        float n_dot_l = glm::dot(p.normal, d) / std::sqrt(dist2);
        if (n_dot_l > 0.0f) sum += (scene.projectors[j].intensity * n_dot_l / dist2) * projected[j];
    }
    return kd * sum;
}

} // namespace

glm::vec3 diffuse_albedo(const Scene& scene, const SurfacePoint& p) {
    const Material& m = scene.materials[std::size_t(p.material)];
    if (m.diffuse_texture < 0) return m.diffuse;
    const Texture& tex = scene.textures[std::size_t(m.diffuse_texture)];
    if (p.footprint_mean) return m.diffuse * glm::vec3(sample_footprint(tex, m.sampler, p.uv, p.duv_dx, p.duv_dy));
    return m.diffuse * glm::vec3(sample(tex, m.sampler, p.uv, diffuse_lod(tex, p)));
}

glm::vec3 environment_radiance(const Scene& scene, glm::vec3 direction, Evaluator lookup) {
    const Environment& env = scene.environment;
    if (!env.present()) return scene.background;
    if (lookup == Evaluator::approx) return env.intensity * glm::vec3(sample_cube(env.cube, direction, env.filter, 0.0f));
    if (!env.latlong.empty()) return env.intensity * glm::vec3(sample_latlong(env.latlong, direction));
    const CubeMap& source = env.source_cube.size > 0 ? env.source_cube : env.cube;
    return env.intensity * glm::vec3(sample_cube(source, direction, Filter::bilinear, 0.0f));
}

glm::vec3 mirror_reflect(glm::vec3 d, glm::vec3 n) {
    glm::vec3 r = d - 2.0f * glm::dot(d, n) * n;
    float len = glm::length(r);
    return (std::isfinite(len) && len > 0.0f) ? r / len : n;
}

namespace {

// Blinn-Phong's k_s (n . h)^shininess. A material without specular (most of the chapter's) skips the power, which
// is a tenth of the shading's cost: k_s = 0 times the power (finite, in [0, 1]) is +0, so the sum keeps its bits.
glm::vec3 specular_term(const Material& m, glm::vec3 n, glm::vec3 l, glm::vec3 v) {
    if (m.specular == glm::vec3(0.0f)) return glm::vec3(0.0f);
    glm::vec3 h = glm::normalize(l + v);
    return m.specular * std::pow(std::max(0.0f, glm::dot(n, h)), m.shininess);
}

} // namespace

glm::vec3 shade(const Scene& scene, const SurfacePoint& p, glm::vec3 eye, std::span<const float> light_visibility,
                std::span<const glm::vec3> projected) {
    const Material& m = scene.materials[std::size_t(p.material)];
    glm::vec3 kd = diffuse_albedo(scene, p);
    bool specular = m.specular != glm::vec3(0.0f);  // else specular_term() needs no v
    glm::vec3 v = specular ? glm::normalize(eye - p.position) : glm::vec3(0.0f);
    glm::vec3 color = scene.ambient * kd;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        float visibility = light_visibility.empty() ? 1.0f : light_visibility[i];
        if (visibility <= 0.0f) continue;
        Incidence in = incidence(scene.lights[i], p.position);
        float n_dot_l = glm::dot(p.normal, in.l);
        if (n_dot_l <= 0.0f) continue;
        color += visibility * in.E * (kd * n_dot_l + specular_term(m, p.normal, in.l, v));
    }
    if (!projected.empty()) color += projector_light(scene, p, kd, projected);
    return color;
}

} // namespace rt
