// The report's explanations (app/report_prose.h) against the run: for shipped scenes and variants that add or
// remove each effect, report.html has one paragraph per effect of the plan and none for any other, the
// paragraphs choose their text by what the run did, and the numbers they quote are the run's.
#include "app/comparison.h"
#include "app/report_html.h"
#include "app/report_json.h"
#include "app/report_prose.h"
#include "app/scene_library.h"
#include "core/cubemap.h"
#include "core/effects.h"
#include "core/scene_load.h"

#include "tests/app/test_cubes.h"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <regex>
#include <set>

using namespace rt;
using rt::test::direction_cube;

namespace {

// Report images with only the four main PNGs set.
ReportImages main_pngs(const char* raster, const char* truth, const char* error, const char* legend) {
    ReportImages images;
    images.raster_png = raster, images.truth_png = truth, images.error_png = error, images.legend_png = legend;
    return images;
}

Scene shipped(const std::string& name, std::vector<Override> overrides = {}) {
    overrides.push_back({"camera.width", "40"});
    overrides.push_back({"camera.height", "30"});
    for (const SceneEntry& e : list_scenes())
        if (e.name == name) return load_scene(e.path, overrides);
    FAIL("no shipped scene " << name);
    return {};
}

// fig15_8 with only its mirror left (it sees nothing but the environment), in an environment.
Scene lone_mirror() {
    Scene s = shipped("fig15_8_moved_cube");
    std::erase_if(s.meshes, [&](const Mesh& m) { return !s.materials[std::size_t(m.material)].mirror; });
    s.environment.cube = direction_cube(16);
    return s;
}

struct Case {
    std::string name;
    Scene scene;
};

std::vector<Case> cases() {
    std::vector<Case> out;
    for (const char* name : {"fig15_1_basic_texturing", "fig15_2_normal_mapping", "fig15_4_projector",
                             "fig15_4_projector_occluded", "fig15_7_reflection_mapping", "fig15_8_moved_cube",
                             "fig15_11_shadow_mapping"})
        out.push_back({name, shipped(name)});
    out.push_back({"lone mirror in an environment", lone_mirror()});
    Scene env = shipped("fig15_8_moved_cube");
    env.environment.cube = direction_cube(16);
    out.push_back({"fig15_8 in an environment", env});
    out.push_back({"fig15_11 without shadows", shipped("fig15_11_shadow_mapping", {{"lights.0.cast_shadows", "false"}})});
    return out;
}

std::set<std::string> paragraph_effects(const std::string& html) {
    std::set<std::string> out;
    std::regex tag("<p class=\"effect\" data-effect=\"([a-z_]+)\">");
    for (auto it = std::sregex_iterator(html.begin(), html.end(), tag); it != std::sregex_iterator(); ++it)
        out.insert((*it)[1].str());
    return out;
}

std::string paragraph_of(const nlohmann::json& report, const std::string& effect) {
    for (const EffectParagraph& p : effect_paragraphs(report))
        if (p.effect == effect) return p.html;
    return "";
}

std::string g4(const nlohmann::json& report, const std::string& mask) {
    return fmt::format("{:.4g}", report["metrics"]["masks"][mask]["rmse"].get<double>());
}

} // namespace

TEST_CASE("report.html explains exactly the effects of the run's plan, with the run's numbers", "[app][report]") {
    std::set<std::string> seen_planned, seen_absent;
    for (const Case& k : cases()) {
        INFO("case " << k.name);
        Comparison c = run_comparison(k.scene);
        nlohmann::json report = report_json(k.scene, c, {});
        const std::string html = report_html(report, main_pngs("P", "P", "P", "P"));
        const std::vector<std::string> names = c.plan.names();
        CHECK(paragraph_effects(html) == std::set<std::string>(names.begin(), names.end()));
        for (const EffectInfo& e : effect_table) {
            bool planned = in_plan(c.plan, e.effect);
            (planned ? seen_planned : seen_absent).insert(std::string(e.name));
            std::string p = paragraph_of(report, std::string(e.name));
            CHECK(p.empty() != planned);
            if (planned) CHECK(p.find("section " + std::string(e.section)) != std::string::npos);
        }
        CHECK(html.find("blue cube of Figure 15.8") == std::string::npos);
        if (c.plan.reflection) {
            std::string p = paragraph_of(report, "reflection");
            CHECK(p.find(g4(report, "mirror")) != std::string::npos);
            bool passes = c.raster.counters.at("passes.reflection") > 0;
            CHECK((p.find("Figure 15.9") != std::string::npos));
            CHECK((p.find("Reflection mapping (section 15.5.1") != std::string::npos) == passes);
            CHECK((p.find("no cube map was rendered") != std::string::npos) == !passes);
            if (passes) CHECK(p.find("dominates") != std::string::npos);
        }
        if (c.plan.shadow) CHECK(paragraph_of(report, "shadow").find(g4(report, "shadow_boundary")) != std::string::npos);
        if (c.plan.normal_map)
            CHECK(paragraph_of(report, "normal_map").find(g4(report, "normal_mapped")) != std::string::npos);
        if (c.plan.projector)
            CHECK(paragraph_of(report, "projector").find(g4(report, "projector_occluded")) != std::string::npos);
        if (c.plan.environment && c.plan.reflection)
            CHECK(paragraph_of(report, "environment").find("reflect(w, n) = -w + 2(w&middot;n)n") != std::string::npos);
    }
    for (const EffectInfo& e : effect_table) {
        INFO("effect " << e.name);
        CHECK(seen_planned.count(std::string(e.name)));
        CHECK(seen_absent.count(std::string(e.name)));
    }
}

TEST_CASE("the reflection paragraph names the reflected surface with the largest share of the mirror's error",
          "[app][report]") {
    Scene s = shipped("fig15_8_moved_cube");
    Comparison c = run_comparison(s);
    nlohmann::json report = report_json(s, c, {});
    REQUIRE(report.contains("mirror_reaches"));
    const nlohmann::json& reaches = report["mirror_reaches"];
    double shares = 0.0;
    std::uint64_t pixels = 0;
    for (const nlohmann::json& e : reaches) shares += e["share"].get<double>(), pixels += e["pixels"].get<std::uint64_t>();
    CHECK(shares == Approx(1.0));
    CHECK(pixels == report["metrics"]["masks"]["mirror"]["pixels"].get<std::uint64_t>());
    for (std::size_t i = 1; i < reaches.size(); ++i) CHECK(reaches[i - 1]["share"] >= reaches[i]["share"]);
    std::string top = reaches[0]["object"].get<std::string>();
    CHECK(top == "ground");  // the large checkered plane near the mirror, not the cube
    CHECK(paragraph_of(report, "reflection").find("the reflection of " + top + " dominates") != std::string::npos);
}
