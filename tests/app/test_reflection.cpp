// Reflection mapping (15.5.1) against ray-traced reflections, through run_comparison: the single-viewpoint
// error on the mirror mask grows as the blue cube comes close (Figure 15.9) and falls to the direct lookup's
// (the parity bound, a mirror alone) when it is far; box projection fixes the ground it models and not the cube;
// the scenes and the default scene end to end. 96 x 96 images; measured figures are printed with WARN.
#include "app/comparison.h"
#include "core/scene_load.h"
#include "tests/app/run_command.h"
#include "tests/shared_data.h"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using namespace rt;
using namespace rt::test;

namespace {

Scene load(const std::string& name, std::vector<std::string> sets = {}) {
    sets.insert(sets.begin(), {"camera.width=96", "camera.height=96", "reflection.cube_size=64"});
    std::vector<Override> overrides;
    for (const std::string& s : sets) overrides.push_back(parse_override(s));
    return load_scene(source_dir("scenes/" + name + ".json"), overrides);
}

// The mirror sphere and the blue cube of fig15_7 without the ground, the cube's centre `x` along +x.
Scene sphere_and_cube(float x) {
    Scene s = load("fig15_7_reflection_mapping",
                   {"objects.2.translate=[" + std::to_string(x) + ",1,0]", "objects.2.rotate_deg=[0,0,0]"});
    s.meshes.erase(s.meshes.begin());  // the ground (object 0)
    return s;
}

const Metrics& mirror(const Comparison& c) {
    REQUIRE(c.mask_metrics.count("mirror") == 1);
    return c.mask_metrics.at("mirror");
}

} // namespace

TEST_CASE("reflection: the mirror error grows as the cube comes close and is the parity bound when far",
          "[reflection][app]") {
    // parity bound: the mirror alone, looking the background up directly (15.3), no passes
    Scene alone = sphere_and_cube(3.0f);
    alone.meshes.pop_back();
    Comparison a = run_comparison(alone);
    CHECK(a.raster.counters.at("passes.reflection") == 0);
    double bound = mirror(a).rmse;

    double previous = -1.0;
    for (float x : {30.0f, 4.0f, 2.2f, 1.5f}) {
        Comparison c = run_comparison(sphere_and_cube(x));
        CHECK(c.raster.counters.at("passes.reflection") == 6);
        CHECK(c.metrics.nonfinite == 0);
        double e = mirror(c).rmse;
        WARN("cube at x = " << x << ": mirror RMSE " << e << " (parity bound " << bound << ")");
        CHECK(e > previous);
        previous = e;
        if (x == 30.0f) CHECK(e < bound + 0.01);
        if (x == 1.5f) CHECK(e > bound + 0.03);
    }
}

TEST_CASE("reflection: box projection on a ground-plane proxy fixes the ground but not the near cube",
          "[reflection][app]") {
    // 256-texel faces: box projection's residual on the ground is the map's resolution (0.085 at 64, 0.046 at
    // 256, 0.021 at 1024 texels), the single viewpoint's stays near 0.17
    const std::vector<std::string> fine = {"reflection.cube_size=256"};
    const std::vector<std::string> box = {"reflection.cube_size=256", "reflection.mode=box_projected",
                                          "reflection.proxy_min=[-20,0,-20]", "reflection.proxy_max=[20,20,20]"};
    // the ground alone around the sphere: the proxy's floor is the ground, so box projection is nearly exact
    Scene ground = load("fig15_7_reflection_mapping", fine);
    ground.meshes.pop_back();  // the cube
    Scene ground_box = load("fig15_7_reflection_mapping", box);
    ground_box.meshes.pop_back();
    double single = mirror(run_comparison(ground)).rmse, projected = mirror(run_comparison(ground_box)).rmse;
    WARN("ground only: mirror RMSE single_viewpoint " << single << ", box_projected " << projected);
    CHECK(projected < 0.5 * single);

    // the cube next to the sphere lies inside the proxy, not on it: its reflection stays wrong
    double near_single = mirror(run_comparison(load("fig15_8_moved_cube", fine))).rmse;
    double near_projected = mirror(run_comparison(load("fig15_8_moved_cube", box))).rmse;
    WARN("fig15_8: mirror RMSE single_viewpoint " << near_single << ", box_projected " << near_projected);
    CHECK(near_projected > projected + 0.02);
    CHECK(near_projected < near_single);
}

TEST_CASE("reflection: the default scene is fig15_8 and writes its reflection map, and bad values exit 4",
          "[reflection][app][e2e]") {
    fs::path dir = temp_dir("reflection-e2e");
    CommandResult r = run_rastertruth("run -o " + (dir / "out").string() +
                                          " --set camera.width=64 --set camera.height=64 --set reflection.cube_size=32 --repeat 1",
                                      dir);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(fs::exists(dir / "out" / "reflection_map_1_sphere.exr"));
    nlohmann::json report = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
    CHECK(report["scene"] == "fig15_8_moved_cube");
    CHECK(report["renderers"]["raster"]["counters"]["passes.reflection"] == 6);
    CHECK(report["renderers"]["raster"]["time_ms"]["passes"].contains("reflection"));
    CHECK(report["metrics"]["masks"].contains("mirror"));
    CHECK(slurp(dir / "out" / "report.html").find("Reflection mapping (section 15.5.1") != std::string::npos);

    CommandResult bad = run_rastertruth("run fig15_7_reflection_mapping -o " + (dir / "bad").string() +
                                            " --set reflection.mode=parallax",
                                        dir);
    CHECK(bad.exit_code == 4);
    CHECK(bad.err.find("reflection.mode") != std::string::npos);
}
