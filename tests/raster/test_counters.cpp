// Counters prove what the main pass did; hard cases (degenerate, behind the eye, huge, NaN) are handled.
#include "raster/raster.h"
#include "raster_scenes.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace rt;

TEST_CASE("counters: one main pass, triangles by fate, one shade per covered pixel", "[raster][counters]") {
    Scene s = test::flat_scene(64);
    test::add_mesh(s, {{-0.5f, -0.5f, 0.0f}, {0.5f, -0.5f, 0.0f}, {0.0f, 0.5f, 0.0f}}, 1);     // inside
    test::add_mesh(s, {{5.0f, 5.0f, 0.0f}, {6.0f, 5.0f, 0.0f}, {5.0f, 6.0f, 0.0f}}, 2);        // outside: culled
    test::add_mesh(s, {{-0.2f, -0.1f, 0.5f}, {0.2f, -0.1f, 0.5f}, {0.0f, 0.1f, 3.0f}}, 3);     // crosses near
    test::add_mesh(s, {{-0.5f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {0.5f, 0.0f, 0.0f}}, 4);       // degenerate
    RenderResult r = render_raster(s, plan_effects(s));
    CHECK(r.counters.at("passes.main") == 1);
    CHECK(r.counters.at("triangles.submitted") == 4);
    CHECK(r.counters.at("triangles.culled") == 1);
    CHECK(r.counters.at("triangles.clipped") == 1);
    CHECK(r.counters.at("triangles.degenerate") == 1);
    std::uint64_t covered = std::uint64_t(test::count_covered(r.image));
    CHECK(covered > 0);
    CHECK(r.counters.at("fragments.shaded") == covered);
    REQUIRE(r.passes.size() == 1);
    CHECK(r.passes[0].name == "main");
    CHECK(r.passes[0].ms >= 0.0);
    CHECK(r.total_ms >= r.passes[0].ms);
    int objects[5] = {};
    for (float id : r.image.aovs.at("object_id").data)
        if (id >= 0.0f) ++objects[int(id)];
    CHECK(objects[1] > 0);
    CHECK(objects[3] > 0);
    CHECK(objects[2] + objects[4] == 0);
}

TEST_CASE("hard cases: huge and non-finite coordinates never crash nor write NaN", "[raster][counters]") {
    Scene s = test::flat_scene(32);
    test::add_mesh(s, {{-1e30f, -1e30f, 0.0f}, {1e30f, -1e30f, 0.0f}, {0.0f, 1e30f, 0.0f}}, 1);
    test::add_mesh(s, {{0.0f, 0.0f, std::nanf("")}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}}, 2);
    test::add_mesh(s, {{0.0f, 0.0f, 1.0f}, {0.1f, 0.0f, 1.0f}, {0.0f, 0.1f, 1.0f}}, 3);  // through the eye
    test::add_mesh(s, {{-0.9f, -0.9f, 0.9999f}, {0.9f, -0.9f, 0.9999f}, {0.0f, 0.9f, -1e20f}}, 4);
    RenderResult r = render_raster(s, plan_effects(s));
    CHECK(r.counters.at("triangles.submitted") == 4);
    for (const glm::vec4& p : r.image.rgba) REQUIRE((std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b)));
    for (const auto& [name, aov] : r.image.aovs)
        for (float v : aov.data) REQUIRE(std::isfinite(v));
}

TEST_CASE("back faces of double-sided materials shade with the normal facing the viewer", "[raster][counters]") {
    Scene s = test::flat_scene(16);
    // Clockwise as seen from the eye: a back face; its normal +z still faces the eye, so flip it to -z first.
    test::add_mesh(s, {{-1.0f, -1.0f, 0.0f}, {-1.0f, 1.0f, 0.0f}, {1.0f, -1.0f, 0.0f}}, 1);
    s.meshes[0].normals.assign(3, glm::vec3(0.0f, 0.0f, -1.0f));
    Image img = render_raster(s, plan_effects(s)).image;
    REQUIRE(img.at(2, 13).a == 1.0f);
    CHECK(test::aov(img, "normal", 2, 13, 2) == Approx(1.0f));
    s.materials[0].double_sided = false;
    img = render_raster(s, plan_effects(s)).image;
    CHECK(test::aov(img, "normal", 2, 13, 2) == Approx(-1.0f));
}

TEST_CASE("an empty scene renders the background and counts nothing", "[raster][counters]") {
    Scene s = test::flat_scene(8);
    s.background = {0.1f, 0.2f, 0.3f};
    RenderResult r = render_raster(s, plan_effects(s));
    CHECK(r.counters.at("passes.main") == 1);
    CHECK(r.counters.at("triangles.submitted") == 0);
    CHECK(r.counters.at("fragments.shaded") == 0);
    CHECK(test::count_covered(r.image) == 0);
    CHECK(r.image.at(3, 3) == glm::vec4(0.1f, 0.2f, 0.3f, 0.0f));
}
