// The GLSL of the gl renderer (gl/shaders/*.glsl, embedded at build time), assembled per pass from the plan:
// only the techniques the plan calls for are compiled in, each from its own file. What is fixed for a whole
// scene (its lights, shadow views and projectors) or for a material (MaterialVariant) is compiled in as
// constants rather than read from uniforms: llvmpipe runs both sides of a branch on a uniform and reads a
// uniform array at a varying index lane by lane, so a switch left to a uniform costs every fragment.
#pragma once

#include "core/effect_plan.h"
#include "core/scene.h"

#include <string>
#include <vector>

namespace rt::gl {

// The text of one shader file, e.g. "shadow_15_5_2.glsl": the embedded copy, or, when the environment
// variable RASTERTRUTH_GL_SHADERS names a folder holding a file of that name, that file (to try a shader
// without rebuilding; a shader that does not compile is then reported like a bug of ours, exit 5 with the
// driver's info log). Throws std::logic_error for a name that is not embedded.
std::string shader_file(const std::string& name);

// The technique files and what they implement, in the chapter's order: {effect name, file name}.
struct TechniqueShader {
    std::string effect;  // EffectPlan name: texture, normal_map, environment, projector, reflection, shadow
    std::string file;
};
const std::vector<TechniqueShader>& technique_shaders();

// The switches of one draw fixed by its material and mesh (the MAT_* constants of main_fragment.glsl); one
// shading program per variant a scene draws.
struct MaterialVariant {
    bool diffuse_texture = false;       // 15.1: the material has a diffuse texture
    bool normal_texture = false;        // 15.2: the plan maps normals, the material has a map, the mesh has uvs
    bool object_space_normals = false;  // 15.2: the map's vectors are in object space (else tangent space)
    bool vertex_normals = false;        // the mesh has per-vertex normals (else the face normal)
    bool double_sided = false;          // back faces shaded with the flipped normal
    bool mirror = false;                // 15.3: the colour is the reflectance times the reflected radiance
    bool reflection_map = false;        // 15.5.1: a mirror reading its reflection map in this pass
    bool specular = false;              // chapter 14: k_s is not 0 (else Blinn-Phong's power is not computed)
    auto operator<=>(const MaterialVariant&) const = default;
};
MaterialVariant material_variant(const Scene& scene, const EffectPlan& plan, const Mesh& mesh, bool reflection_map);

// The shading program's sources for `scene`, `plan` and one material variant (vertex.glsl and
// main_fragment.glsl with the technique files); `aovs`: the fragment stage also writes the AOV targets
// (WRITE_AOVS), else the colour alone.
struct ProgramSource {
    std::string vertex;
    std::string fragment;
};
ProgramSource shading_program(const Scene& scene, const EffectPlan& plan, const MaterialVariant& material,
                             bool aovs);
ProgramSource background_program(const Scene& scene, bool aovs);
ProgramSource depth_program();

} // namespace rt::gl
