// Mixing evaluators (app/mixed_render.h) and attribution (app/attribution.h), issue 13: the hybrid raster with
// ray-traced shadows, the truth with shadow maps, and the error split that follows. The claims are checked on
// the shipped scenes at small sizes: with shadows exact the raster matches the truth on the shadow masks; with
// only shadows approximated the truth's error is the shadow map's, including in the mirror; the parts and the
// remainder add up to the total; the counters prove which evaluator ran.
#include "app/attribution.h"
#include "app/comparison.h"
#include "app/gates.h"
#include "app/mixed_render.h"
#include "core/cubemap.h"
#include "core/effects.h"
#include "core/error.h"
#include "core/scene_load.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"
#include "tests/app/run_command.h"
#include "tests/shared_data.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <utility>
#include <string>
#include <vector>

using namespace rt;
using namespace rt::test;

namespace {

Scene shipped(const std::string& name, std::vector<Override> overrides = {}) {
    overrides.push_back({"camera.width", "96"});
    overrides.push_back({"camera.height", "72"});
    return load_scene(source_dir("scenes/" + name + ".json"), overrides);
}

bool has_pass(const RenderResult& r, const std::string& name) {
    for (const PassTime& p : r.passes)
        if (p.name == name) return true;
    return false;
}

double mask_rmse(const Comparison& c, const std::string& mask) { return c.mask_metrics.at(mask).rmse; }

// render_raster_with at 1 and at 2 threads, for the checks that a mixed frame's bits do not depend on them.
std::pair<RenderResult, RenderResult> raster_at_one_and_two_threads(const Scene& scene, const EffectPlan& plan,
                                                                     const EvaluatorChoice& choice) {
    auto with_threads = [&](int threads) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        return render_raster_with(scene, plan, choice);
    };
    return {with_threads(1), with_threads(2)};
}

} // namespace

TEST_CASE("the raster with exact shadows (a hybrid frame) matches the truth on the shadow masks", "[attribution]") {
    Scene scene = shipped("fig15_11_shadow_mapping");
    EffectPlan plan = plan_effects(scene);
    REQUIRE(plan.shadow);
    Comparison approx = run_comparison(scene);
    EvaluatorChoice exact_shadow = raster_default_evaluators();
    exact_shadow[Effect::shadow] = Evaluator::exact;
    RenderResult hybrid = render_raster_with(scene, plan, exact_shadow);
    // The shadow rays replace the depth passes: counters prove which evaluator ran.
    CHECK(hybrid.counters.count("passes.shadow") == 0);
    CHECK_FALSE(has_pass(hybrid, "shadow"));
    CHECK(hybrid.counters.at("rays.shadow") > 0);
    CHECK(hybrid.side_images.empty());
    Comparison c = compare_renders(scene, plan, std::move(hybrid), approx.truth);
    double approx_boundary = mask_rmse(approx, "shadow_boundary"), hybrid_boundary = mask_rmse(c, "shadow_boundary");
    WARN("fig15_11 96x72 shadow_boundary rmse: shadow map " << approx_boundary << ", shadow rays " << hybrid_boundary);
    CHECK(approx_boundary > 0.03);   // the shadow map's error (measured 0.06)
    CHECK(hybrid_boundary < 1e-3);   // what is left: the raster's own sampling of the same surfaces
    CHECK(c.metrics.rmse < 0.1 * approx.metrics.rmse);
}

TEST_CASE("the truth with shadow maps carries the shadow map's error alone", "[attribution]") {
    Scene scene = shipped("fig15_11_shadow_mapping");
    Comparison total = run_comparison(scene);
    Attribution a = run_attribution(scene, total, 0);
    REQUIRE(a.variants.size() == 1);
    const AttributionVariant& v = a.variants[0];
    CHECK(v.effect == "shadow");
    CHECK(a.not_attributed.empty());  // shadow is the scene's only effect
    // The shadow maps replace the shadow rays.
    CHECK(v.alone.raster.counters.at("passes.shadow") == 6);  // the lamp is a point light: six faces
    CHECK(v.alone.raster.counters.count("rays.shadow") == 0);
    CHECK_FALSE(has_pass(v.alone.raster, "shadow_rays"));
    // With shadows the only effect, its error alone is the whole error (the geometry is the truth's in both).
    double total_rmse = mask_rmse(total, "shadow_boundary"), alone_rmse = mask_rmse(v.alone, "shadow_boundary");
    WARN("fig15_11 96x72 shadow_boundary rmse: raster " << total_rmse << ", truth with shadow maps " << alone_rmse);
    CHECK(alone_rmse == Approx(total_rmse).epsilon(0.02));
    CHECK(mask_rmse(v.with_exact, "shadow_boundary") < 1e-3);
    // No mirror: no reflection variant, and no reflection work in the shadow's.
    for (const RenderResult* r : {&v.alone.raster, &v.with_exact.raster})
        for (const char* counter : {"passes.reflection", "rays.reflection", "rays.mirror_masks"}) CHECK(r->counters.count(counter) == 0);
}

TEST_CASE("attribution separates the shadow error seen in a mirror from the mirror's own", "[attribution]") {
    Scene scene = shipped("fig15_8_moved_cube", {{"lights.0.cast_shadows", "true"}});
    Comparison total = run_comparison(scene);
    REQUIRE(total.plan.shadow);
    REQUIRE(total.plan.reflection);
    Attribution a = run_attribution(scene, total, 0);
    REQUIRE(a.variants.size() == 3);  // texture, reflection, shadow
    CHECK(a.not_attributed.empty());
    const AttributionVariant& shadow = a.variants[2];
    REQUIRE(shadow.effect == "shadow");
    double mirror_total = mask_rmse(total, "mirror"), mirror_shadow = mask_rmse(shadow.alone, "mirror");
    WARN("fig15_8 with shadows, mirror mask rmse: total " << mirror_total << ", shadow map alone " << mirror_shadow);
    CHECK(mirror_shadow > 1e-3);                // the shadow map's error reaches the mirror's reflected hits...
    CHECK(mirror_shadow < 0.2 * mirror_total);  // ...and is a small part of the mirror's error
    // Masks that follow the reflection: the shadow error seen in the mirror concentrates where the mirror shows
    // a shadow boundary.
    double seen_boundary = mask_rmse(shadow.alone, "mirror_shadow_boundary");
    WARN("shadow map alone, rmse on mirror_shadow_boundary " << seen_boundary);
    CHECK(total.mask_metrics.at("mirror_shadow_boundary").pixels > 0);
    CHECK(seen_boundary > 2.0 * mirror_shadow);
    // Making shadows exact leaves the mirror's single-viewpoint error (15.5.1) in place.
    CHECK(mask_rmse(shadow.with_exact, "mirror") == Approx(mirror_total).epsilon(0.05));

    nlohmann::json j = attribution_json(total, a);
    for (const std::string& m : decomposed_metrics()) {
        INFO(m);
        const nlohmann::json& t = j["total"]["all"][m];
        if (t.is_null()) continue;
        double parts = j["shadow"]["alone_decomposed"]["all"][m].get<double>() +
                       j["reflection"]["alone_decomposed"]["all"][m].get<double>() +
                       j["texture"]["alone_decomposed"]["all"][m].get<double>() +
                       j["remainder"]["all"][m].get<double>();
        CHECK(parts == Approx(t.get<double>()).margin(1e-12));  // total = parts + remainder
        double removed = j["shadow"]["removed_by_exact"]["all"][m].get<double>();
        CHECK(std::isfinite(removed));
    }
    double mse_total = j["total"]["all"]["mse"].get<double>();
    CHECK(mse_total == Approx(total.metrics.rmse * total.metrics.rmse));
}

