// 15.1's two footprints lent across renderers (core/evaluators.h TextureFootprint): the truth with the raster's
// 2x2-quad uv differences (texture approx), and the raster with the truth's ray differentials (texture exact).
// What each variant changes is the texture's LOD alone, so on fig15_1 each comes close to the other renderer's
// default on the texture masks, and on a plane seen head-on (uv affine in screen space, where quad differences
// and ray differentials are the same derivative) each is its own default up to rounding.
// Measured on fig15_1 at 96 x 72, RMSE on texture_minified: raster vs truth 7.0e-3; raster vs the truth with quad
// footprints 7.2e-6, the raster with ray-differential footprints vs the truth 7.3e-6 (the pixel-centre rounding of
// uv). Head-on: 0 and 2.4e-7 (max channel difference) from the defaults.
#include "app/attribution.h"
#include "app/comparison.h"
#include "app/mixed_render.h"
#include "core/effects.h"
#include "core/scene_load.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"
#include "tests/app/run_command.h"
#include "tests/shared_data.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

using namespace rt;
using namespace rt::test;

namespace {

Scene small_fig15_1(std::vector<Override> overrides = {}) {
    overrides.push_back({"camera.width", "96"});
    overrides.push_back({"camera.height", "72"});
    return load_scene(source_dir("scenes/fig15_1_basic_texturing.json"), overrides);
}

EvaluatorChoice with_texture(EvaluatorChoice choice, Evaluator which) {
    choice[Effect::texture] = which;
    return choice;
}

RenderResult truth_approx(const Scene& scene, const EffectPlan& plan) {
    return render_truth_with(scene, plan, with_texture(truth_default_evaluators(), Evaluator::approx));
}

RenderResult raster_exact(const Scene& scene, const EffectPlan& plan) {
    return render_raster_with(scene, plan, with_texture(raster_default_evaluators(), Evaluator::exact));
}

bool same_bits(const Image& a, const Image& b) {
    return a.rgba.size() == b.rgba.size() &&
           std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(glm::vec4)) == 0;
}

// The largest difference of any colour channel of a and b.
float max_difference(const Image& a, const Image& b) {
    float m = 0.0f;
    for (std::size_t i = 0; i < a.rgba.size(); ++i)
        for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(a.rgba[i][c] - b.rgba[i][c]));
    return m;
}

double mask_rmse(const Comparison& c, const std::string& mask) { return c.mask_metrics.at(mask).rmse; }

// Pixels where the image's object id is a textured object's (every object of the scenes here is).
std::uint64_t covered(const Image& image) {
    const Aov& id = image.aovs.at("object_id");
    return std::uint64_t(std::count_if(id.data.begin(), id.data.end(), [](float v) { return v >= 0.0f; }));
}

template <class Render> std::pair<RenderResult, RenderResult> at_one_and_two_threads(Render render) {
    auto with_threads = [&](int threads) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        return render();
    };
    return {with_threads(1), with_threads(2)};
}

// A textured square seen head-on from above: the plane y = 0 under a camera looking straight down, so that uv
// is an affine function of the image point (no perspective foreshortening across the plane).
const char* head_on_scene = R"({
  "name": "head_on",
  "camera": {"eye": [0, 3, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov_y_deg": 40, "width": 64, "height": 64},
  "ambient": [0.1, 0.1, 0.1],
  "textures": [{"name": "checks", "type": "checkerboard", "resolution": 256, "checks": 16,
                "color_a": [0.9, 0.8, 0.2], "color_b": [0.1, 0.2, 0.7]}],
  "materials": [{"name": "floor", "diffuse": [1, 1, 1], "diffuse_texture": "checks", "filter": "trilinear"}],
  "objects": [{"name": "ground", "type": "plane", "size": [8, 8], "uv_scale": [6, 6], "material": "floor"}],
  "lights": [{"type": "point", "position": [0.5, 4, 1], "intensity": 20}]
})";

} // namespace

