#include "gl/draw.h"

#include "gl/program.h"

#include "core/projector.h"

#include <fmt/format.h>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace rt::gl {

namespace {

std::string at(const char* name, std::size_t i) { return fmt::format("{}[{}]", name, i); }

void set_lights(GLuint p, const Scene& scene) {
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        set(p, at("uLightPosition", i).c_str(), l.position);
        set(p, at("uLightDirection", i).c_str(), l.direction);
        set(p, at("uLightRadiance", i).c_str(), l.intensity * l.color);
        glUniform2f(glGetUniformLocation(p, at("uLightCones", i).c_str()), std::cos(glm::radians(l.outer_cone_deg)),
                    std::cos(glm::radians(l.inner_cone_deg)));
    }
    set(p, "uAmbient", scene.ambient);
}

void set_environment(GLuint p, const Scene& scene, const GpuScene& gpu) {
    set(p, "uEnvironmentIntensity", scene.environment.intensity);
    set(p, "uBackground", scene.background);
    set(p, "uEnvironment", unit::environment);
    glActiveTexture(GL_TEXTURE0 + unit::environment);
    glBindTexture(GL_TEXTURE_CUBE_MAP, gpu.environment);
}

void set_projectors(GLuint p, const Scene& scene, const GpuScene& gpu) {
    for (std::size_t j = 0; j < scene.projectors.size() && j < max_projectors; ++j) {
        const Projector& pr = scene.projectors[j];
        set(p, at("uProjectorMatrix", j).c_str(), glm::mat4(projector_matrix(pr)));
        set(p, at("uProjectorPosition", j).c_str(), pr.position);
        set(p, at("uProjectorIntensity", j).c_str(), pr.intensity);
        int u = unit::projectors + int(j);
        set(p, at("uProjectorImage", j).c_str(), u);
        glActiveTexture(GLenum(GL_TEXTURE0 + u));
        glBindTexture(GL_TEXTURE_2D, pr.image >= 0 ? gpu.textures[std::size_t(pr.image)] : 0);
        glBindSampler(GLuint(u), gpu.projector_sampler);
    }
}

// Tolerance reach of raster/shadow_map.cpp: how far the compared texels lie from the point.
float tap_reach(const ShadowMapParams& s) {
    if (s.filter == ShadowFilter::none) return 1.0f;
    return float(1 + s.pcf_radius) + (s.filter == ShadowFilter::bilinear ? 0.5f : 0.0f);
}

void set_shadow_views(GLuint p, const GlShadows& shadows) {
    for (std::size_t v = 0; v < shadows.views.size(); ++v) {
        const GlShadowView& s = shadows.views[v];
        set(p, at("uShadowView", v).c_str(), s.view);
        set(p, at("uShadowViewProjection", v).c_str(), s.view_projection);
        set(p, at("uShadowInverse", v).c_str(), glm::inverse(s.view_projection));
        set(p, at("uShadowFrustum", v).c_str(), glm::vec4(s.near, s.far, s.texel_slope, float(s.size)));
    }
}

void set_shadows(GLuint p, const Scene& scene, const GlShadows& shadows) {
    set_shadow_views(p, shadows);
    for (std::size_t i = 0; i < shadows.first_view.size(); ++i) {
        if (shadows.first_view[i] < 0) continue;
        const ShadowMapParams& s = scene.lights[i].shadow;
        set(p, at("uShadowParams", i).c_str(), glm::vec4(s.bias, s.slope_bias, s.normal_offset, tap_reach(s)));
        int u = unit::shadows + int(i);
        set(p, fmt::format("uShadowMap{}", i).c_str(), u);
        glActiveTexture(GLenum(GL_TEXTURE0 + u));
        glBindTexture(scene.lights[i].type == LightType::point ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D, shadows.textures[i]);
    }
}

void bind_texture(int u, GLuint texture, GLuint sampler) {
    glActiveTexture(GLenum(GL_TEXTURE0 + u));
    glBindTexture(GL_TEXTURE_2D, texture);
    glBindSampler(GLuint(u), sampler);
}

