#include "gl/gl.h"

#include "core/height_field.h"
#include "gl/draw.h"
#include "gl/limits.h"
#include "gl/program.h"
#include "gl/resources.h"
#include "gl/shader_source.h"

#include "core/shapes.h"
#include "core/timing.h"
#include "raster/reflection_map.h"
#include "raster/shadow_map.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <map>

namespace rt {

namespace {

std::uint64_t us(double ms) { return std::uint64_t(ms * 1000.0 + 0.5); }

// CPU time of the whole process (the driver's worker threads included), microseconds.
double process_cpu_us() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e6 + double(t.tv_nsec) / 1e3;
}

// One timed pass: GL_TIME_ELAPSED around its commands, wall clock until glFinish returns, and the process's
// CPU time meanwhile (on llvmpipe the pass's work; unlike the wall clock it does not grow with the machine's load).
struct PassTimer {
    Clock::time_point start;
    double cpu_start = 0.0;
    GLuint query = 0;

    PassTimer() {
        glFinish();  // earlier work (uploads, allocation) is not the pass's
        start = Clock::now();
        cpu_start = process_cpu_us();
        glGenQueries(1, &query);
        glBeginQuery(GL_TIME_ELAPSED, query);
    }
    void stop(const std::string& name, RenderResult& result) {
        glEndQuery(GL_TIME_ELAPSED);
        glFinish();
        double wall_ms = ms_since(start);
        result.passes.push_back({name, wall_ms});
        result.counters["gl.cpu_us." + name] = std::uint64_t(process_cpu_us() - cpu_start + 0.5);
        GLuint64 ns = 0;
        glGetQueryObjectui64v(query, GL_QUERY_RESULT, &ns);
        // llvmpipe (Mesa 22.3) returns nonsense (~ the time since boot) for depth-only passes: a GPU time
        // longer than the wall clock around it is no measurement and is left out.
        if (double(ns) <= wall_ms * 1e6) result.counters["gl.gpu_us." + name] = (ns + 500) / 1000;
        glDeleteQueries(1, &query);
    }
    void discard() {
        glEndQuery(GL_TIME_ELAPSED);
        glDeleteQueries(1, &query);
    }
};

// A program built in this process, with the milliseconds its compilation and link took.
struct BuiltProgram {
    GLuint name = 0;
    double compile_ms = 0.0;
};

// The program of `source`, built on first use in this process (the context lives as long as the process);
// adds its build time to `compile_ms` on every use, so that every render reports what its programs cost.
GLuint program(const std::string& name, const gl::ProgramSource& source, double& compile_ms) {
    static std::map<std::string, BuiltProgram> built;
    std::string key = source.vertex + '\0' + source.fragment;
    auto it = built.find(key);
    if (it == built.end()) {
        Clock::time_point start = Clock::now();
        GLuint p = gl::link_program(name, source.vertex, source.fragment);
        it = built.emplace(key, BuiltProgram{p, ms_since(start)}).first;
    }
    compile_ms += it->second.compile_ms;
    return it->second.name;
}

struct Programs {
    gl::ShadingPrograms shading;
    GLuint background = 0, depth = 0;
};

// Fills the colour target with the environment along each pixel's primary ray (15.3), when there is one.
void draw_background(const Scene& scene, GLuint background, const glm::mat4& view_projection, int width, int height) {
    if (!scene.environment.present()) return;
    glUseProgram(background);
    gl::set(background, "uInverseViewProjection", glm::inverse(view_projection));
    glUniform2f(glGetUniformLocation(background, "uViewportSize"), float(width), float(height));
    static GLuint empty_vao = 0;  // core profile draws need a vertex array object, even one without attributes
    if (!empty_vao) glGenVertexArrays(1, &empty_vao);
    glBindVertexArray(empty_vao);
    glDisable(GL_DEPTH_TEST);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glEnable(GL_DEPTH_TEST);
}

void clear_targets(const Scene& scene, int buffers) {
    const float colour[4] = {scene.background.x, scene.background.y, scene.background.z, 0.0f};
    const float aux[4] = {0.0f, -1.0f, 0.0f, 0.0f}, zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 0, colour);
    if (buffers > 1) glClearBufferfv(GL_COLOR, 1, aux);
    if (buffers > 2) glClearBufferfv(GL_COLOR, 2, zero);
    glClear(GL_DEPTH_BUFFER_BIT);
}

// ---- 15.5.2: depth passes -------------------------------------------------------------------------------

gl::GlShadowView gl_view(const raster::ShadowView& v) {
    return {v.view, v.view_projection, v.near, v.far, v.texel_slope, v.size};
}

void render_depth_face(const Scene& casters, const gl::GpuScene& gpu, GLuint depth, GLenum face, GLuint texture,
                       const gl::GlShadowView& view) {
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, face, texture, 0);
    glViewport(0, 0, view.size, view.size);
    glClear(GL_DEPTH_BUFFER_BIT);
    gl::set(depth, "uViewProjection", view.view_projection);
    gl::draw_shadow_casters(casters, gpu);
}

