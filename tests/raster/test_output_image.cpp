// The raster's output image without AOVs (render_raster's `aovs` false): the same colour bits as with them, the
// environment behind uncovered pixels included, and no AOV written.
#include "core/cubemap.h"
#include "core/effect_plan.h"
#include "core/scene_load.h"
#include "raster/raster.h"

#include <catch2/catch.hpp>

#include <array>
#include <cstring>
#include <string>

using namespace rt;

TEST_CASE("an image without AOVs has the colour bits of one with them", "[raster][aovs]") {
    // fig15_8: cube-map faces, which never write AOVs, around a mirror; with an environment (one colour per face)
    // behind the scene and in the faces; fig15_11: shadow maps.
    std::string name = GENERATE("fig15_8_moved_cube", "fig15_8_moved_cube+environment", "fig15_11_shadow_mapping");
    Scene scene = load_scene(std::string(RT_SOURCE_DIR) + "/scenes/" + name.substr(0, name.find('+')) + ".json",
                             {{"camera.width", "48"}, {"camera.height", "40"}});
    if (name.find('+') != std::string::npos) {
        std::array<Image, 6> faces;
        for (int f = 0; f < 6; ++f) faces[std::size_t(f)] = Image(4, 4, glm::vec4(0.1f * float(f), 0.5f, 1.0f, 1.0f));
        scene.environment.cube = cube_from_faces("faces", std::move(faces));
    }
    EffectPlan plan = plan_effects(scene);
    RenderResult with = render_raster(scene, plan);
    RenderResult without = render_raster(scene, plan, RenderResult{}, {}, false);
    INFO(name);
    CHECK(with.image.aovs.size() == 4);
    CHECK(without.image.aovs.empty());
    REQUIRE(without.image.rgba.size() == with.image.rgba.size());
    std::size_t bytes = with.image.rgba.size() * sizeof(glm::vec4);
    CHECK(std::memcmp(with.image.rgba.data(), without.image.rgba.data(), bytes) == 0);
    CHECK(without.counters == with.counters);
    // a repeated render reuses the AOV-less target and gives the same bits again
    RenderResult again = render_raster(scene, plan, std::move(without), {}, false);
    CHECK(std::memcmp(with.image.rgba.data(), again.image.rgba.data(), bytes) == 0);
}
