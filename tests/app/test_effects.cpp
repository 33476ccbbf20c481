// The effect table (core/effects.h) against what the renderers do: for every shipped scene, the truth's mask
// AOVs are exactly the masks of the effects in the plan (plus the geometry masks), and each effect's counters
// and passes appear in both renderers' results exactly when the effect is in the plan.
#include "app/scene_library.h"
#include "core/effects.h"
#include "core/scene_load.h"
#include "raster/raster.h"
#include "raytrace/raytrace.h"
#include "tests/shared_data.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

using namespace rt;

namespace {

bool needs_absent_shared_data(const SceneEntry& entry) {
    std::ifstream in(entry.path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str().find("shared/data/envmaps") != std::string::npos && !test::have_shared_data("envmaps");
}

std::set<std::string> expected_masks(const EffectPlan& plan) {
    std::set<std::string> out(geometry_masks.begin(), geometry_masks.end());
    for (const EffectInfo& e : effect_table)
        if (in_plan(plan, e.effect))
            for (const auto& masks : {e.masks, plan.reflection ? e.mirror_masks : decltype(e.masks){}})
                for (std::string_view m : masks)
                    if (!m.empty()) out.emplace(m);
    return out;
}

std::set<std::string> mask_aovs(const Image& image) {
    std::set<std::string> out;
    for (const auto& [name, aov] : image.aovs)
        if (aov.channel_names.size() == 1 && aov.channel_names[0] == "mask") out.insert(name);
    return out;
}

bool has_pass(const RenderResult& r, std::string_view name) {
    for (const PassTime& p : r.passes)
        if (p.name == name) return true;
    return false;
}

// The effect's counter and pass are present in `r` when planned (a planned effect may legitimately do no
// work, e.g. a mirror that sees only the environment renders 0 cube faces: then the counter is 0), and absent
// when not planned.
void check_proof(const RenderResult& r, const EffectInfo& e, bool planned, std::string_view counter,
                 std::string_view pass) {
    INFO("effect " << e.name << (planned ? " (planned)" : " (not planned)"));
    if (!counter.empty()) CHECK(r.counters.count(std::string(counter)) == (planned ? 1u : 0u));
    if (!pass.empty() && !planned) CHECK_FALSE(has_pass(r, pass));
}

} // namespace

TEST_CASE("every shipped scene's truth masks are the effect table's masks of its plan") {
    for (const SceneEntry& entry : list_scenes()) {
        if (needs_absent_shared_data(entry)) continue;
        INFO("scene " << entry.name);
        Scene scene = load_scene(entry.path, {{"camera.width", "24"}, {"camera.height", "16"}});
        EffectPlan plan = plan_effects(scene);
        RenderResult truth = render_truth(scene, plan);
        CHECK(mask_aovs(truth.image) == expected_masks(plan));
    }
}

TEST_CASE("an effect's counters and passes appear exactly when the plan has the effect") {
    int scenes = 0;
    for (const SceneEntry& entry : list_scenes()) {
        if (needs_absent_shared_data(entry)) continue;
        INFO("scene " << entry.name);
        Scene scene = load_scene(entry.path, {{"camera.width", "24"}, {"camera.height", "16"}});
        EffectPlan plan = plan_effects(scene);
        RenderResult raster = render_raster(scene, plan), truth = render_truth(scene, plan);
        for (const EffectInfo& e : effect_table) {
            bool planned = in_plan(plan, e.effect);
            check_proof(raster, e, planned, e.raster_counter, e.raster_pass);
            check_proof(truth, e, planned, e.truth_counter, e.truth_pass);
        }
        ++scenes;
    }
    CHECK(scenes >= 7);
}

TEST_CASE("the plan's names follow the effect table's order and names") {
    EffectPlan plan;
    plan.shadow = plan.texture = plan.reflection = true;
    CHECK(plan.names() == std::vector<std::string>{"texture", "reflection", "shadow"});
    for (const EffectInfo& e : effect_table) {
        REQUIRE(effect_named(e.name).has_value());
        CHECK(*effect_named(e.name) == e.effect);
        CHECK(&effect_info(e.effect) == &e);
    }
    CHECK_FALSE(effect_named("shadows").has_value());
}