void set_material(GLuint p, const Scene& scene, const GpuScene& gpu, const Mesh& mesh) {
    std::size_t mi = std::size_t(mesh.material);
    const Material& m = scene.materials[mi];
    set(p, "uDiffuse", m.diffuse);
    if (m.diffuse_texture >= 0) bind_texture(unit::diffuse, gpu.textures[std::size_t(m.diffuse_texture)], gpu.diffuse_samplers[mi]);
    set(p, "uSpecular", m.specular);
    set(p, "uShininess", m.shininess);
    set(p, "uReflectance", m.reflectance);
    bool mapped = m.normal_texture >= 0 && !mesh.uvs.empty();
    if (mapped) bind_texture(unit::normal, gpu.textures[std::size_t(m.normal_texture)], gpu.normal_samplers[mi]);
    set(p, "uNormalScale", m.normal_scale);
    set(p, "uObjectNormalMatrix", mesh.object_normal_matrix);
    set(p, "uObjectId", float(mesh.object_id));
}

const GlProbe* probe_of(const std::vector<GlProbe>& probes, int object) {
    const GlProbe* probe = nullptr;
    for (const GlProbe& g : probes)
        if (g.object == object) probe = &g;
    return probe;
}

void set_probe(GLuint p, const GlProbe* probe) {
    if (!probe) return;
    set(p, "uProbeCentre", probe->centre);
    set(p, "uProxyMin", probe->proxy_min);
    set(p, "uProxyMax", probe->proxy_max);
    set(p, "uReflectionMap", unit::reflection);
    glActiveTexture(GL_TEXTURE0 + unit::reflection);
    glBindTexture(GL_TEXTURE_CUBE_MAP, probe->cube);
}

} // namespace

void set_scene_uniforms(GLuint p, const Scene& scene, const GpuScene& gpu, const GlShadows& shadows) {
    set(p, "uDiffuseTexture", unit::diffuse);
    set(p, "uNormalTexture", unit::normal);
    set(p, "uReflectionMap", unit::reflection);
    set_lights(p, scene);
    set_environment(p, scene, gpu);
    set_projectors(p, scene, gpu);
    set_shadows(p, scene, shadows);
}

void set_view_uniforms(const ShadingPrograms& programs, const glm::mat4& view, const glm::mat4& view_projection,
                       glm::vec3 eye) {
    for (const auto& [variant, p] : programs) {
        glUseProgram(p);
        set(p, "uView", view);
        set(p, "uViewProjection", view_projection);
        set(p, "uEye", eye);
    }
}

std::uint64_t draw_meshes(const ShadingPrograms& programs, const Scene& scene, const EffectPlan& plan,
                          const GpuScene& gpu, int hidden_object, const std::vector<GlProbe>& probes) {
    std::uint64_t triangles = 0;
    GLuint current = 0;
    for (const GpuMesh& g : gpu.meshes) {
        const Mesh& mesh = scene.meshes[std::size_t(g.mesh)];
        if (mesh.object_id == hidden_object) continue;
        const GlProbe* probe = probe_of(probes, mesh.object_id);
        GLuint p = programs.at(material_variant(scene, plan, mesh, probe != nullptr));
        if (p != current) glUseProgram(p);
        current = p;
        set_material(p, scene, gpu, mesh);
        set_probe(p, probe);
        glBindVertexArray(g.vao);
        glDrawElements(GL_TRIANGLES, g.index_count, GL_UNSIGNED_INT, nullptr);
        triangles += std::uint64_t(g.index_count / 3);
    }
    glBindVertexArray(0);
    return triangles;
}

void draw_shadow_casters(const Scene& scene, const GpuScene& gpu) {
    for (const GpuMesh& g : gpu.meshes) {
        if (!scene.meshes[std::size_t(g.mesh)].casts_shadows) continue;
        glBindVertexArray(g.vao);
        glDrawElements(GL_TRIANGLES, g.index_count, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
}

} // namespace rt::gl