TEST_CASE("a scene with texturing alone gets the texture variant only and no shadow work", "[attribution]") {
    Scene scene = shipped("fig15_1_basic_texturing");
    Comparison total = run_comparison(scene);
    Attribution a = run_attribution(scene, total, 0);
    REQUIRE(a.variants.size() == 1);
    CHECK(a.variants[0].effect == "texture");
    CHECK(a.not_attributed.empty());
    for (const RenderResult* r : {&a.variants[0].alone.raster, &a.variants[0].with_exact.raster}) {
        CHECK(r->counters.count("rays.shadow") == 0);
        CHECK(r->counters.count("passes.shadow") == 0);
    }
    nlohmann::json j = attribution_json(total, a);
    for (const EffectInfo& e : effect_table) CHECK(j.contains(std::string(e.name)) == (e.effect == Effect::texture));
}

TEST_CASE("effects.<name>.evaluator: every effect takes exact, and a bad value is refused", "[attribution]") {
    Scene hybrid = shipped("fig15_11_shadow_mapping", {{"effects.shadow.evaluator", "exact"}});
    CHECK(hybrid.raster_evaluators[Effect::shadow] == Evaluator::exact);
    CHECK(shipped("fig15_11_shadow_mapping").raster_evaluators == raster_default_evaluators());
    CHECK(shipped("fig15_8_moved_cube", {{"effects.reflection.evaluator", "exact"}})
              .raster_evaluators[Effect::reflection] == Evaluator::exact);
    CHECK(shipped("fig15_1_basic_texturing", {{"effects.texture.evaluator", "exact"}})
              .raster_evaluators[Effect::texture] == Evaluator::exact);
    CHECK(shipped("fig15_2_normal_mapping", {{"effects.normal_map.evaluator", "exact"}})
              .raster_evaluators[Effect::normal_map] == Evaluator::exact);
    for (const EffectInfo& e : effect_table) {  // every row has both evaluators in both renderers
        INFO(e.name);
        CHECK(e.mixable);
        std::string key = "effects." + std::string(e.name) + ".evaluator";
        CHECK(shipped("fig15_8_moved_cube", {{key, "exact"}}).raster_evaluators[e.effect] == Evaluator::exact);
    }
    CHECK_THROWS_AS(shipped("fig15_11_shadow_mapping", {{"effects.shadow.evaluator", "rays"}}), InputError);
    CHECK_THROWS_AS(require_all_approx(hybrid, hybrid.raster_evaluators, "gl"), InputError);
}

TEST_CASE("run --attribute writes the attribution and the evaluators into report.json", "[attribution]") {
    std::filesystem::path dir = temp_dir("attribute");
    CommandResult r = run_rastertruth("run " + source_dir("scenes/fig15_11_shadow_mapping.json") + " -o " + (dir / "out").string() +
                                          " --set camera.width=48 --set camera.height=36 --repeat 1 --attribute",
                                      dir);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("attribution shadow: rmse alone") != std::string::npos);
    nlohmann::json report = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
    CHECK(report["evaluators"]["raster"]["shadow"] == "approx");
    CHECK(report["evaluators"]["truth"]["shadow"] == "exact");
    const nlohmann::json& shadow = report["attribution"]["shadow"];
    CHECK(shadow["time_ms"]["alone"].get<double>() > 0.0);
    CHECK(shadow["time_ms"]["with_exact"].get<double>() > 0.0);
    CHECK(shadow["alone"]["masks"].contains("shadow_boundary"));
    CHECK(shadow["counters"]["with_exact"]["rays.shadow"].get<int>() > 0);
    // The error budget in report.html, with each variant's error map written beside it.
    std::string html = slurp(dir / "out" / "report.html");
    CHECK(html.find("<table id=\"attribution\">") != std::string::npos);
    CHECK(html.find("id=\"attribution-shadow-alone\"") != std::string::npos);
    CHECK(std::filesystem::is_regular_file(dir / "out" / "attribution_shadow_alone.png"));
    CHECK(std::filesystem::is_regular_file(dir / "out" / "attribution_shadow_exact.png"));
    // A run without --attribute into the same folder removes them and has no budget.
    REQUIRE(run_rastertruth("run " + source_dir("scenes/fig15_11_shadow_mapping.json") + " -o " + (dir / "out").string() +
                                " --set camera.width=48 --set camera.height=36 --repeat 1",
                            dir).exit_code == 0);
    CHECK_FALSE(std::filesystem::exists(dir / "out" / "attribution_shadow_alone.png"));
    CHECK(slurp(dir / "out" / "report.html").find("<table id=\"attribution\">") == std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("check --attribute splits each case's error, and is refused with --renderer gl", "[attribution][check]") {
    std::filesystem::path dir = temp_dir("check-attribute");
    std::ofstream(dir / "suite.json") << R"({"suite": "budget", "cases": [
      {"name": "shadows", "scene": ")" + source_dir("scenes/fig15_11_shadow_mapping.json") + R"(",
       "set": ["camera.width=48", "camera.height=36"], "fail": {"rmse": 1}},
      {"name": "plain", "scene": ")" + source_dir("scenes/fig15_1_basic_texturing.json") + R"(",
       "set": ["camera.width=32", "camera.height=32"], "fail": {"rmse": 1}}]})";
    CommandResult r = run_rastertruth("check " + (dir / "suite.json").string() + " --repeat 1 --attribute -o " +
                                          (dir / "out").string(), dir);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("  attribution shadow: rmse alone") != std::string::npos);
    nlohmann::json summary = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
    const nlohmann::json& shadows = summary["cases"][0]["attribution"];
    // The shadow map is the only approximation of fig15_11 that has variants: alone it gives an error, and
    // making it exact removes error from the shadow boundary.
    CHECK(shadows["shadow"]["alone"]["all"]["rmse"].get<double>() > 0.0);
    CHECK(shadows["shadow"]["removed_by_exact"]["masks"]["shadow_boundary"]["mse"].get<double>() > 0.0);
    // fig15_1's only effect with variants is texturing: no shadow variant ran.
    CHECK_FALSE(summary["cases"][1]["attribution"].contains("shadow"));
    nlohmann::json report = nlohmann::json::parse(slurp(dir / "out" / "shadows" / "report.json"));
    CHECK(report["attribution"]["shadow"]["counters"]["with_exact"]["rays.shadow"].get<int>() > 0);
    CHECK(report["attribution"]["not_attributed"].empty());

    CommandResult gl = run_rastertruth("check " + (dir / "suite.json").string() + " --attribute --renderer gl", dir);
    CHECK(gl.exit_code == 4);
    CHECK(gl.err.find("--attribute") != std::string::npos);
    std::filesystem::remove_all(dir);
}

