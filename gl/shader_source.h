// The GLSL of the gl renderer (gl/shaders/*.glsl, embedded at build time), assembled per pass from the plan:
// only the techniques the plan calls for are compiled in, each from its own file.
#pragma once

#include "core/effect_plan.h"
#include "core/scene.h"

#include <string>
#include <vector>

namespace rt::gl {

// The text of one embedded shader file, e.g. "shadow_15_5_2.glsl"; throws std::logic_error for an unknown name.
const std::string& shader_file(const std::string& name);

// The technique files and what they implement, in the chapter's order: {effect name, file name}.
struct TechniqueShader {
    std::string effect;  // EffectPlan name: texture, normal_map, environment, projector, reflection, shadow
    std::string file;
};
const std::vector<TechniqueShader>& technique_shaders();

// The shading program's sources for `scene` and `plan` (vertex.glsl and main_fragment.glsl with the technique
// files); `shadow_views` is the number of depth views all shadow-casting lights have together.
struct ProgramSource {
    std::string vertex;
    std::string fragment;
};
ProgramSource shading_program(const Scene& scene, const EffectPlan& plan, int shadow_views);
ProgramSource background_program(const Scene& scene);
ProgramSource depth_program();

} // namespace rt::gl