// The depth textures and views of every shadow-casting light (allocated before the pass is timed).
gl::GlShadows shadow_maps(const Scene& scene, const Scene& seen) {
    gl::GlShadows shadows;
    shadows.first_view.assign(scene.lights.size(), -1);
    shadows.textures.assign(scene.lights.size(), 0);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        if (!light.cast_shadows) continue;
        bool cube = light.type == LightType::point, linear = light.shadow.filter == ShadowFilter::bilinear;
        shadows.first_view[i] = int(shadows.views.size());
        shadows.textures[i] = gl::make_shadow_texture(light.shadow.map_size, cube, linear);
        for (const raster::ShadowView& v : raster::shadow_views(seen, light)) shadows.views.push_back(gl_view(v));
    }
    return shadows;
}

gl::GlShadows shadow_passes(const Scene& scene, const EffectPlan& plan, const gl::GpuScene& gpu, GLuint depth,
                            RenderResult& result) {
    if (!plan.shadow) return shadow_maps(Scene{}, Scene{});
    Scene casters = all_meshes_cast_shadows(scene) ? Scene{} : shadow_casters(scene);
    const Scene& seen = all_meshes_cast_shadows(scene) ? scene : casters;
    gl::GlShadows shadows = shadow_maps(scene, seen);
    gl::Target target = gl::make_depth_target();
    glUseProgram(depth);
    PassTimer timer;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        if (shadows.first_view[i] < 0) continue;
        bool cube = scene.lights[i].type == LightType::point;
        for (int f = 0; f < (cube ? 6 : 1); ++f) {
            GLenum face = cube ? GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f) : GL_TEXTURE_2D;
            render_depth_face(seen, gpu, depth, face, shadows.textures[i],
                              shadows.views[std::size_t(shadows.first_view[i] + f)]);
        }
        result.counters["passes.shadow"] += cube ? 6 : 1;
    }
    timer.stop("shadow", result);
    gl::release(target);
    return shadows;
}

// ---- 15.5.1: reflection cube maps -----------------------------------------------------------------------

Bounds bounds_of(const Scene& scene, bool (*keep)(const Scene&, const Mesh&, int), int object) {
    Bounds b;
    for (const Mesh& mesh : scene.meshes)
        if (keep(scene, mesh, object)) extend(b, mesh);
    return b;
}

bool of_object(const Scene&, const Mesh& m, int object) { return m.object_id == object; }
bool any_mesh(const Scene&, const Mesh&, int) { return true; }
bool not_mirror(const Scene& s, const Mesh& m, int) {
    std::vector<int> mirrors = raster::mirror_objects(s);
    return !std::binary_search(mirrors.begin(), mirrors.end(), m.object_id);
}

// The probe of raster/reflection_map.cpp: viewpoint, proxy box and far plane of mirror `object`.
gl::GlProbe probe_for(const Scene& scene, int object, float& far) {
    const ReflectionParams& params = scene.reflection;
    Bounds ob = bounds_of(scene, of_object, object), proxy = bounds_of(scene, not_mirror, -1);
    gl::GlProbe probe;
    probe.object = object;
    probe.centre = params.has_probe ? params.probe : 0.5f * (ob.lo + ob.hi);
    probe.proxy_min = params.has_proxy ? params.proxy_min : proxy.lo;
    probe.proxy_max = params.has_proxy ? params.proxy_max : proxy.hi;
    Bounds all = bounds_of(scene, any_mesh, -1);
    far = all.empty() ? 1.0f : glm::length(glm::max(glm::abs(all.lo - probe.centre), glm::abs(all.hi - probe.centre))) * 1.01f;
    far = std::max(far, 2.0f * params.near);
    return probe;
}

void render_probe(const Scene& scene, const EffectPlan& plan, const gl::GpuScene& gpu, const Programs& programs,
                  gl::GlProbe& probe, float far, gl::Target& target) {
    int size = scene.reflection.cube_size;
    probe.cube = gl::make_colour_cube(size);
    glBindFramebuffer(GL_FRAMEBUFFER, target.fbo);
    glViewport(0, 0, size, size);
    for (int f = 0; f < 6; ++f) {
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), probe.cube, 0);
        raster::View view = raster::cube_face_view(probe.centre, f, size, scene.reflection.near, far, probe.object);
        clear_targets(scene, 1);
        draw_background(scene, programs.background, view.view_projection, size, size);
        gl::set_view_uniforms(programs.shading, glm::mat4(1.0f), view.view_projection, probe.centre);
        gl::draw_meshes(programs.shading, scene, plan, gpu, probe.object, {});
    }
}