namespace {

// report.json's attribution as app/attribution.h writes it, with made-up values.
nlohmann::json attributed_report() {
    using nlohmann::json;
    json alone = {{"all", {{"rmse", 0.02}, {"ssim", 0.9}}}, {"masks", {{"shadow_boundary", {{"rmse", 0.1}}}}}};
    json removed = {{"all", {{"mse", 4e-4}}}, {"masks", {{"shadow", {{"mse", 1e-3}}}}}};
    return {{"attribution", {{"shadow", {{"alone", alone}, {"removed_by_exact", removed}}},
                             {"remainder", {{"all", {{"mse", 1e-5}}}, {"masks", json::object()}}},
                             {"not_attributed", json::array()}}}};
}

} // namespace

TEST_CASE("gates: attribution keys bound an effect's error alone, what exact removes and the remainder", "[attribution][ci]") {
    const nlohmann::json report = attributed_report();
    const auto gate = [](const std::string& key, const std::string& value) {
        return parse_gate(key, value, Severity::fail, "--fail");
    };
    const auto result = [&](const std::string& key, const std::string& value) {
        return evaluate_gate(gate(key, value), {&report, nullptr, nullptr});
    };
    CHECK(result("attribution.shadow.alone.rmse", "0.03").held);
    CHECK(result("attribution.shadow.alone.rmse", "0.03").value == 0.02);
    CHECK_FALSE(result("attribution.shadow.alone.rmse", "0.01").held);
    CHECK(result("attribution.shadow.alone.masks.shadow_boundary.rmse", "0.1").held);  // at most: the bound holds
    CHECK_FALSE(result("attribution.shadow.alone.masks.shadow_boundary.rmse", "0.09").held);
    CHECK(result("attribution.shadow.alone.ssim", "0.85").held);  // higher is better: at least
    CHECK_FALSE(result("attribution.shadow.alone.ssim", "0.95").held);
    CHECK(result("attribution.shadow.removed_by_exact.masks.shadow.mse", "1e-3").held);
    CHECK_FALSE(result("attribution.shadow.removed_by_exact.mse", "1e-4").held);
    CHECK(result("attribution.remainder.mse", "1e-5").held);
    CHECK_FALSE(result("attribution.remainder.mse", "1e-6").held);
    CHECK_FALSE(needs_baseline(gate("attribution.shadow.alone.rmse", "1")));
    CHECK(is_gate_key("attribution.shadow.alone.rmse"));

    // Shapes refused before anything runs: a ratio, an effect without variants, a part or metric that is not there.
    CHECK_THROWS_AS(gate("attribution.shadow.alone.rmse", "1.1x"), InputError);
    CHECK_THROWS_WITH(gate("attribution.fog.alone.rmse", "1"), Catch::Contains("shadow"));
    CHECK_THROWS_AS(gate("attribution.shadow.exact.rmse", "1"), InputError);
    CHECK_THROWS_AS(gate("attribution.shadow.alone", "1"), InputError);
    CHECK_THROWS_AS(gate("attribution.shadow.alone.speed", "1"), InputError);
    CHECK_THROWS_WITH(gate("attribution.shadow.removed_by_exact.ssim", "1"), Catch::Contains("dssim"));
    CHECK_THROWS_AS(gate("attribution.remainder", "1"), InputError);

    // What the report lacks: no attribution at all, an effect the plan does not have, a mask it does not have.
    const nlohmann::json plain = {{"metrics", {{"all", {{"rmse", 0.1}}}}}};
    CHECK_THROWS_WITH(evaluate_gate(gate("attribution.shadow.alone.rmse", "1"), {&plain, nullptr, nullptr}),
                      Catch::Contains("--attribute"));
    nlohmann::json no_shadow = report;
    no_shadow["attribution"].erase("shadow");
    CHECK_THROWS_WITH(evaluate_gate(gate("attribution.shadow.alone.rmse", "1"), {&no_shadow, nullptr, nullptr}),
                      Catch::Contains("attributed: none"));
    CHECK_THROWS_AS(result("attribution.shadow.alone.masks.mirror.rmse", "1"), InputError);
}

TEST_CASE("check --attribute with a gate on an attribution key fails above it and passes below", "[attribution][check][ci]") {
    std::filesystem::path dir = temp_dir("check-attribution-gate");
    const auto suite = [&](const std::string& limit) {
        std::ofstream(dir / "suite.json") << R"({"suite": "budget", "cases": [
          {"name": "shadows", "scene": ")" + source_dir("scenes/fig15_11_shadow_mapping.json") + R"(",
           "set": ["camera.width=48", "camera.height=36"], "fail": {"attribution.shadow.alone.rmse": )" + limit + "}}]}";
        return run_rastertruth("check " + (dir / "suite.json").string() + " --repeat 1 --attribute -o " +
                                   (dir / "out").string(), dir);
    };
    CommandResult loose = suite("1");
    INFO(loose.out << loose.err);
    REQUIRE(loose.exit_code == 0);
    nlohmann::json report = nlohmann::json::parse(slurp(dir / "out" / "shadows" / "report.json"));
    const double alone = report["attribution"]["shadow"]["alone"]["all"]["rmse"].get<double>();
    REQUIRE(alone > 0.0);
    CHECK(report["check"]["gates"][0]["value"].get<double>() == alone);
    CHECK(report["check"]["gates"][0]["held"] == true);

    char half[32];
    std::snprintf(half, sizeof half, "%.17g", alone / 2.0);
    CommandResult tight = suite(half);
    INFO(tight.out << tight.err);
    CHECK(tight.exit_code == 2);
    CHECK(tight.out.find("EXCEEDED attribution.shadow.alone.rmse fail") != std::string::npos);

    CommandResult without = run_rastertruth("check " + (dir / "suite.json").string() + " --repeat 1", dir);
    CHECK(without.exit_code == 4);
    CHECK((without.out + without.err).find("give check --attribute") != std::string::npos);
    std::filesystem::remove_all(dir);
}

namespace {

Scene small_fig15_8(std::vector<Override> overrides = {}) {
    overrides.push_back({"camera.width", "64"});
    overrides.push_back({"camera.height", "64"});
    overrides.push_back({"reflection.cube_size", "64"});
    return load_scene(source_dir("scenes/fig15_8_moved_cube.json"), overrides);
}

EvaluatorChoice only(EvaluatorChoice choice, Effect e, Evaluator which) {
    choice[e] = which;
    return choice;
}

// Pixels of `image` whose object id is `object`.
std::uint64_t pixels_of(const Image& image, int object) {
    std::uint64_t n = 0;
    for (float id : image.aovs.at("object_id").data) n += id == float(object) ? 1 : 0;
    return n;
}

bool same_colour_bits(const Image& a, const Image& b) {
    return a.rgba.size() == b.rgba.size() &&
           std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(a.rgba[0])) == 0;
}

constexpr int sphere = 1;  // fig15_8's mirror object

} // namespace

