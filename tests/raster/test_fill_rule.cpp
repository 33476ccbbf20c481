// The top-left fill rule with exact fixed-point edge functions: pixel centres on shared edges belong to exactly
// one triangle, so meshes cover every pixel once.
#include "raster/assembly.h"
#include "raster/rasterize.h"
#include "raster/raster.h"
#include "raster_scenes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace rt;
using namespace rt::raster;

namespace {

// How many triangles cover each pixel centre (a test-only additive counter, before any depth test).
std::vector<int> coverage(const Scene& s) {
    Geometry g = assemble(s, camera_view(s.camera));
    std::vector<int> count(std::size_t(s.camera.width * s.camera.height), 0);
    PixelRect all{0, 0, s.camera.width - 1, s.camera.height - 1};
    for_each_triangle(g, [&](TriangleId, const RasterTri& t) {
        for_each_covered_pixel(t, all, [&](int x, int y, const std::int64_t (&)[3]) { ++count[std::size_t(y * s.camera.width + x)]; });
    });
    return count;
}

// Triangles of flat_scene given in window coordinates.
void add_window_triangles(Scene& s, const std::vector<glm::dvec2>& w) {
    std::vector<glm::vec3> p;
    for (glm::dvec2 q : w) p.push_back(test::at_window(s, q.x, q.y));
    test::add_mesh(s, p, 0);
}

// A fan of n triangles around window point c, outer vertices on a circle of radius r (alternate windings).
void add_fan(Scene& s, glm::dvec2 c, double r, int n) {
    std::vector<glm::dvec2> w;
    for (int i = 0; i < n; ++i) {
        double a0 = 2.0 * M_PI * i / n, a1 = 2.0 * M_PI * (i + 1) / n;
        glm::dvec2 p0 = c + r * glm::dvec2(std::cos(a0), std::sin(a0));
        glm::dvec2 p1 = c + r * glm::dvec2(std::cos(a1), std::sin(a1));
        if (i % 2) w.insert(w.end(), {c, p0, p1});
        else w.insert(w.end(), {c, p1, p0});
    }
    add_window_triangles(s, w);
}

} // namespace

TEST_CASE("a full-screen quad split along a diagonal through pixel centres covers every pixel once", "[raster][fill]") {
    Scene s = test::flat_scene(64);
    // The diagonal (0,0)-(64,64) passes through every centre (i + 0.5, i + 0.5).
    add_window_triangles(s, {{0, 0}, {64, 64}, {64, 0}, {0, 0}, {0, 64}, {64, 64}});
    for (int c : coverage(s)) REQUIRE(c == 1);
    RenderResult r = render_raster(s, plan_effects(s));
    CHECK(r.counters.at("fragments.rasterized") == 64u * 64u);
    CHECK(r.counters.at("fragments.shaded") == 64u * 64u);
    CHECK(test::count_covered(r.image) == 64 * 64);
}

TEST_CASE("two triangles sharing an edge cover their union once", "[raster][fill]") {
    Scene s = test::flat_scene(64);
    glm::dvec2 a{3.25, 5.5}, b{60.5, 10.5}, c{40.5, 58.75}, d{6.5, 50.5};
    // Shared edge a-c, with the two triangles wound opposite ways on screen (one front, one back facing).
    add_window_triangles(s, {a, b, c, a, d, c});
    std::vector<int> cov = coverage(s);
    int covered = 0;
    for (int c_ : cov) {
        REQUIRE(c_ <= 1);
        covered += c_;
    }
    // Every centre strictly inside the convex quad a b c d is covered.
    auto inside = [&](glm::dvec2 p) {
        glm::dvec2 q[4] = {a, b, c, d};
        for (int i = 0; i < 4; ++i) {
            glm::dvec2 e = q[(i + 1) % 4] - q[i], v = p - q[i];
            if (e.x * v.y - e.y * v.x <= 1e-9) return false;
        }
        return true;
    };
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            if (inside({x + 0.5, y + 0.5})) REQUIRE(cov[std::size_t(y * 64 + x)] == 1);
    CHECK(covered > 1000);
}

TEST_CASE("a fan of triangles around a pixel centre covers every pixel once", "[raster][fill]") {
    int n = GENERATE(4, 8, 12);
    Scene s = test::flat_scene(64);
    glm::dvec2 c{32.5, 32.5};  // the shared vertex sits on a pixel centre, on every edge of the fan
    add_fan(s, c, 30.0, n);
    std::vector<int> cov = coverage(s);
    for (int v : cov) REQUIRE(v <= 1);
    CHECK(cov[32 * 64 + 32] == 1);
    // Pixels well inside the fan's polygon are covered exactly once.
    double inner = 30.0 * std::cos(M_PI / n) - 1.0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            if (glm::length(glm::dvec2(x + 0.5, y + 0.5) - c) < inner) REQUIRE(cov[std::size_t(y * 64 + x)] == 1);
}

TEST_CASE("top-left rule: a centre on a top or left edge is in, on a bottom or right edge out", "[raster][fill]") {
    WindowVertex a{0, 0}, b{256, 0}, c{0, 256};  // clockwise on screen (y down): area > 0
    CHECK(is_top_left(a, b));   // top: horizontal, interior below
    CHECK(is_top_left(c, a));   // left: going up
    CHECK_FALSE(is_top_left(b, c));
    WindowVertex d{256, 256}, e{-256, 256};
    CHECK_FALSE(is_top_left(d, e));  // bottom: horizontal, interior above
}