std::vector<gl::GlProbe> reflection_passes(const Scene& scene, const EffectPlan& plan, const gl::GpuScene& gpu,
                                           const Programs& programs, RenderResult& result) {
    std::vector<gl::GlProbe> probes;
    if (!plan.reflection) return probes;
    gl::Target target = gl::make_face_target(scene.reflection.cube_size);
    PassTimer timer;
    for (int object : raster::mirror_objects(scene)) {
        if (!raster::sees_other_geometry(scene, object)) continue;
        float far = 0.0f;
        probes.push_back(probe_for(scene, object, far));
        render_probe(scene, plan, gpu, programs, probes.back(), far, target);
    }
    result.counters["passes.reflection"] = 6 * probes.size();
    if (probes.empty()) timer.discard();
    else timer.stop("reflection", result);
    gl::release(target);
    return probes;
}

// ---- the main pass --------------------------------------------------------------------------------------

// The main pass into `targets` colour targets (gl/resources.h make_main_target).
gl::Target main_pass(const Scene& scene, const EffectPlan& plan, const gl::GpuScene& gpu, const Programs& programs,
                     const std::vector<gl::GlProbe>& probes, int targets, RenderResult& result) {
    const Camera& c = scene.camera;
    gl::Target target = gl::make_main_target(c.width, c.height, targets);
    PassTimer timer;
    glViewport(0, 0, c.width, c.height);
    clear_targets(scene, targets);
    draw_background(scene, programs.background, view_projection(c), c.width, c.height);
    gl::set_view_uniforms(programs.shading, view_matrix(c), view_projection(c), c.eye);
    result.counters["triangles.submitted"] = gl::draw_meshes(programs.shading, scene, plan, gpu, -1, probes);
    timer.stop("main", result);
    result.counters["passes.main"] = 1;
    return target;
}

// The programs of every material variant the passes draw: each mesh's material, and for a mirror both with its
// reflection map (main pass) and without (other mirrors' cube faces).
Programs build_programs(const Scene& scene, const EffectPlan& plan, const gl::GpuScene& gpu, bool aovs,
                        double& compile_ms) {
    Programs p;
    for (const gl::GpuMesh& g : gpu.meshes)
        for (bool reflection_map : {false, true}) {
            gl::MaterialVariant v = gl::material_variant(scene, plan, scene.meshes[std::size_t(g.mesh)], reflection_map);
            if (!p.shading.count(v))
                p.shading[v] = program("shading", gl::shading_program(scene, plan, v, aovs), compile_ms);
        }
    p.background = program("background", gl::background_program(scene, aovs), compile_ms);
    p.depth = program("depth", gl::depth_program(), compile_ms);
    return p;
}

void set_state() {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);  // the raster's z < stored: the first of two equal depths stays
    glDisable(GL_CULL_FACE);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
}

void release(std::vector<gl::GlProbe>& probes, gl::GlShadows& shadows) {
    for (gl::GlProbe& p : probes) glDeleteTextures(1, &p.cube);
    for (GLuint t : shadows.textures) glDeleteTextures(1, &t);
}

} // namespace

const gl::GlInfo& gl_info(const std::string& device) { return gl::make_current(device); }

RenderResult render_gl(const Scene& loaded, const EffectPlan& plan, const std::string& device, bool aovs) {
    Clock::time_point start = Clock::now();
    RenderResult result;
    Scene built;  // 15.2: the raster's geometry for the height fields, their coarse meshes and baked maps
    const Scene& scene = height_field_geometry(loaded, GeometryFor::raster, built);
    if (scene.built.baked_texels > 0) result.passes.push_back({"normal_map_bake", scene.built.normal_map_bake_ms});
    const gl::GlInfo& info = gl::make_current(device);
    gl::check_limits(scene, plan, info);
    set_state();
    Clock::time_point upload_start = Clock::now();
    gl::GpuScene gpu = gl::upload_scene(scene);
    glFinish();
    result.counters["gl.upload_us"] = us(ms_since(upload_start));
    double compile_ms = 0.0;
    Programs programs = build_programs(scene, plan, gpu, aovs, compile_ms);
    result.counters["gl.compile_us"] = us(compile_ms);
    gl::GlShadows shadows = shadow_passes(scene, plan, gpu, programs.depth, result);
    for (const auto& [variant, p] : programs.shading) {
        glUseProgram(p);
        gl::set_scene_uniforms(p, scene, gpu, shadows);
    }
    glUseProgram(programs.background);
    gl::set_scene_uniforms(programs.background, scene, gpu, shadows);
    std::vector<gl::GlProbe> probes = reflection_passes(scene, plan, gpu, programs, result);
    gl::Target target = main_pass(scene, plan, gpu, programs, probes, aovs ? 3 : 1, result);
    Clock::time_point read_start = Clock::now();
    result.image = gl::read_back(target);
    result.counters["gl.readback_us"] = us(ms_since(read_start));
    gl::release(target);
    release(probes, shadows);
    gl::release(gpu);
    result.total_ms = ms_since(start);
    return result;
}

} // namespace rt