TEST_CASE("the raster with exact reflections (ray-traced mirrors in a rasterized frame) matches the truth on the mirror",
          "[attribution][reflection]") {
    Scene scene = small_fig15_8();
    EffectPlan plan = plan_effects(scene);
    REQUIRE(plan.reflection);
    Comparison approx = run_comparison(scene);
    EvaluatorChoice exact = only(raster_default_evaluators(), Effect::reflection, Evaluator::exact);
    RenderResult hybrid = render_raster_with(scene, plan, exact);
    // The truth's reflected rays replace the cube-map passes: one per mirror fragment (the sphere is convex).
    CHECK(hybrid.counters.count("passes.reflection") == 0);
    CHECK_FALSE(has_pass(hybrid, "reflection"));
    CHECK(has_pass(hybrid, "reflection_bvh_build"));
    CHECK(hybrid.side_images.empty());
    CHECK(hybrid.counters.at("rays.reflection") == pixels_of(hybrid.image, sphere));
    CHECK(approx.raster.counters.at("passes.reflection") == 6);
    // Both shade the same reflected hits with the same code: what is left on the mirror is the raster's own
    // sampling of the sphere (its interpolated points and normals), against the cube map's single viewpoint.
    Comparison c = compare_renders(scene, plan, hybrid, approx.truth);
    double approx_mirror = mask_rmse(approx, "mirror"), hybrid_mirror = mask_rmse(c, "mirror");
    WARN("fig15_8 64x64 mirror rmse: cube map " << approx_mirror << ", reflection rays " << hybrid_mirror);
    CHECK(approx_mirror > 0.1);  // the single-viewpoint error (measured 0.17 at 96 x 72)
    CHECK(hybrid_mirror < 0.1 * approx_mirror);
    // The rest of the frame is the approximate raster's, bit for bit, where no mirror is seen.
    const auto& ids = approx.raster.image.aovs.at("object_id").data;
    bool same_elsewhere = true;
    for (std::size_t i = 0; i < ids.size(); ++i)
        if (ids[i] != float(sphere)) same_elsewhere &= hybrid.image.rgba[i] == approx.raster.image.rgba[i];
    CHECK(same_elsewhere);
    // The same bits for any thread count.
    auto [one, two] = raster_at_one_and_two_threads(scene, plan, exact);
    CHECK(same_colour_bits(one.image, two.image));
    CHECK(same_colour_bits(one.image, hybrid.image));
    CHECK(one.counters.at("rays.reflection") == two.counters.at("rays.reflection"));
}

TEST_CASE("the raster with exact reflections shades what its mirror shows with the frame's own shadows",
          "[attribution][reflection]") {
    Scene scene = small_fig15_8({{"lights.0.cast_shadows", "true"}});
    EffectPlan plan = plan_effects(scene);
    REQUIRE(plan.shadow);
    RenderResult truth = render_truth(scene, plan);
    // Only reflection exact: the reflected hits read shadow maps (their own depth passes), no shadow ray is cast.
    RenderResult maps = render_raster_with(scene, plan, only(raster_default_evaluators(), Effect::reflection, Evaluator::exact));
    CHECK(maps.counters.count("rays.shadow") == 0);
    CHECK(maps.counters.at("passes.shadow") == 2 * 6);  // the main pass's and the reflected hits' (a point light)
    CHECK(has_pass(maps, "reflection_shadow_maps"));
    // Both exact: shadow rays at the fragments and at the reflected hits, and no depth pass at all.
    EvaluatorChoice both = only(only(raster_default_evaluators(), Effect::reflection, Evaluator::exact), Effect::shadow,
                                Evaluator::exact);
    RenderResult rays = render_raster_with(scene, plan, both);
    CHECK(rays.counters.count("passes.shadow") == 0);
    CHECK(rays.counters.count("passes.reflection") == 0);
    CHECK(rays.counters.at("rays.shadow") > 0);
    // With every mixable effect exact, the raster matches the truth on what the mirror shows in shadow; with
    // the shadow maps it keeps their error there.
    Comparison c_rays = compare_renders(scene, plan, rays, truth), c_maps = compare_renders(scene, plan, maps, truth);
    double seen_rays = mask_rmse(c_rays, "mirror_shadow_boundary"), seen_maps = mask_rmse(c_maps, "mirror_shadow_boundary");
    WARN("fig15_8 with shadows 64x64, mirror_shadow_boundary rmse: reflection rays with shadow rays " << seen_rays
         << ", with shadow maps " << seen_maps);
    CHECK(c_rays.mask_metrics.at("mirror_shadow_boundary").pixels > 0);
    CHECK(seen_rays < 0.5 * seen_maps);
}

TEST_CASE("the truth with cube maps carries the reflection map's error alone, and keeps its mirror masks",
          "[attribution][reflection]") {
    Scene scene = small_fig15_8({{"lights.0.cast_shadows", "true"}});
    EffectPlan plan = plan_effects(scene);
    Comparison approx = run_comparison(scene);
    RenderResult alone = render_truth_with(scene, plan, only(truth_default_evaluators(), Effect::reflection, Evaluator::approx));
    // The cube maps replace the reflection rays; the faces use shadow rays, as the rest of this truth does.
    CHECK(alone.counters.at("passes.reflection") == 6);
    CHECK(has_pass(alone, "reflection"));
    CHECK(alone.counters.count("rays.reflection") == 0);
    CHECK_FALSE(has_pass(alone, "reflection_rays"));
    CHECK(alone.counters.count("passes.shadow") == 0);
    CHECK(alone.counters.at("rays.shadow") > approx.truth.counters.at("rays.shadow"));  // the faces' rays too
    // The masks of what mirrors show are the truth's reflected paths', traced for them alone.
    CHECK(alone.counters.at("rays.mirror_masks") == approx.truth.counters.at("rays.reflection"));
    for (const char* mask : {"mirror", "mirror_shadow", "mirror_shadow_boundary", "shadow"})
        CHECK(alone.image.aovs.at(mask).data == approx.truth.image.aovs.at(mask).data);
    CHECK(alone.side_images.at("mirror_reaches").aovs.at("object_id").data ==
          approx.truth.side_images.at("mirror_reaches").aovs.at("object_id").data);
    // Its mirror pixels are the raster's: the same cube maps looked up from nearly the same points.
    Comparison against_raster = compare_renders(scene, plan, approx.raster, alone);
    double to_raster = mask_rmse(against_raster, "mirror"), to_truth = mask_rmse(approx, "mirror");
    WARN("fig15_8 with shadows 64x64, mirror rmse of the truth with cube maps: to the raster " << to_raster
         << "; the raster to the truth " << to_truth);
    CHECK(to_raster < 0.1 * to_truth);
    // Off the mirror it is the truth, bit for bit.
    const auto& mirror = approx.truth.image.aovs.at("mirror").data;
    bool same_elsewhere = true;
    for (std::size_t i = 0; i < mirror.size(); ++i)
        if (mirror[i] == 0.0f) same_elsewhere &= alone.image.rgba[i] == approx.truth.image.rgba[i];
    CHECK(same_elsewhere);
    // The same bits for any thread count.
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    RenderResult one = render_truth_with(scene, plan, only(truth_default_evaluators(), Effect::reflection, Evaluator::approx));
    CHECK(same_colour_bits(one.image, alone.image));
}

