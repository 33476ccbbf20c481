// Depth test "less" with z_ndc interpolated in screen space: the nearer surface wins in any submission order.
#include "raster/pipeline.h"
#include "raster/raster.h"
#include "raster_scenes.h"

#include <catch2/catch.hpp>

using namespace rt;

namespace {

// Two overlapping parallel triangles, at z = z_first (object 1) and z = z_second (object 2); the first fills
// the image.
Scene two_layers(float z_first, float z_second, bool swap) {
    Scene s = test::flat_scene(32);
    auto tri = [&](float z) {
        return std::vector<glm::vec3>{{-3.0f, -3.0f, z}, {3.0f, -3.0f, z}, {0.0f, 3.0f, z}};
    };
    if (!swap) {
        test::add_mesh(s, tri(z_first), 1);
        test::add_mesh(s, tri(z_second), 2);
    } else {
        test::add_mesh(s, tri(z_second), 2);
        test::add_mesh(s, tri(z_first), 1);
    }
    return s;
}

} // namespace

TEST_CASE("the nearer triangle wins regardless of submission order", "[raster][depth]") {
    bool swap = GENERATE(false, true);
    Scene s = two_layers(0.2f, -0.5f, swap);  // object 1 is nearer (eye at z = 1)
    Image img = render_raster(s, plan_effects(s)).image;
    REQUIRE(test::count_covered(img) > 0);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
            if (img.at(x, y).a == 1.0f) REQUIRE(test::aov(img, "object_id", x, y) == 1.0f);
    // The depth AOV is the eye-space distance along the view axis: 1 - 0.2.
    CHECK(test::aov(img, "depth", 16, 16) == Approx(0.8f).epsilon(1e-6));
}

TEST_CASE("interpenetrating triangles: each pixel shows the nearer one", "[raster][depth]") {
    Scene s = test::flat_scene(32);
    // Object 1 tilts from z = -0.5 (left) to z = 0.5 (right); object 2 lies flat at z = 0.
    test::add_mesh(s, {{-2.0f, -2.0f, -0.5f}, {2.0f, -2.0f, 0.5f}, {2.0f, 2.0f, 0.5f},
                       {-2.0f, -2.0f, -0.5f}, {2.0f, 2.0f, 0.5f}, {-2.0f, 2.0f, -0.5f}}, 1);
    test::add_mesh(s, {{-2.0f, -2.0f, 0.0f}, {2.0f, -2.0f, 0.0f}, {2.0f, 2.0f, 0.0f},
                       {-2.0f, -2.0f, 0.0f}, {2.0f, 2.0f, 0.0f}, {-2.0f, 2.0f, 0.0f}}, 2);
    Image img = render_raster(s, plan_effects(s)).image;
    // Left of the centre object 2 is nearer, right of it object 1.
    CHECK(test::aov(img, "object_id", 4, 16) == 2.0f);
    CHECK(test::aov(img, "object_id", 28, 16) == 1.0f);
    CHECK(test::aov(img, "object_id", 4, 3) == 2.0f);
    CHECK(test::aov(img, "object_id", 28, 29) == 1.0f);
}

TEST_CASE("background pixels keep the background colour with alpha 0 and empty AOVs", "[raster][depth]") {
    Scene s = test::flat_scene(16);
    s.background = {0.25f, 0.5f, 0.75f};
    test::add_mesh(s, {{-1.0f, -1.0f, 0.0f}, {0.0f, -1.0f, 0.0f}, {-1.0f, 0.0f, 0.0f}}, 4);
    Image img = render_raster(s, plan_effects(s)).image;
    CHECK(img.at(15, 0) == glm::vec4(0.25f, 0.5f, 0.75f, 0.0f));
    CHECK(test::aov(img, "object_id", 15, 0) == -1.0f);
    CHECK(test::aov(img, "depth", 15, 0) == 0.0f);
    CHECK(test::aov(img, "object_id", 1, 14) == 4.0f);
    CHECK(img.at(1, 14).a == 1.0f);
}

TEST_CASE("the depth-only pass stores z_ndc of the nearest surface over the whole image", "[raster][depth]") {
    Scene s = two_layers(0.2f, -0.5f, true);
    raster::VisibilityPass pass = raster::render_visibility(s, raster::camera_view(s.camera), 8);
    // GL: z_ndc = (f + n) / (f - n) - 2 f n / ((f - n) d) at eye distance d = 1 - 0.2.
    double n = s.camera.near, f = s.camera.far, d = 0.8;
    double expected = (f + n) / (f - n) - 2.0 * f * n / ((f - n) * d);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            std::size_t i = pass.visibility.index(x, y);
            REQUIRE(pass.visibility.triangle[i] != raster::VisibilityBuffer::none);
            REQUIRE(pass.visibility.depth[i] == Approx(expected).epsilon(1e-6));
        }
    CHECK(pass.counts.assembly.submitted == 2);
}