TEST_CASE("texture approx in the truth: the raster's quad footprint at its hits gives the raster's frame",
          "[attribution][texture]") {
    Scene scene = small_fig15_1();
    Comparison total = run_comparison(scene);
    REQUIRE(total.plan.texture);
    RenderResult alone = truth_approx(scene, total.plan);
    // One footprint per primary hit (every object of fig15_1 is textured), none traced.
    CHECK(alone.counters.at("texture.footprints") == alone.counters.at("rays.hit"));
    CHECK(alone.counters.at("texture.footprints") == covered(total.truth.image));
    CHECK(total.truth.counters.count("texture.footprints") == 0);
    // Against the raster: what is left is the pixel-centre rounding of uv and the silhouettes' coverage.
    Comparison vs_raster = compare_renders(scene, total.plan, total.raster, alone);
    // Against its own default: the raster's texture error.
    Comparison vs_truth = compare_renders(scene, total.plan, alone, total.truth);
    for (const char* mask : {"texture_minified", "texture_magnified"}) {
        double t = mask_rmse(total, mask), r = mask_rmse(vs_raster, mask), own = mask_rmse(vs_truth, mask);
        WARN("fig15_1 96x72 rmse on " << mask << ": raster vs truth " << t << ", raster vs truth with quad footprints "
                                      << r << ", truth with quad footprints vs truth " << own);
        if (total.mask_metrics.at(mask).pixels == 0) continue;  // at 96x72 no texel covers a pixel
        CHECK(r < 0.01 * t);
        CHECK(own == Approx(t).epsilon(0.01));
    }
    CHECK(total.mask_metrics.at("texture_minified").pixels > 1000);
    CHECK(vs_raster.metrics.rmse < 0.01 * total.metrics.rmse);
    // The masks stay the truth's: the same texel footprints whatever lod the lookup took.
    CHECK(alone.image.aovs.at("texture_minified").data == total.truth.image.aovs.at("texture_minified").data);
    CHECK(alone.image.aovs.at("texel_footprint").data == total.truth.image.aovs.at("texel_footprint").data);
    // The same bits for any thread count.
    auto [one, two] = at_one_and_two_threads([&] { return truth_approx(scene, total.plan); });
    CHECK(same_bits(one.image, two.image));
    CHECK(same_bits(one.image, alone.image));
    CHECK(one.counters.at("texture.footprints") == two.counters.at("texture.footprints"));
}

TEST_CASE("texture exact in the raster: ray differentials at each fragment give the truth's frame",
          "[attribution][texture]") {
    Scene scene = small_fig15_1();
    Comparison total = run_comparison(scene);
    RenderResult hybrid = raster_exact(scene, total.plan);
    // One footprint per fragment of the main pass (every object is textured); the default raster has no counter.
    CHECK(hybrid.counters.at("texture.footprints") == hybrid.counters.at("fragments.shaded"));
    CHECK(total.raster.counters.count("texture.footprints") == 0);
    CHECK(hybrid.counters.count("rays.shadow") == 0);
    Comparison vs_truth = compare_renders(scene, total.plan, hybrid, total.truth);
    for (const char* mask : {"texture_minified", "texture_magnified"}) {
        double t = mask_rmse(total, mask), e = mask_rmse(vs_truth, mask);
        WARN("fig15_1 96x72 rmse on " << mask << ": raster vs truth " << t << ", raster with ray-differential "
                                      << "footprints vs truth " << e);
        if (total.mask_metrics.at(mask).pixels == 0) continue;
        CHECK(e < 0.01 * t);
    }
    // Against its own default: the texture error it removed.
    double moved = 0.0;
    for (std::size_t i = 0; i < hybrid.image.rgba.size(); ++i)
        for (int c = 0; c < 3; ++c) moved += std::pow(double(hybrid.image.rgba[i][c] - total.raster.image.rgba[i][c]), 2);
    moved = std::sqrt(moved / (3.0 * double(hybrid.image.rgba.size())));
    WARN("fig15_1 96x72 rmse, raster with ray-differential footprints vs raster " << moved << ", raster vs truth "
         << total.metrics.rmse);
    CHECK(moved == Approx(total.metrics.rmse).epsilon(0.01));
    CHECK(vs_truth.metrics.rmse < 0.01 * total.metrics.rmse);
    // The same bits for any thread count.
    auto [one, two] = at_one_and_two_threads([&] { return raster_exact(scene, total.plan); });
    CHECK(same_bits(one.image, two.image));
    CHECK(same_bits(one.image, hybrid.image));
    CHECK(one.counters.at("texture.footprints") == two.counters.at("texture.footprints"));
}