TEST_CASE("attribution on a mirror with shadows: reflection and shadow alone plus the remainder are the total",
          "[attribution][reflection]") {
    Scene scene = small_fig15_8({{"lights.0.cast_shadows", "true"}});
    Comparison total = run_comparison(scene);
    Attribution a = run_attribution(scene, total, 0);
    REQUIRE(a.variants.size() == 3);  // texture, reflection, shadow
    const AttributionVariant& reflection = a.variants[1];
    REQUIRE(reflection.effect == "reflection");
    CHECK(reflection.with_exact.raster.counters.count("passes.reflection") == 0);
    CHECK(reflection.with_exact.raster.counters.at("rays.reflection") > 0);
    CHECK(reflection.alone.raster.counters.count("rays.reflection") == 0);
    // The cube map's error alone sits on the mirror: off it the variant is the truth, so all of its squared
    // error is the mirror's.
    const Metrics& all = reflection.alone.metrics;
    const Metrics& on_mirror = reflection.alone.mask_metrics.at("mirror");
    double sse_all = all.rmse * all.rmse * double(all.pixels);
    double sse_mirror = on_mirror.rmse * on_mirror.rmse * double(on_mirror.pixels);
    CHECK(sse_mirror == Approx(sse_all).epsilon(1e-6));
    double mirror_total = mask_rmse(total, "mirror");
    WARN("fig15_8 with shadows 64x64, mirror rmse: total " << mirror_total << ", cube map alone " << on_mirror.rmse
         << ", left with reflection exact " << mask_rmse(reflection.with_exact, "mirror"));
    CHECK(on_mirror.rmse > 0.8 * mirror_total);  // the mirror's error is the cube map's
    CHECK(mask_rmse(reflection.with_exact, "mirror") < 0.2 * mirror_total);

    nlohmann::json j = attribution_json(total, a);
    for (const char* part : {"all", "masks"}) {
        const nlohmann::json& totals = j["total"][part];
        for (const std::string& m : decomposed_metrics()) {
            // The texture's part (fig15_8's textured floor) is a third term of the sum.
            auto add_up = [&](const nlohmann::json& t, const nlohmann::json& r, const nlohmann::json& s,
                              const nlohmann::json& tex, const nlohmann::json& rem) {
                INFO(part << " " << m);
                if (t.is_null()) return;
                CHECK(r.get<double>() + s.get<double>() + tex.get<double>() + rem.get<double>() ==
                      Approx(t.get<double>()).margin(1e-12));
            };
            if (std::string(part) == "all") {
                add_up(totals[m], j["reflection"]["alone_decomposed"]["all"][m], j["shadow"]["alone_decomposed"]["all"][m],
                       j["texture"]["alone_decomposed"]["all"][m], j["remainder"]["all"][m]);
                continue;
            }
            for (const auto& [mask, t] : totals.items())
                add_up(t[m], j["reflection"]["alone_decomposed"]["masks"][mask][m],
                       j["shadow"]["alone_decomposed"]["masks"][mask][m],
                       j["texture"]["alone_decomposed"]["masks"][mask][m], j["remainder"]["masks"][mask][m]);
        }
    }
}

TEST_CASE("run with effects.reflection.evaluator=exact: a hybrid frame, recorded in report.json", "[attribution][reflection]") {
    std::filesystem::path dir = temp_dir("hybrid-reflection");
    CommandResult r = run_rastertruth("run " + source_dir("scenes/fig15_8_moved_cube.json") + " -o " + (dir / "out").string() +
                                          " --set camera.width=48 --set camera.height=36 --set reflection.cube_size=32"
                                          " --set effects.reflection.evaluator=exact --repeat 1",
                                      dir);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    nlohmann::json report = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
    CHECK(report["evaluators"]["raster"]["reflection"] == "exact");
    CHECK(report["evaluators"]["truth"]["reflection"] == "exact");
    const nlohmann::json& counters = report["renderers"]["raster"]["counters"];
    CHECK(counters["rays.reflection"].get<int>() > 0);
    CHECK_FALSE(counters.contains("passes.reflection"));
    CHECK_FALSE(std::filesystem::exists(dir / "out" / "reflection_map_1_sphere.exr"));
    CHECK(report["metrics"]["masks"]["mirror"]["rmse"].get<double>() < 1e-3);
    std::filesystem::remove_all(dir);
}

namespace {

// fig15_4_projector_occluded small: a ball between the projector and the wall.
Scene small_occluded_projector(std::vector<Override> overrides = {}) {
    overrides.push_back({"camera.width", "96"});
    overrides.push_back({"camera.height", "72"});
    return load_scene(source_dir("scenes/fig15_4_projector_occluded.json"), overrides);
}

// RMSE of a and b's colour over the pixels where `keep` says so.
template <class Keep> double rmse_where(const Image& a, const Image& b, Keep keep) {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) {
        if (!keep(i)) continue;
        for (int c = 0; c < 3; ++c) sum += std::pow(double(a.rgba[i][c]) - double(b.rgba[i][c]), 2.0);
        ++n;
    }
    return n == 0 ? 0.0 : std::sqrt(sum / (3.0 * double(n)));
}

} // namespace

TEST_CASE("the raster with the exact projector (projector rays in a rasterized frame) matches the truth where the ball "
          "occludes it", "[attribution][projector]") {
    Scene scene = small_occluded_projector();
    EffectPlan plan = plan_effects(scene);
    REQUIRE(plan.projector);
    Comparison approx = run_comparison(scene);
    EvaluatorChoice exact = only(raster_default_evaluators(), Effect::projector, Evaluator::exact);
    RenderResult hybrid = render_raster_with(scene, plan, exact);
    // The truth's visibility rays replace the projector's varying: one ray per fragment the projector faces in
    // its frustum, at most one per fragment here (one projector).
    CHECK(hybrid.counters.count("fragments.projector") == 0);
    CHECK(approx.raster.counters.at("fragments.projector") == approx.raster.counters.at("fragments.shaded"));
    CHECK(has_pass(hybrid, "projector_bvh_build"));
    CHECK(hybrid.counters.at("rays.projector") > 0);
    CHECK(hybrid.counters.at("rays.projector") <= hybrid.counters.at("fragments.shaded"));
    Comparison c = compare_renders(scene, plan, hybrid, approx.truth);
    double approx_occluded = mask_rmse(approx, "projector_occluded"), hybrid_occluded = mask_rmse(c, "projector_occluded");
    double approx_lit = mask_rmse(approx, "projector_lit"), hybrid_lit = mask_rmse(c, "projector_lit");
    WARN("fig15_4_projector_occluded 96x72 rmse, projector_occluded: varying " << approx_occluded << ", rays "
         << hybrid_occluded << "; projector_lit: varying " << approx_lit << ", rays " << hybrid_lit);
    CHECK(approx.mask_metrics.at("projector_occluded").pixels > 50);
    CHECK(approx_occluded > 0.05);                   // the light projected through the ball
    CHECK(hybrid_occluded < 0.05 * approx_occluded);  // what is left: the raster's sampling of the wall
    CHECK(hybrid_lit < 0.01);
    CHECK(c.metrics.rmse < 0.5 * approx.metrics.rmse);
    // The same bits for any thread count.
    auto [one, two] = raster_at_one_and_two_threads(scene, plan, exact);
    CHECK(same_colour_bits(one.image, two.image));
    CHECK(same_colour_bits(one.image, hybrid.image));
    CHECK(one.counters.at("rays.projector") == two.counters.at("rays.projector"));
}

