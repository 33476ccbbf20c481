// The raster's output image without AOVs (render_raster's `aovs` false): the same colour bits as with them, the
// environment behind uncovered pixels included, and no AOV written.
#include "core/cubemap.h"
#include "core/effect_plan.h"
#include "core/scene_load.h"
#include "raster/raster.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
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
    // a repeated render reuses the AOV-less target (its very memory) and gives the same bits again
    const glm::vec4* target = without.image.rgba.data();
    RenderResult again = render_raster(scene, plan, std::move(without), {}, false);
    CHECK(again.image.rgba.data() == target);
    CHECK(std::memcmp(with.image.rgba.data(), again.image.rgba.data(), bytes) == 0);
}

TEST_CASE("a render into a recycled target of another view has a fresh render's bits, AOVs included",
          "[raster][aovs]") {
    // The main pass does not clear a recycled target beforehand: each tile writes each of its pixels, shaded or
    // cleared. The recycled target holds another view's pixels (the camera moved), so that a pixel left unwritten
    // would keep that view's colour or AOVs.
    std::string name = GENERATE("fig15_8_moved_cube", "fig15_8_moved_cube+environment", "fig15_11_shadow_mapping");
    bool aovs = GENERATE(true, false);
    INFO(name << (aovs ? ", with AOVs" : ", without AOVs"));
    std::string file = std::string(RT_SOURCE_DIR) + "/scenes/" + name.substr(0, name.find('+')) + ".json";
    Scene scene = load_scene(file, {{"camera.width", "48"}, {"camera.height", "40"}});
    Scene moved = load_scene(file, {{"camera.width", "48"}, {"camera.height", "40"}, {"camera.eye", "[4, 0.5, 2]"}});
    if (name.find('+') != std::string::npos) {
        std::array<Image, 6> faces;
        for (int f = 0; f < 6; ++f) faces[std::size_t(f)] = Image(4, 4, glm::vec4(0.1f * float(f), 0.5f, 1.0f, 1.0f));
        scene.environment.cube = cube_from_faces("faces", std::move(faces));
        moved.environment.cube = scene.environment.cube;
    }
    EffectPlan plan = plan_effects(scene);
    RenderResult fresh = render_raster(scene, plan, RenderResult{}, {}, aovs);
    RenderResult other = render_raster(moved, plan_effects(moved), RenderResult{}, {}, aovs);
    REQUIRE(std::memcmp(fresh.image.rgba.data(), other.image.rgba.data(), fresh.image.rgba.size() * sizeof(glm::vec4)) != 0);
    // The side images (shadow maps, reflection maps) are written into the recycled ones' memory too: filled with
    // a colour no map has, so that a pixel left unwritten shows.
    std::map<std::string, const glm::vec4*> side_memory;
    for (auto& [side, image] : other.side_images) {
        std::fill(image.rgba.begin(), image.rgba.end(), glm::vec4(7.0f));
        side_memory[side] = image.rgba.data();
    }
    CHECK(side_memory.size() == fresh.side_images.size());
    RenderResult recycled = render_raster(scene, plan, std::move(other), {}, aovs);
    REQUIRE(recycled.image.rgba.size() == fresh.image.rgba.size());
    CHECK(std::memcmp(fresh.image.rgba.data(), recycled.image.rgba.data(), fresh.image.rgba.size() * sizeof(glm::vec4)) == 0);
    REQUIRE(recycled.image.aovs.size() == fresh.image.aovs.size());
    for (const auto& [aov, channels] : fresh.image.aovs) {
        INFO(aov);
        const auto& data = recycled.image.aovs.at(aov).data;
        REQUIRE(data.size() == channels.data.size());
        CHECK(std::memcmp(data.data(), channels.data.data(), data.size() * sizeof(float)) == 0);
    }
    REQUIRE(recycled.side_images.size() == fresh.side_images.size());
    for (const auto& [side, image] : fresh.side_images) {
        INFO(side);
        const Image& again = recycled.side_images.at(side);
        CHECK(again.rgba.data() == side_memory.at(side));
        REQUIRE(again.rgba.size() == image.rgba.size());
        CHECK(std::memcmp(again.rgba.data(), image.rgba.data(), image.rgba.size() * sizeof(glm::vec4)) == 0);
    }
}
