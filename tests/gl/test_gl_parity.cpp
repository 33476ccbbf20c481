// Every shipped scene renders under gl (llvmpipe) and agrees with the software raster: SSIM >= 0.99 and the
// RMSE over each of the truth's masks below a bound measured on llvmpipe (Mesa 22.3) at 100 x 75, with margin.
#include "gl_scenes.h"

#include "compare/metrics.h"
#include "compare/ssim.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"

#include <map>

using namespace rt;

namespace {

// RMSE bounds (raster vs gl, linear RGB): {whole image, any mask}, about 3x what llvmpipe gave at 100 x 75.
// Measured: fig15_1 0.010 (silhouette 0.011: the grazing ground's trilinear LOD, llvmpipe's LOD
// approximation; SSIM 0.998); fig15_11 2.3e-7 and fig15_2 2.9e-7 (float rounding); fig15_4 2.3e-6 and its
// occluded variant 4.8e-6; fig15_7 and fig15_8 2.8e-3 (silhouette 2.6e-3, mirror 3.8e-4: cube-face edges and
// the mirror's bilinear lookup; SSIM 0.9993).
struct Bound {
    double all, mask;
};
const std::map<std::string, Bound> rmse_bound = {
    {"fig15_1_basic_texturing", {0.03, 0.035}},     {"fig15_11_shadow_mapping", {1e-6, 1.5e-6}},
    {"fig15_2_normal_mapping", {1e-6, 1e-6}},       {"fig15_4_projector", {5e-6, 1e-5}},
    {"fig15_4_projector_occluded", {1.5e-5, 1.5e-5}}, {"fig15_7_reflection_mapping", {9e-3, 8e-3}},
    {"fig15_8_moved_cube", {9e-3, 8e-3}},
};

} // namespace

TEST_CASE("every shipped scene renders under gl and matches the raster", "[gl]") {
    if (!test::have_gl()) return;
    std::string name = GENERATE("fig15_1_basic_texturing", "fig15_11_shadow_mapping", "fig15_2_normal_mapping",
                                "fig15_4_projector", "fig15_4_projector_occluded", "fig15_7_reflection_mapping",
                                "fig15_8_moved_cube");
    CAPTURE(name);
    Scene scene = test::small_scene(name);
    EffectPlan plan = plan_effects(scene);
    RenderResult gl = render_gl(scene, plan), raster = render_raster(scene, plan);
    REQUIRE(gl.image.width == 100);
    REQUIRE(gl.counters.at("passes.main") == 1);
    double ssim = ssim_mean(ssim_map(raster.image, gl.image), 100, 75);
    CAPTURE(ssim);
    CHECK(ssim >= 0.99);
    Bound bound = rmse_bound.at(name);
    CHECK(compute_metrics(raster.image, gl.image, 1e-3f).rmse < bound.all);
    Image truth = render_truth(scene, plan).image;
    for (const char* mask : {"shadow", "shadow_boundary", "mirror", "projector_lit", "projector_occluded",
                             "normal_mapped", "silhouette"}) {
        auto it = truth.aovs.find(mask);
        if (it == truth.aovs.end()) continue;
        Metrics m = compute_metrics(raster.image, gl.image, 1e-3f, it->second.data.data());
        CAPTURE(mask, m.pixels, m.rmse);
        if (m.pixels > 0) CHECK(m.rmse < bound.mask);
    }
}

TEST_CASE("gl runs only the passes the plan calls for", "[gl]") {
    if (!test::have_gl()) return;
    Scene textured = test::small_scene("fig15_1_basic_texturing");
    RenderResult plain = render_gl(textured, plan_effects(textured));
    CHECK(plain.passes.size() == 1);
    CHECK(plain.counters.count("passes.shadow") == 0);
    Scene shadows = test::small_scene("fig15_11_shadow_mapping");
    CHECK(render_gl(shadows, plan_effects(shadows)).counters.at("passes.shadow") == 6);  // one point light
    Scene mirror = test::small_scene("fig15_7_reflection_mapping");
    CHECK(render_gl(mirror, plan_effects(mirror)).counters.at("passes.reflection") == 6);  // one mirror
}
