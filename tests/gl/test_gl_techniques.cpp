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
