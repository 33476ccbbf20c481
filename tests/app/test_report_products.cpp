// What report.html shows of each technique's intermediate products (app/report_products.h): cube faces laid
// out as a cross, depth as grey, masks as overlays, the error histogram, the projector's frustum.
#include "app/comparison.h"
#include "app/report_products.h"
#include "app/scene_library.h"
#include "core/scene_load.h"

#include <catch2/catch.hpp>

using namespace rt;

namespace {

// Six 2x2 faces side by side, face k filled with value k + 1.
Image numbered_strip() {
    Image strip(12, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 12; ++x) strip.at(x, y) = glm::vec4(float(x / 2 + 1), 0.0f, 0.0f, 1.0f);
    return strip;
}

Scene shipped(const std::string& name) {
    for (const SceneEntry& e : list_scenes())
        if (e.name == name) return load_scene(e.path, {{"camera.width", "32"}, {"camera.height", "24"}});
    FAIL("no shipped scene " << name);
    return {};
}

} // namespace

TEST_CASE("cube faces go to a cross: +y above, -x +z +x -z across, -y below", "[app][report]") {
    Image cross = cube_cross(numbered_strip());
    REQUIRE(cross.width == 8);
    REQUIRE(cross.height == 6);
    auto face_at = [&](int col, int row) { return cross.at(2 * col + 1, 2 * row + 1).r; };
    CHECK(face_at(2, 1) == 1.0f);  // +x
    CHECK(face_at(0, 1) == 2.0f);  // -x
    CHECK(face_at(1, 0) == 3.0f);  // +y
    CHECK(face_at(1, 2) == 4.0f);  // -y
    CHECK(face_at(1, 1) == 5.0f);  // +z
    CHECK(face_at(3, 1) == 6.0f);  // -z
    CHECK(cross.at(0, 0) == glm::vec4(1.0f));  // empty cells are white
    Image single(3, 3, glm::vec4(0.5f));
    CHECK(cube_cross(single).width == 3);  // one face (spot or directional light): as it is
}

TEST_CASE("depth as grey: nearest light grey, farthest black, unseen blue, range returned", "[app][report]") {
    Image depth(3, 1);
    depth.at(0, 0) = {2.0f, 2.0f, 2.0f, 1.0f};
    depth.at(1, 0) = {6.0f, 6.0f, 6.0f, 1.0f};
    depth.at(2, 0) = {0.0f, 0.0f, 0.0f, 0.0f};  // the light saw nothing
    float near = 0.0f, far = 0.0f;
    Image grey = depth_grey(depth, near, far);
    CHECK(near == 2.0f);
    CHECK(far == 6.0f);
    CHECK(grey.at(0, 0).r == Approx(0.85f));
    CHECK(grey.at(1, 0).r == 0.0f);
    CHECK(grey.at(2, 0).b > grey.at(2, 0).r);
}

TEST_CASE("the error histogram counts every pixel once, overall and per mask", "[app][report]") {
    Scene s = shipped("fig15_11_shadow_mapping");
    Comparison c = run_comparison(s);
    nlohmann::json h = error_histogram_json(c);
    REQUIRE(h["edges"].size() == 7);
    CHECK(h["edges"][6].is_null());  // infinity
    auto sum = [](const nlohmann::json& counts) {
        std::uint64_t n = 0;
        for (const auto& k : counts) n += k.get<std::uint64_t>();
        return n;
    };
    CHECK(sum(h["all"]) == 32u * 24u);
    for (const auto& [name, m] : c.mask_metrics) {
        INFO("mask " << name);
        CHECK(sum(h["masks"][name]) == m.pixels);
    }
    CHECK(h["masks"].contains("shadow_boundary"));
    // overlays: the mask's pixels coloured, the rest black
    Image o = mask_overlay(c.truth.image, "shadow");
    const std::vector<float>& mask = c.truth.image.aovs.at("shadow").data;
    for (std::size_t i = 0; i < mask.size(); ++i) CHECK((o.rgba[i].g > 0.5f) == (mask[i] > 0.5f));
}

TEST_CASE("the projector's frustum is drawn from its position in the camera's pixels", "[app][report]") {
    Scene s = shipped("fig15_4_projector");
    std::string svg = projector_frusta_svg(s, "display:none");
    CHECK(svg.find("viewBox=\"0 0 32 24\"") != std::string::npos);
    CHECK(svg.find("<line") != std::string::npos);
    CHECK(projector_frusta_svg(shipped("fig15_11_shadow_mapping"), "").empty());
    Image slide = projector_slide(s, s.projectors[0]);
    CHECK(slide.width == 256);  // the scene's checkerboard slide
}

TEST_CASE("the reflection probe is the mirror's bounds centre, or reflection.probe when set", "[app][report]") {
    Scene s = shipped("fig15_8_moved_cube");  // the sphere, object 1: radius 1 at (0, 1, 0)
    glm::vec3 c = reflection_probe(s, 1);
    CHECK(c.x == Approx(0.0f).margin(1e-5));
    CHECK(c.y == Approx(1.0f).margin(1e-5));
    CHECK(c.z == Approx(0.0f).margin(1e-5));
    s.reflection.has_probe = true;
    s.reflection.probe = {0.5f, 2.0f, -1.0f};
    CHECK(reflection_probe(s, 1) == glm::vec3(0.5f, 2.0f, -1.0f));
}

TEST_CASE("a height field's reflection probe is the centre of the raster's coarse rectangle", "[app][report]") {
    Scene s = shipped("fig15_2_normal_mapping");  // height field "bumps": 4 x 4, untransformed, built by each renderer
    REQUIRE(s.height_fields.size() == 1);
    HeightField& bumps = s.height_fields[0];
    bumps.object_to_world[3] = glm::vec4(1.0f, 2.0f, -3.0f, 1.0f);  // moved to (1, 2, -3)
    // The coarse rectangle spans x, z in [-2, 2] at y = 0 in object space (core/height_field.h): its centre is the
    // object's origin. The loaded scene has no mesh of this object, so the bounds must be the raster's geometry's.
    glm::vec3 c = reflection_probe(s, bumps.object_id);
    CHECK(c.x == Approx(1.0f).margin(1e-6));
    CHECK(c.y == Approx(2.0f).margin(1e-6));
    CHECK(c.z == Approx(-3.0f).margin(1e-6));
}