TEST_CASE("the truth with the projector's varying lights what the ball occludes, and keeps its projector masks",
          "[attribution][projector]") {
    Scene scene = small_occluded_projector();
    EffectPlan plan = plan_effects(scene);
    Comparison approx = run_comparison(scene);
    EvaluatorChoice lookup = only(truth_default_evaluators(), Effect::projector, Evaluator::approx);
    RenderResult alone = render_truth_with(scene, plan, lookup);
    // The raster's lookup replaces the exact mapping at every hit; the rays are traced for the masks alone.
    CHECK(alone.counters.count("rays.projector") == 0);
    CHECK_FALSE(has_pass(alone, "projector_rays"));
    CHECK(has_pass(alone, "projector_mask_rays"));
    CHECK(alone.counters.at("rays.projector_masks") == approx.truth.counters.at("rays.projector"));
    CHECK(alone.counters.at("fragments.projector") == alone.counters.at("rays.hit"));  // one projector, no mirror
    for (const char* mask : {"projector_lit", "projector_occluded"})
        CHECK(alone.image.aovs.at(mask).data == approx.truth.image.aovs.at(mask).data);
    // Where the ball occludes the projector the truth with the varying is lit as the raster is; elsewhere it is
    // the truth up to the divide's rounding.
    const auto& occluded = approx.truth.image.aovs.at("projector_occluded").data;
    auto on = [&](std::size_t i) { return occluded[i] > 0.5f; };
    auto off = [&](std::size_t i) { return occluded[i] < 0.5f; };
    double to_raster = rmse_where(alone.image, approx.raster.image, on);
    double to_truth = rmse_where(alone.image, approx.truth.image, on);
    double elsewhere = rmse_where(alone.image, approx.truth.image, off);
    WARN("fig15_4_projector_occluded 96x72, truth with the varying: rmse on projector_occluded to the raster "
         << to_raster << ", to the truth " << to_truth << "; elsewhere to the truth " << elsewhere);
    CHECK(to_truth > 0.05);
    CHECK(to_raster < 0.05 * to_truth);
    CHECK(elsewhere < 1e-4);
    double brighter = 0.0, darker = 0.0;
    for (std::size_t i = 0; i < occluded.size(); ++i)
        if (on(i)) (alone.image.rgba[i].r > approx.truth.image.rgba[i].r + 0.01f ? brighter : darker) += 1.0;
    CHECK(brighter > 0.9 * (brighter + darker));
    // The same bits for any thread count.
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    RenderResult one = render_truth_with(scene, plan, lookup);
    CHECK(same_colour_bits(one.image, alone.image));
}

TEST_CASE("attribution on a projector with shadows: projector and shadow alone plus the remainder are the total",
          "[attribution][projector]") {
    Scene scene = small_occluded_projector({{"lights.0.cast_shadows", "true"}});
    Comparison total = run_comparison(scene);
    REQUIRE(total.plan.shadow);
    Attribution a = run_attribution(scene, total, 0);
    REQUIRE(a.variants.size() == 2);
    CHECK(a.not_attributed.empty());
    const AttributionVariant& projector = a.variants[0];
    REQUIRE(projector.effect == "projector");
    REQUIRE(a.variants[1].effect == "shadow");
    // Each variant's counters prove its evaluators: the projector's alone has the lookup and the shadow rays,
    // with the projector exact the raster has the projector rays and the shadow maps.
    const Counters& alone = projector.alone.raster.counters;
    const Counters& with_exact = projector.with_exact.raster.counters;
    CHECK(alone.count("rays.projector") == 0);
    CHECK(alone.at("fragments.projector") > 0);
    CHECK(alone.at("rays.shadow") > 0);
    CHECK(with_exact.at("rays.projector") > 0);
    CHECK(with_exact.count("fragments.projector") == 0);
    CHECK(with_exact.at("passes.shadow") == 6);
    CHECK(a.variants[1].alone.raster.counters.at("rays.projector") > 0);  // shadow alone: the projector exact
    // The varying's error alone sits where the ball occludes the projector.
    double occluded_total = mask_rmse(total, "projector_occluded");
    double occluded_alone = mask_rmse(projector.alone, "projector_occluded");
    WARN("fig15_4_projector_occluded with shadows 96x72, projector_occluded rmse: total " << occluded_total
         << ", varying alone " << occluded_alone << ", left with the projector exact "
         << mask_rmse(projector.with_exact, "projector_occluded"));
    CHECK(occluded_alone > 0.8 * occluded_total);
    CHECK(mask_rmse(projector.with_exact, "projector_occluded") < 0.2 * occluded_total);

    nlohmann::json j = attribution_json(total, a);
    for (const std::string& m : decomposed_metrics()) {
        INFO(m);
        const nlohmann::json& t = j["total"]["all"][m];
        if (t.is_null()) continue;
        double parts = j["projector"]["alone_decomposed"]["all"][m].get<double>() +
                       j["shadow"]["alone_decomposed"]["all"][m].get<double>() + j["remainder"]["all"][m].get<double>();
        CHECK(parts == t.get<double>());  // the remainder is defined as what the parts leave: exactly
        for (const auto& [mask, tm] : j["total"]["masks"].items()) {
            INFO(mask);
            if (tm[m].is_null()) continue;
            double mask_parts = j["projector"]["alone_decomposed"]["masks"][mask][m].get<double>() +
                                j["shadow"]["alone_decomposed"]["masks"][mask][m].get<double>() +
                                j["remainder"]["masks"][mask][m].get<double>();
            CHECK(mask_parts == Approx(tm[m].get<double>()).margin(1e-15));
        }
    }
}

TEST_CASE("a scene without a projector gets no projector variant and no projector work", "[attribution][projector]") {
    Scene scene = shipped("fig15_11_shadow_mapping");
    Comparison total = run_comparison(scene);
    Attribution a = run_attribution(scene, total, 0);
    REQUIRE(a.variants.size() == 1);
    CHECK(a.variants[0].effect == "shadow");
    for (const RenderResult* r : {&a.variants[0].alone.raster, &a.variants[0].with_exact.raster})
        for (const char* counter : {"fragments.projector", "rays.projector", "rays.projector_masks"})
            CHECK(r->counters.count(counter) == 0);
    CHECK_FALSE(attribution_json(total, a).contains("projector"));
}

