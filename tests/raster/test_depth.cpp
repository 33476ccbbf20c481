// Depth test "less" with z_ndc interpolated in screen space: the nearer surface wins in any submission order.
#include "raster/pipeline.h"
#include "raster/raster.h"
#include "raster_scenes.h"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <vector>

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

TEST_CASE("rasterize_tile keeps, per pixel, the first nearest of the covered triangles the quad traversal finds",
          "[raster][depth]") {
    // Random triangles in front of and across the near plane, large and sliver-thin, many overlapping with
    // equal depths (the first submitted must stay), against a reference built from for_each_covered_pixel and
    // depth_at, the definitions of coverage and depth, bit for bit.
    Scene s = test::flat_scene(61);  // odd: tiles and quads cut by the image's edge
    std::uint32_t seed = 12345;
    auto next = [&] { seed = seed * 1664525u + 1013904223u; return float(seed >> 8) / float(1u << 24); };
    std::vector<glm::vec3> positions;
    for (int i = 0; i < 300; ++i) {
        float z = (i % 3 == 0) ? 0.25f : -2.0f + 2.9f * next();
        glm::vec3 a(-1.5f + 3.0f * next(), -1.5f + 3.0f * next(), z);
        float size = (i % 5 == 0) ? 2.0f : 0.3f;
        glm::vec3 b = a + size * glm::vec3(next() - 0.5f, next() - 0.5f, (i % 3 == 0) ? 0.0f : next() - 0.5f);
        glm::vec3 c = (i % 7 == 0) ? a + 0.999f * (b - a) + glm::vec3(0.0f, 0.01f * next(), 0.0f)
                                   : a + size * glm::vec3(next() - 0.5f, next() - 0.5f, 0.0f);
        positions.insert(positions.end(), {a, b, c});
    }
    test::add_mesh(s, positions, 1);
    raster::Geometry g = raster::assemble(s, raster::camera_view(s.camera));
    std::vector<raster::TriangleId> ids;
    raster::for_each_triangle(g, [&](raster::TriangleId id, const raster::RasterTri&) { ids.push_back(id); });
    REQUIRE(ids.size() > 150);
    for (raster::PixelRect rect : {raster::PixelRect{0, 0, 60, 60}, raster::PixelRect{13, 7, 44, 38},
                                   raster::PixelRect{32, 32, 60, 60}})
        for (bool triangles : {true, false}) {
            raster::VisibilityBuffer vis(rect, triangles), ref(rect, true);
            std::uint64_t fragments = raster::rasterize_tile(g, ids, rect, vis);
            std::uint64_t expected = 0;
            for (raster::TriangleId id : ids) {
                raster::RasterTri t = g.triangle(id);
                raster::PixelRect r = raster::intersect(t.bounds, rect);
                if (r.empty()) continue;
                raster::for_each_covered_pixel(t, r, [&](int x, int y, const std::int64_t (&e)[3]) {
                    ++expected;
                    float z = raster::depth_at(t, e);
                    std::size_t i = ref.index(x, y);
                    if (z < ref.depth[i]) ref.depth[i] = z, ref.triangle[i] = id;
                });
            }
            CHECK(fragments == expected);
            CHECK(expected > 500);
            std::size_t differ = 0, covered = 0;
            for (std::size_t i = 0; i < ref.depth.size(); ++i) {
                if (std::memcmp(&ref.depth[i], &vis.depth[i], sizeof(float)) != 0) ++differ;
                if (triangles && ref.triangle[i] != vis.triangle[i]) ++differ;
                covered += ref.triangle[i] != raster::VisibilityBuffer::none;
            }
            CHECK(differ == 0);
            CHECK(covered > 0);
        }
}
