// Each technique shows its own effect under gl as under raster: switching it changes the gl image about as
// much as it changes the raster's, and the gl image of the switched setting stays near the raster's.
// Measured on llvmpipe (Mesa 22.3) at 100 x 75, where the two rasterizers part (the bounds below):
//  - affine: llvmpipe's `noperspective` varyings are NaN on the ground triangles clipped at the near plane
//    (GL interpolates them linearly in window space from a vertex behind the eye); the raster interpolates the
//    clipped polygon's vertices in clip space. Only the change itself is checked.
//  - per_vertex projector: a GPU's vertex shader divides by w_t at the mesh's vertices, the raster at the
//    vertices of the clipped triangle, so the ground (vertices behind the projector) differs: SSIM 0.88.
//  - nearest filtering: llvmpipe's fixed-point texel addressing picks the other texel on some check edges:
//    SSIM 0.97.
#include "gl_scenes.h"

#include "compare/metrics.h"
#include "compare/ssim.h"
#include "raster/raster.h"
#include "gl/shader_source.h"

using namespace rt;

namespace {

struct Pair {
    Image gl, raster;
};

Pair render_both(const std::string& name, const std::vector<std::string>& sets) {
    Scene scene = test::small_scene(name, sets);
    EffectPlan plan = plan_effects(scene);
    return {render_gl(scene, plan).image, render_raster(scene, plan).image};
}

double rmse(const Image& a, const Image& b) { return compute_metrics(a, b, 1e-3f).rmse; }

struct Case {
    const char* scene;
    const char* a;
    const char* b;
    bool same_change;  // the gl image changes as much as the raster's (within 50%)
    double min_ssim;   // raster vs gl in setting b; 0 = not compared
};

} // namespace

TEST_CASE("each technique's switch changes the gl image as it changes the raster's", "[gl]") {
    if (!test::have_gl()) return;
    Case c = GENERATE(
        Case{"fig15_1_basic_texturing", "raster.interpolation=perspective", "raster.interpolation=affine", false, 0.0},
        Case{"fig15_4_projector", "projectors.0.divide=per_fragment", "projectors.0.divide=per_vertex", true, 0.85},
        Case{"fig15_11_shadow_mapping", "lights.0.cast_shadows=true", "lights.0.cast_shadows=false", true, 0.99},
        Case{"fig15_8_moved_cube", "reflection.mode=single_viewpoint", "reflection.mode=box_projected", true, 0.99},
        Case{"fig15_8_moved_cube", "reflection.cube_size=256", "reflection.cube_size=8", true, 0.99},
        Case{"fig15_1_basic_texturing", "materials.0.filter=trilinear", "materials.0.filter=nearest", true, 0.95});
    CAPTURE(c.scene, c.a, c.b);
    Pair a = render_both(c.scene, {c.a}), b = render_both(c.scene, {c.b});
    double gl_change = rmse(a.gl, b.gl), raster_change = rmse(a.raster, b.raster);
    CAPTURE(gl_change, raster_change);
    CHECK(gl_change > 1e-3);
    if (c.same_change) CHECK(gl_change == Approx(raster_change).epsilon(0.5));
    if (c.min_ssim > 0.0) CHECK(ssim_mean(ssim_map(b.raster, b.gl), 100, 75) >= c.min_ssim);
}

// gl_bench's technique (a constant bias, no normal offset, no slope-scaled term) on fig15_11's lamp made a spot
// or a directional light: the lookup takes the point's P_s M_s x from the vertex stage (gl/shaders/vertex.glsl
// vShadowClip) and shadows as the raster's per-fragment projection does. Measured on llvmpipe at 100 x 75
// (one bilinear tap and 3x3 pcf): raster vs gl RMSE 4.2e-4 to 7.6e-4 (spot), 3.5e-3 and 5.1e-3 (directional),
// each within 3e-6 of what the per-fragment projection gives (normal_offset 1e-7), so what differs is the two
// rasterizers' comparisons near the shadow's edges, not the vertex stage; the shadow's change of the image is
// the raster's within 0.07%.
TEST_CASE("a shadow light with a constant bias alone is projected in the vertex stage and matches the raster", "[gl]") {
    if (!test::have_gl()) return;
    LightType type = GENERATE(LightType::spot, LightType::directional);
    std::string filter = GENERATE("lights.0.shadow.filter=bilinear", "lights.0.shadow.filter=pcf");
    CAPTURE(int(type), filter);
    Scene scene = test::small_scene("fig15_11_shadow_mapping", {filter, "lights.0.shadow.normal_offset=0",
                                                                "lights.0.shadow.slope_bias=0", "lights.0.shadow.bias=0.02"});
    Light& light = scene.lights[0];
    light.type = type, light.direction = glm::normalize(glm::vec3(-0.2f, -1.0f, -0.3f)), light.outer_cone_deg = 75.0f;
    if (type == LightType::directional) light.intensity = 1.0f;
    EffectPlan plan = plan_effects(scene);
    gl::MaterialVariant v = gl::material_variant(scene, plan, scene.meshes[0], false);
    CHECK(gl::shading_program(scene, plan, v, false).fragment.find("vShadowClip[0], vShadowDepth[0]") != std::string::npos);
    Scene offset = scene;
    offset.lights[0].shadow.normal_offset = 0.5f;
    CHECK(gl::shading_program(offset, plan, v, false).fragment.find("vShadowClip[0], vShadowDepth[0]") == std::string::npos);

    Image gl_shadowed = render_gl(scene, plan).image, raster_shadowed = render_raster(scene, plan).image;
    scene.lights[0].cast_shadows = false;
    plan = plan_effects(scene);
    Image gl_lit = render_gl(scene, plan).image, raster_lit = render_raster(scene, plan).image;
    double gl_change = rmse(gl_lit, gl_shadowed), raster_change = rmse(raster_lit, raster_shadowed);
    double parity = rmse(raster_shadowed, gl_shadowed);
    CAPTURE(gl_change, raster_change, parity);
    CHECK(gl_change > 1e-2);
    CHECK(gl_change == Approx(raster_change).epsilon(1e-3));
    CHECK(ssim_mean(ssim_map(raster_shadowed, gl_shadowed), 100, 75) >= 0.99);
    CHECK(parity < (type == LightType::spot ? 2e-3 : 1.5e-2));
}