TEST_CASE("the projector's choice reaches what mirrors show: the reflected hits use the frame's projector evaluator",
          "[attribution][projector][reflection]") {
    Scene scene = load_scene(source_dir("scenes/fig15_4_projector.json"),
                             {{"camera.width", "64"}, {"camera.height", "48"}, {"materials.0.mirror", "true"},
                              {"truth.max_depth", "3"}, {"reflection.cube_size", "32"}});
    EffectPlan plan = plan_effects(scene);
    REQUIRE(plan.reflection);
    REQUIRE(plan.projector);
    EvaluatorChoice reflection_exact = only(raster_default_evaluators(), Effect::reflection, Evaluator::exact);
    RenderResult lookup = render_raster_with(scene, plan, reflection_exact);
    // Only reflection exact: the reflected hits get the raster's varying (counted with the fragments'), no ray.
    CHECK(lookup.counters.count("rays.projector") == 0);
    CHECK(lookup.counters.at("fragments.projector") > lookup.counters.at("fragments.shaded"));
    // Both exact: the fragments' and the reflected hits' projector rays, no varying.
    RenderResult rays = render_raster_with(scene, plan, only(reflection_exact, Effect::projector, Evaluator::exact));
    CHECK(rays.counters.count("fragments.projector") == 0);
    CHECK(rays.counters.at("rays.projector") > 0);
    // The truth with only reflection approximated shades its cube faces with projector rays (added to its own),
    // with only the projector approximated it casts none for light.
    RenderResult truth = render_truth(scene, plan);
    RenderResult maps = render_truth_with(scene, plan, only(truth_default_evaluators(), Effect::reflection, Evaluator::approx));
    CHECK(maps.counters.at("rays.projector") > truth.counters.at("rays.projector"));
    CHECK(has_pass(maps, "projector_bvh_build"));
    RenderResult varying = render_truth_with(scene, plan, only(truth_default_evaluators(), Effect::projector, Evaluator::approx));
    CHECK(varying.counters.count("rays.projector") == 0);
    CHECK(varying.counters.at("rays.projector_masks") == truth.counters.at("rays.projector"));
    // Both approximated in the truth: the cube faces' lookups are the raster's varying, and they are counted with
    // the hits' own lookups; with the projector exact the faces cast projector rays and look nothing up.
    CHECK(maps.counters.count("fragments.projector") == 0);
    EvaluatorChoice both = only(only(truth_default_evaluators(), Effect::reflection, Evaluator::approx),
                                Effect::projector, Evaluator::approx);
    RenderResult faces = render_truth_with(scene, plan, both);
    CHECK(faces.counters.count("rays.projector") == 0);
    CHECK(faces.counters.at("fragments.projector") > varying.counters.at("fragments.projector"));
}

namespace {

// A made-up 32 x 16 panorama of ramps and stripes.
Image ramps_panorama() {
    Image latlong(32, 16, glm::vec4(0.0f));
    for (std::size_t i = 0; i < latlong.rgba.size(); ++i)
        latlong.rgba[i] = glm::vec4(float(i % 32) / 31.0f, float(i / 32) / 15.0f, float(i % 7) / 6.0f, 1.0f);
    return latlong;
}

// Whether a and b have the same colour bits on every pixel the truth `reference` sees the environment at (its
// object_id -1), and how many such pixels there are.
std::pair<bool, std::size_t> same_background_bits(const Image& a, const Image& b, const Image& reference) {
    const std::vector<float>& id = reference.aovs.at("object_id").data;
    std::size_t n = 0;
    bool same = true;
    for (std::size_t i = 0; i < id.size(); ++i) {
        if (id[i] >= 0.0f) continue;
        ++n;
        same = same && std::memcmp(&a.rgba[i], &b.rgba[i], sizeof(glm::vec4)) == 0;
    }
    return {same, n};
}

} // namespace

TEST_CASE("environment: a cube given as the cube itself has one lookup, so its attribution is exactly 0",
          "[attribution][environment]") {
    // fig15_8 in a made-up environment given as a cube (no panorama behind it): seen as the background, in the
    // cube faces and along the truth's reflected rays that escape.
    Scene scene = small_fig15_8();
    scene.environment.cube = cube_from_latlong("ramps", ramps_panorama(), 16);
    Comparison total = run_comparison(scene);
    REQUIRE(total.plan.environment);
    Attribution a = run_attribution(scene, total, 0);
    REQUIRE(a.variants.size() == 3);  // texture, environment, reflection
    const AttributionVariant& environment = a.variants[1];
    REQUIRE(environment.effect == "environment");
    REQUIRE(a.variants[2].effect == "reflection");
    // The variants are the renderers' own frames: the same cube map, level 0 and filter in both.
    CHECK(same_colour_bits(environment.alone.raster.image, total.truth.image));
    CHECK(same_colour_bits(environment.with_exact.raster.image, total.raster.image));
    CHECK(total.metrics.rmse > 0.01);  // the cube map's single viewpoint (15.5.1) is there to attribute
    nlohmann::json j = attribution_json(total, a);
    for (const std::string& m : decomposed_metrics()) {
        INFO(m);
        if (j["total"]["all"][m].is_null()) continue;
        CHECK(j["environment"]["alone_decomposed"]["all"][m].get<double>() == 0.0);
        CHECK(j["environment"]["removed_by_exact"]["all"][m].get<double>() == 0.0);
        CHECK(j["reflection"]["alone_decomposed"]["all"][m].get<double>() > 0.0);
    }
}

TEST_CASE("environment: a lat-long panorama read directly is the exact evaluator, the cube's resampling its error",
          "[attribution][environment]") {
    // The same environment as a panorama (as a .hdr loads): the cube map is resampled from it, the exact lookup
    // reads it along each direction.
    Scene scene = small_fig15_8();
    Image latlong = ramps_panorama();
    scene.environment.cube = cube_from_latlong("ramps", latlong, 16);
    scene.environment.latlong = {latlong, false};
    Comparison total = run_comparison(scene);
    REQUIRE(total.plan.environment);
    Attribution a = run_attribution(scene, total, 0);
    REQUIRE(a.variants.size() == 3);  // texture, environment, reflection
    const AttributionVariant& environment = a.variants[1];
    REQUIRE(environment.effect == "environment");
    // Where the camera sees the environment, the truth with the cube looks exactly like the raster, and the
    // raster with the panorama exactly like the truth (the same primary directions, core's same lookups).
    auto [truth_with_cube, background] =
        same_background_bits(environment.alone.raster.image, total.raster.image, total.truth.image);
    REQUIRE(background > 100);
    CHECK(truth_with_cube);
    CHECK(same_background_bits(environment.with_exact.raster.image, total.truth.image, total.truth.image).first);
    CHECK_FALSE(same_background_bits(total.raster.image, total.truth.image, total.truth.image).first);
    nlohmann::json j = attribution_json(total, a);
    double alone = j["environment"]["alone_decomposed"]["all"]["mse"].get<double>();
    double removed = j["environment"]["removed_by_exact"]["all"]["mse"].get<double>();
    WARN("fig15_8 64x64 in a 32x16 panorama resampled to a 16-texel cube: environment alone mse " << alone
         << ", removed by exact " << removed << ", total " << j["total"]["all"]["mse"].get<double>());
    CHECK(alone > 0.0);
    CHECK(removed > 0.0);
    // The parts and the remainder add up to the total (to the rounding of their sum).
    double parts = alone + j["texture"]["alone_decomposed"]["all"]["mse"].get<double>() +
                   j["reflection"]["alone_decomposed"]["all"]["mse"].get<double>() +
                   j["remainder"]["all"]["mse"].get<double>();
    CHECK(parts == Approx(j["total"]["all"]["mse"].get<double>()).margin(1e-15));
    // The variants render the same bits at one thread.
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    RenderResult one = render_truth_with(scene, total.plan, only(truth_default_evaluators(), Effect::environment,
                                                                 Evaluator::approx));
    CHECK(same_colour_bits(one.image, environment.alone.raster.image));
}