TEST_CASE("texture evaluators on a plane seen head-on: quad differences and ray differentials agree, so each "
          "variant is its default", "[attribution][texture]") {
    std::filesystem::path dir = temp_dir("texture-head-on");
    std::ofstream(dir / "head_on.json") << head_on_scene;
    Scene scene = load_scene((dir / "head_on.json").string());
    Comparison total = run_comparison(scene);
    REQUIRE(total.plan.texture);
    REQUIRE(covered(total.truth.image) == 64u * 64u);
    RenderResult alone = truth_approx(scene, total.plan), hybrid = raster_exact(scene, total.plan);
    float truth_change = max_difference(alone.image, total.truth.image);
    float raster_change = max_difference(hybrid.image, total.raster.image);
    float gap = max_difference(total.raster.image, total.truth.image);
    WARN("head-on plane, max channel difference: truth with quad footprints vs truth " << truth_change
         << ", raster with ray differentials vs raster " << raster_change << ", raster vs truth " << gap);
    CHECK(truth_change < 1e-6f);  // measured 0
    CHECK(raster_change < 1e-6f);  // measured 2.4e-7: the footprints differ in their last bits
    CHECK(alone.counters.at("texture.footprints") == 64u * 64u);
    CHECK(hybrid.counters.at("texture.footprints") == 64u * 64u);
    std::filesystem::remove_all(dir);
}

TEST_CASE("texture evaluators: a scene without textures does no footprint work", "[attribution][texture]") {
    Scene scene = load_scene(source_dir("scenes/fig15_11_shadow_mapping.json"),
                             {{"camera.width", "48"}, {"camera.height", "36"}});
    EffectPlan plan = plan_effects(scene);
    REQUIRE_FALSE(plan.texture);
    RenderResult truth = truth_approx(scene, plan), raster = raster_exact(scene, plan);
    CHECK(truth.counters.count("texture.footprints") == 0);
    CHECK(raster.counters.count("texture.footprints") == 0);
    CHECK(same_bits(truth.image, render_truth(scene, plan).image));
    CHECK(same_bits(raster.image, render_raster(scene, plan).image));
}

TEST_CASE("run --attribute on fig15_1 gives texturing its variants in report.json", "[attribution][texture]") {
    std::filesystem::path dir = temp_dir("attribute-texture");
    CommandResult r = run_rastertruth("run " + source_dir("scenes/fig15_1_basic_texturing.json") + " -o " +
                                          (dir / "out").string() +
                                          " --set camera.width=48 --set camera.height=36 --repeat 1 --attribute",
                                      dir);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    nlohmann::json report = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
    const nlohmann::json& texture = report["attribution"]["texture"];
    CHECK(texture["alone"]["all"]["rmse"].get<double>() > 0.0);
    CHECK(texture["alone"]["masks"].contains("texture_minified"));
    CHECK(texture["counters"]["alone"]["texture.footprints"].get<int>() > 0);
    CHECK(texture["counters"]["with_exact"]["texture.footprints"].get<int>() > 0);
    CHECK(report["attribution"]["not_attributed"].empty());
    CommandResult exact = run_rastertruth("run " + source_dir("scenes/fig15_1_basic_texturing.json") + " -o " +
                                              (dir / "exact").string() +
                                              " --set camera.width=48 --set camera.height=36 --repeat 1"
                                              " --set effects.texture.evaluator=exact",
                                          dir);
    INFO(exact.err);
    REQUIRE(exact.exit_code == 0);
    nlohmann::json hybrid = nlohmann::json::parse(slurp(dir / "exact" / "report.json"));
    CHECK(hybrid["evaluators"]["raster"]["texture"] == "exact");
    CHECK(hybrid["renderers"]["raster"]["counters"]["texture.footprints"].get<int>() > 0);
    std::filesystem::remove_all(dir);
}
