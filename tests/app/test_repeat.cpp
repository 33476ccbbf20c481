// Repeated renders are deterministic: every run of a renderer gives the same bits (colour and every AOV), so
// the images a repeated command writes are those of any one of its runs. One scene per effect, small.
#include "app/comparison.h"
#include "core/scene_load.h"
#include "core/timing.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"
#include "tests/shared_data.h"

#include <catch2/catch.hpp>

using namespace rt;
using rt::test::source_dir;

namespace {

bool same_pixels(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.rgba != b.rgba || a.aovs.size() != b.aovs.size()) return false;
    for (const auto& [name, aov] : a.aovs)
        if (!b.aovs.count(name) || b.aovs.at(name).data != aov.data) return false;
    return true;
}

// The shipped scene at 40 x 32, with `extra` overrides.
Scene small_scene(const std::string& name, const std::vector<std::string>& extra = {}) {
    std::vector<Override> overrides = {parse_override("camera.width=40"), parse_override("camera.height=32")};
    for (const std::string& e : extra) overrides.push_back(parse_override(e));
    return load_scene(source_dir("scenes/" + name + ".json"), overrides);
}

} // namespace

TEST_CASE("three runs of each renderer give identical pixels and AOVs", "[app][timing]") {
    struct Case {
        std::string name;
        std::vector<std::string> extra;
    };
    for (const Case& k : {Case{"fig15_1_basic_texturing", {}}, Case{"fig15_2_normal_mapping", {}},
                          Case{"fig15_4_projector", {}}, Case{"fig15_8_moved_cube", {"reflection.cube_size=16"}},
                          Case{"fig15_11_shadow_mapping", {"lights.0.shadow.map_size=128"}}}) {
        INFO(k.name);
        Scene scene = small_scene(k.name, k.extra);
        EffectPlan plan = plan_effects(scene);
        Image raster = render_raster(scene, plan).image, truth = render_truth(scene, plan).image;
        for (int run = 1; run < 3; ++run) {
            CHECK(same_pixels(render_raster(scene, plan).image, raster));
            CHECK(same_pixels(render_truth(scene, plan).image, truth));
        }
    }
}

TEST_CASE("run_comparison with --repeat 2 keeps the warm-up's images and times every run", "[app][timing]") {
    Scene scene = small_scene("fig15_11_shadow_mapping", {"lights.0.shadow.map_size=128"});
    std::vector<std::string> stages;
    Comparison c = run_comparison(scene, [&](const std::string& s) { stages.push_back(s); }, {}, 2);
    CHECK(stages == std::vector<std::string>{"raster 1/3", "raster 2/3", "raster 3/3", "truth 1/3", "truth 2/3",
                                             "truth 3/3", "compare"});
    CHECK(c.raster_timing.repeat == 2);
    CHECK(c.truth_timing.total.samples.size() == 2);
    CHECK(c.truth_timing.passes.count("shadow_rays") == 1);
    CHECK(c.raster.total_ms == c.raster_timing.total.median);
    Comparison once = run_comparison(scene);
    CHECK(once.raster_timing.repeat == 0);
    CHECK(same_pixels(c.raster.image, once.raster.image));
    CHECK(same_pixels(c.truth.image, once.truth.image));
    CHECK(c.metrics.rmse == once.metrics.rmse);
}