TEST_CASE("run with effects.projector.evaluator=exact: projector rays in a rasterized frame, recorded in report.json",
          "[attribution][projector]") {
    std::filesystem::path dir = temp_dir("hybrid-projector");
    CommandResult r = run_rastertruth("run " + source_dir("scenes/fig15_4_projector_occluded.json") + " -o " +
                                          (dir / "out").string() +
                                          " --set camera.width=48 --set camera.height=36"
                                          " --set effects.projector.evaluator=exact --repeat 1",
                                      dir);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    nlohmann::json report = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
    CHECK(report["evaluators"]["raster"]["projector"] == "exact");
    CHECK(report["evaluators"]["truth"]["projector"] == "exact");
    const nlohmann::json& counters = report["renderers"]["raster"]["counters"];
    CHECK(counters["rays.projector"].get<int>() > 0);
    CHECK_FALSE(counters.contains("fragments.projector"));
    CHECK(report["metrics"]["masks"]["projector_occluded"]["rmse"].get<double>() < 0.05);
    std::filesystem::remove_all(dir);
}

TEST_CASE("run --attribute on fig15_2 gives normal_map its variants: the baked map alone, exact normals in the raster",
          "[attribution][normal_map]") {
    std::filesystem::path dir = temp_dir("attribute_normal_map");
    CommandResult r = run_rastertruth("run " + source_dir("scenes/fig15_2_normal_mapping.json") + " -o " +
                                          (dir / "out").string() +
                                          " --set camera.width=48 --set camera.height=48"
                                          " --set objects.0.fine_subdivisions=64 --repeat 1 --attribute",
                                      dir);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("attribution normal_map: rmse alone") != std::string::npos);
    nlohmann::json report = nlohmann::json::parse(slurp(dir / "out" / "report.json"));
    CHECK(report["evaluators"]["raster"]["normal_map"] == "approx");
    CHECK(report["evaluators"]["truth"]["normal_map"] == "exact");
    const nlohmann::json& nm = report["attribution"]["normal_map"];
    CHECK(nm["alone"]["masks"].contains("normal_mapped"));
    CHECK(nm["counters"]["alone"]["normal_map.baked_texels"].get<int>() == 256 * 256);
    CHECK_FALSE(nm["counters"]["alone"].contains("triangles.fine_mesh"));
    CHECK(nm["counters"]["with_exact"]["normal_map.exact_normals"].get<int>() > 0);
    CHECK(nm["counters"]["with_exact"]["normal_map.baked_texels"].get<int>() == 0);
    // normal_map is the scene's only mixable effect: its error alone is the whole error but the remainder.
    CHECK(report["attribution"]["not_attributed"].empty());
    double alone = nm["alone"]["all"]["rmse"].get<double>(), total = report["metrics"]["all"]["rmse"].get<double>();
    WARN("fig15_2 at 48x48: RMSE total " << total << ", normal map alone " << alone << ", with exact normals "
                                         << nm["with_exact"]["all"]["rmse"].get<double>());
    CHECK(alone > 0.0);
    CHECK(alone <= total * 1.05);
    std::filesystem::remove_all(dir);
}

TEST_CASE("effects.normal_map.evaluator=exact: the raster shades the coarse rectangle with exact normals",
          "[attribution][normal_map]") {
    Scene hybrid = shipped("fig15_2_normal_mapping", {{"effects.normal_map.evaluator", "exact"},
                                                      {"objects.0.fine_subdivisions", "64"}});
    CHECK(hybrid.raster_evaluators[Effect::normal_map] == Evaluator::exact);
    EffectPlan plan = plan_effects(hybrid);
    auto [one, two] = raster_at_one_and_two_threads(hybrid, plan, hybrid.raster_evaluators);
    CHECK(std::memcmp(one.image.rgba.data(), two.image.rgba.data(), one.image.rgba.size() * sizeof(glm::vec4)) == 0);
    CHECK(one.counters.at("normal_map.exact_normals") == one.counters.at("fragments.shaded"));
    CHECK_FALSE(has_pass(one, "normal_map_bake"));
    CHECK_THROWS_AS(require_all_approx(hybrid, hybrid.raster_evaluators, "gl"), InputError);
}

TEST_CASE("with every evaluator exact the raster is the truth, to float rounding", "[attribution]") {
    // fig15_8 with shadows: textures (15.1), a mirror in an environment (15.3, 15.5.1) and a shadow (15.5.2).
    Scene scene = small_fig15_8({{"lights.0.cast_shadows", "true"}});
    Comparison approx = run_comparison(scene);
    REQUIRE(approx.plan.texture);
    REQUIRE(approx.plan.reflection);
    REQUIRE(approx.plan.shadow);
    RenderResult exact = render_raster_with(scene, approx.plan, EvaluatorChoice::all(Evaluator::exact));
    // Every technique's pass is replaced by the truth's rays: no depth or cube-map pass, no quad footprint.
    CHECK(exact.counters.count("passes.shadow") == 0);
    CHECK(exact.counters.count("passes.reflection") == 0);
    CHECK(exact.counters.at("rays.shadow") > 0);
    CHECK(exact.counters.at("rays.reflection") > 0);
    CHECK(exact.counters.at("texture.footprints") > 0);
    // Both sample each pixel at its centre (the raster's coverage rule, the truth's primary ray), so with every
    // technique exact no pixel differs by more than the float rounding of positions, uvs and normals: measured
    // 4.9e-6 inside and on the silhouettes alike, against 0.073 with every technique approximated.
    const std::vector<float>& silhouette = approx.truth.image.aovs.at("silhouette").data;
    auto inside = [&](std::size_t i) { return silhouette[i] < 0.5f; };
    auto edges = [&](std::size_t i) { return silhouette[i] >= 0.5f; };
    double left = rmse_where(exact.image, approx.truth.image, inside);
    double approximated = rmse_where(approx.raster.image, approx.truth.image, inside);
    double on_edges = rmse_where(exact.image, approx.truth.image, edges);
    WARN("fig15_8 64x64 with shadows, raster against truth off the silhouettes: every evaluator approx "
         << approximated << ", every evaluator exact " << left << "; on the silhouettes, exact " << on_edges);
    CHECK(approximated > 0.01);
    CHECK(left < 1e-4);
    CHECK(on_edges < 1e-4);
}
