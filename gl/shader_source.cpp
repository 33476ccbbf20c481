#include "gl/shader_source.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>

namespace rt::gl {

namespace {

const std::map<std::string, std::string>& files() {
    static const std::map<std::string, std::string> embedded = {
#include "shaders.inc"
    };
    return embedded;
}

bool point_light(const Light& l) { return l.type == LightType::point; }

const char* glsl_bool(bool b) { return b ? "true" : "false"; }

// The depth views all shadow-casting lights have together (six per point light), in light order.
int shadow_view_count(const Scene& scene, const EffectPlan& plan) {
    int n = 0;
    for (const Light& l : scene.lights)
        if (plan.shadow && l.cast_shadows) n += point_light(l) ? 6 : 1;
    return n;
}

// Whether light l's shadow lookup takes the point's projection from the vertex stage (shadow_15_5_2.glsl
// `projected`, vertex.glsl vShadowClip): a spot or directional shadow caster without a normal offset.
bool projected_lookup(const Light& l) { return l.cast_shadows && !point_light(l) && l.shadow.normal_offset == 0.0f; }

// The views of the lights whose lookups are projected (one each), in light order; views are numbered as
// gl/gl.h's shadow pass lays them out: shadow-casting lights in order, six per point light.
std::vector<int> projected_views(const Scene& scene, const EffectPlan& plan) {
    std::vector<int> views;
    int first_view = 0;
    for (const Light& l : scene.lights) {
        if (!plan.shadow || !l.cast_shadows) continue;
        if (projected_lookup(l)) views.push_back(first_view);
        first_view += point_light(l) ? 6 : 1;
    }
    return views;
}

// NUM_PROJECTED_SHADOWS and PROJECTED_SHADOW_VIEWS, the view of each vShadowClip[k] (vertex.glsl).
std::string projected_defines(const Scene& scene, const EffectPlan& plan) {
    std::vector<int> views = projected_views(scene, plan);
    std::string list;
    for (int v : views) list += fmt::format("{}{}", list.empty() ? "" : ", ", v);
    return fmt::format("#define NUM_PROJECTED_SHADOWS {}\n#define PROJECTED_SHADOW_VIEWS int[{}]({})\n", views.size(),
                       std::max<std::size_t>(1, views.size()), list.empty() ? "0" : list);
}

// Each light's type as GLSL (0 point, 1 spot, 2 directional), comma-separated; "0" for a scene without lights.
std::string light_types(const Scene& scene) {
    std::string s;
    for (const Light& l : scene.lights)
        s += fmt::format("{}{}", s.empty() ? "" : ", ", l.type == LightType::point ? 0 : l.type == LightType::spot ? 1 : 2);
    return s.empty() ? "0" : s;
}

// #version and the scene's and plan's switches. INTERP: `noperspective` for affine interpolation (13.3).
std::string preamble(const Scene& scene, const EffectPlan& plan, const char* stage, bool aovs) {
    std::string s = "#version 330 core\n";
    s += fmt::format("#define {}\n", stage);
    if (aovs) s += "#define WRITE_AOVS\n";
    bool affine = scene.raster.interpolation == Interpolation::affine;
    s += fmt::format("#define INTERP {}\n", affine ? "noperspective" : "");
    s += fmt::format("#define LIGHT_COUNT {}\n", scene.lights.size());
    s += fmt::format("#define NUM_LIGHTS {}\n", std::max<std::size_t>(1, scene.lights.size()));
    s += "#define LIGHT_TYPES int[NUM_LIGHTS](" + light_types(scene) + ")\n";
    s += fmt::format("#define NUM_PROJECTORS {}\n", plan.projector ? scene.projectors.size() : 0);
    s += fmt::format("#define NUM_SHADOW_VIEWS {}\n", std::max(1, shadow_view_count(scene, plan)));
    s += fmt::format("#define HAS_ENVIRONMENT {}\n", glsl_bool(scene.environment.present()));
    s += fmt::format("#define BOX_PROJECTED {}\n", glsl_bool(scene.reflection.mode == ReflectionMode::box_projected));
    if (plan.normal_map) s += "#define HAS_NORMAL_MAP\n";
    if (plan.reflection) s += "#define HAS_REFLECTION\n";
    if (plan.shadow) s += "#define HAS_SHADOW\n";
    return s + projected_defines(scene, plan);
}

std::string material_defines(const MaterialVariant& m) {
    return fmt::format("#define MAT_DIFFUSE_TEXTURE {}\n#define MAT_NORMAL_TEXTURE {}\n#define MAT_OBJECT_SPACE_NORMALS {}\n"
                       "#define MAT_VERTEX_NORMALS {}\n#define MAT_DOUBLE_SIDED {}\n#define MAT_MIRROR {}\n"
                       "#define MAT_REFLECTION_MAP {}\n#define MAT_SPECULAR {}\n",
                       glsl_bool(m.diffuse_texture), glsl_bool(m.normal_texture), glsl_bool(m.object_space_normals),
                       glsl_bool(m.vertex_normals), glsl_bool(m.double_sided), glsl_bool(m.mirror),
                       glsl_bool(m.reflection_map), glsl_bool(m.specular));
}

// light_visibility(i, p, n): each shadow-casting light's own sampler, first view, radius, tap kind, whether
// it has a normal offset and a slope-scaled tolerance and (spot, directional) its vertex stage's projection, as
// constants (GLSL 3.30 indexes sampler arrays by constants only, so the dispatch is written out per light).
// Views are numbered as gl/gl.h's shadow pass lays them out: lights in order, six per point light.
std::string visibility_glue(const Scene& scene, const EffectPlan& plan) {
    std::string decl, body;
    int first_view = 0, projected = 0;
    for (std::size_t i = 0; plan.shadow && i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        if (!l.cast_shadows) continue;
        int radius = l.shadow.filter == ShadowFilter::none ? 0 : l.shadow.pcf_radius;
        bool linear = l.shadow.filter == ShadowFilter::bilinear;
        decl += fmt::format("uniform {} uShadowMap{};\n", point_light(l) ? "samplerCubeShadow" : "sampler2DShadow", i);
        std::string vertex_stage = !point_light(l) ? ", false, vec4(0.0), 0.0" : "";
        if (projected_lookup(l)) vertex_stage = fmt::format(", true, vShadowClip[{0}], vShadowDepth[{0}]", projected++);
        body += fmt::format("    if (i == {0}) return {1}(uShadowMap{0}, {0}, {2}, {3}, {4}, {5}, {6}{7}, p, n);\n", i,
                            point_light(l) ? "shadow_cube" : "shadow_2d", first_view, radius, glsl_bool(linear),
                            glsl_bool(l.shadow.normal_offset != 0.0f), glsl_bool(l.shadow.slope_bias != 0.0f),
                            vertex_stage);
        first_view += point_light(l) ? 6 : 1;
    }
    return decl + "float light_visibility(int i, vec3 p, vec3 n) {\n" + body + "    return 1.0;\n}\n";
}

// all_projector_light(p, n, kd): the sum of 15.4's projector lights, one sampler per projector.
std::string projector_glue(const Scene& scene, const EffectPlan& plan) {
    std::string s = "vec3 all_projector_light(vec3 p, vec3 n, vec3 kd) {\n    vec3 sum = vec3(0.0);\n";
    for (std::size_t j = 0; plan.projector && j < scene.projectors.size(); ++j) {
        const Projector& pr = scene.projectors[j];
        s += fmt::format(
            "    sum += projector_light(p, n, kd, projected_texel(uProjectorImage[{0}], vProjected[{0}], "
            "vProjectedST[{0}], {1}, {2}), {0});\n",
            j, glsl_bool(pr.divide == ProjectorDivide::per_vertex), glsl_bool(pr.back_projection));
    }
    return s + "    return sum;\n}\n";
}

std::string projector_inputs(const Scene& scene, const EffectPlan& plan) {
    if (!plan.projector || scene.projectors.empty()) return "";
    return "INTERP in vec4 vProjected[NUM_PROJECTORS];\nINTERP in vec2 vProjectedST[NUM_PROJECTORS];\n";
}

} // namespace

std::string shader_file(const std::string& name) {
    auto it = files().find(name);
    if (it == files().end()) throw std::logic_error("no embedded shader " + name);
    const char* dir = std::getenv("RASTERTRUTH_GL_SHADERS");
    if (!dir || !*dir) return it->second;
    std::ifstream in(std::filesystem::path(dir) / name, std::ios::binary);
    if (!in) return it->second;
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

const std::vector<TechniqueShader>& technique_shaders() {
    static const std::vector<TechniqueShader> table = {
        {"texture", "texture_15_1.glsl"},         {"normal_map", "normal_map_15_2.glsl"},
        {"environment", "environment_15_3.glsl"}, {"projector", "projector_15_4.glsl"},
        {"reflection", "reflection_15_5_1.glsl"}, {"shadow", "shadow_15_5_2.glsl"},
    };
    return table;
}

MaterialVariant material_variant(const Scene& scene, const EffectPlan& plan, const Mesh& mesh, bool reflection_map) {
    const Material& m = scene.materials[std::size_t(mesh.material)];
    MaterialVariant v;
    v.diffuse_texture = m.diffuse_texture >= 0;
    v.normal_texture = plan.normal_map && m.normal_texture >= 0 && !mesh.uvs.empty();
    v.object_space_normals = v.normal_texture && m.normal_space == NormalSpace::object;
    v.vertex_normals = !mesh.normals.empty();
    v.double_sided = m.double_sided;
    v.mirror = m.mirror;
    v.reflection_map = plan.reflection && v.mirror && reflection_map;
    v.specular = m.specular != glm::vec3(0.0f);
    return v;
}

ProgramSource shading_program(const Scene& scene, const EffectPlan& plan, const MaterialVariant& material,
                             bool aovs) {
    ProgramSource p;
    p.vertex = preamble(scene, plan, "VERTEX", aovs) + shader_file("vertex.glsl");
    std::string f =
        preamble(scene, plan, "FRAGMENT", aovs) + material_defines(material) + projector_inputs(scene, plan);
    f += shader_file("shading_ch14.glsl") + shader_file("texture_15_1.glsl") + shader_file("environment_15_3.glsl");
    if (plan.normal_map) f += shader_file("normal_map_15_2.glsl");
    if (plan.projector && !scene.projectors.empty()) f += shader_file("projector_15_4.glsl");
    if (plan.reflection) f += shader_file("reflection_15_5_1.glsl");
    if (plan.shadow) f += shader_file("shadow_15_5_2.glsl");
    f += visibility_glue(scene, plan) + projector_glue(scene, plan) + shader_file("main_fragment.glsl");
    p.fragment = std::move(f);
    return p;
}

ProgramSource background_program(const Scene& scene, bool aovs) {
    EffectPlan none;
    std::string env = shader_file("environment_15_3.glsl");
    return {preamble(scene, none, "VERTEX", aovs) + shader_file("background.glsl"),
            preamble(scene, none, "FRAGMENT", aovs) + env + shader_file("background.glsl")};
}

ProgramSource depth_program() {
    return {"#version 330 core\n#define VERTEX\n" + shader_file("depth.glsl"),
            "#version 330 core\n#define FRAGMENT\n" + shader_file("depth.glsl")};
}

} // namespace rt::gl
