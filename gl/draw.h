// Drawing with the shading program: the scene-wide uniforms (lights, ambient, environment, projectors, shadow
// views) and the meshes with their materials' uniforms and textures. Texture units are fixed (below).
#pragma once

#include "gl/resources.h"
#include "gl/shader_source.h"

#include "core/effect_plan.h"
#include "core/scene.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <map>
#include <vector>

namespace rt::gl {

namespace unit {
inline constexpr int diffuse = 0, normal = 1, environment = 2, reflection = 3, projectors = 4;
inline constexpr int shadows = projectors + int(max_projectors);  // + light index
}

// One depth view of 15.5.2, as the shader needs it (raster/shadow_map.h's ShadowView without its depths).
struct GlShadowView {
    glm::mat4 view{1.0f}, view_projection{1.0f};
    float near = 0.0f, far = 0.0f, texel_slope = 0.0f;
    int size = 0;
};

struct GlShadows {
    std::vector<GlShadowView> views;   // every shadow-casting light's views, in light order
    std::vector<int> first_view;       // per scene light: index of its first view, -1 when it casts no shadow
    std::vector<GLuint> textures;      // per scene light: its depth texture (2D or cube), 0 when none
};

// A reflection map of 15.5.1 for the main pass.
struct GlProbe {
    int object = -1;
    GLuint cube = 0;
    glm::vec3 centre{0.0f}, proxy_min{0.0f}, proxy_max{0.0f};
};

// The shading programs of one render, one per material variant it draws (gl/shader_source.h).
using ShadingPrograms = std::map<MaterialVariant, GLuint>;

// Uniforms that do not change between the draws of one pass, and the textures they name.
void set_scene_uniforms(GLuint program, const Scene& scene, const GpuScene& gpu, const GlShadows& shadows);
// The view's uniforms, on every program of `programs` (leaves the last one in use).
void set_view_uniforms(const ShadingPrograms& programs, const glm::mat4& view, const glm::mat4& view_projection,
                       glm::vec3 eye);

// Draws every mesh (except `hidden_object`'s) with its material's program; mirrors with a probe in `probes`
// read it. Returns the number of triangles submitted.
std::uint64_t draw_meshes(const ShadingPrograms& programs, const Scene& scene, const EffectPlan& plan,
                          const GpuScene& gpu, int hidden_object, const std::vector<GlProbe>& probes);

// Depth-only draw of the meshes that cast shadows (the program has only uViewProjection).
void draw_shadow_casters(const Scene& scene, const GpuScene& gpu);

} // namespace rt::gl
