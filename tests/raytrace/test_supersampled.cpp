// The supersampled reference (raytrace/supersampled.h): edge pixels against the exact area-weighted coverage of
// a half-plane, a window filter against its closed-form integral, convergence with the sample count, counters,
// and the same bits for 1 and 2 threads.
#include "core/effect_plan.h"
#include "core/pixel_filter.h"
#include "core/texture.h"
#include "raytrace/raytrace.h"
#include "raytrace/supersampled.h"
#include "truth_scenes.h"

#include <catch2/catch.hpp>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

using namespace rt;

namespace {

// A line in pixel coordinates (x to the right, y down, the image's corner at 0): the covered side is where
// n.x x + n.y y < c.
struct PixelHalfPlane {
    glm::dvec2 n;
    double c;
};

// The world point on the plane z = -d seen at pixel coordinates p by test::camera_scene's camera (eye at the
// origin looking down -z): the inverse of the perspective projection onto that plane.
glm::vec3 world_at(const Scene& s, glm::dvec2 p, double d) {
    double t = std::tan(double(s.camera.fov_y_deg) * std::numbers::pi / 360.0);
    double aspect = double(s.camera.width) / double(s.camera.height);
    double x = (2.0 * p.x / s.camera.width - 1.0) * d * t * aspect;
    double y = (1.0 - 2.0 * p.y / s.camera.height) * d * t;
    return glm::vec3(float(x), float(y), float(-d));
}

// The camera scene with one unlit white triangle at z = -d covering the half-plane's side of the image (and
// far beyond it): colour = ambient where covered, the background elsewhere.
Scene half_plane_scene(int width, int height, PixelHalfPlane h, double d) {
    Scene s = test::camera_scene(width, height, 60.0f);
    s.background = {0.0f, 0.0f, 0.0f};
    s.ambient = glm::vec3(1.0f);
    glm::dvec2 along(-h.n.y, h.n.x), on_line = h.n * (h.c / glm::dot(h.n, h.n));
    double far = 100.0 * double(width + height);
    Mesh m;
    m.name = "half_plane";
    m.positions = {world_at(s, on_line - far * along, d), world_at(s, on_line + far * along, d),
                   world_at(s, on_line - far * h.n, d)};
    if (glm::cross(m.positions[1] - m.positions[0], m.positions[2] - m.positions[0]).z < 0.0f)
        std::swap(m.positions[1], m.positions[2]);
    m.normals.assign(3, glm::vec3(0.0f, 0.0f, 1.0f));
    m.indices = {0, 1, 2};
    m.object_id = 0;
    s.meshes.push_back(m);
    return s;
}

// The area of the unit pixel [x, x + 1] x [y, y + 1] on the covered side: the pixel's square clipped by the
// half-plane (Sutherland-Hodgman), its area by the shoelace formula.
double covered_area(PixelHalfPlane h, int x, int y) {
    std::vector<glm::dvec2> square = {{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}}, clipped;
    auto side = [&](glm::dvec2 p) { return h.c - glm::dot(h.n, p); };  // > 0 inside
    for (std::size_t i = 0; i < square.size(); ++i) {
        glm::dvec2 a = square[i], b = square[(i + 1) % square.size()];
        double sa = side(a), sb = side(b);
        if (sa > 0.0) clipped.push_back(a);
        if ((sa > 0.0) != (sb > 0.0)) clipped.push_back(a + (b - a) * (sa / (sa - sb)));
    }
    double area = 0.0;
    for (std::size_t i = 0; i < clipped.size(); ++i) {
        glm::dvec2 a = clipped[i], b = clipped[(i + 1) % clipped.size()];
        area += a.x * b.y - b.x * a.y;
    }
    return std::abs(area) / 2.0;
}

RenderResult supersampled(Scene s, int spp, PixelFilter filter = PixelFilter::box) {
    s.truth.samples_per_pixel = spp;
    s.truth.pixel_filter = filter;
    return render_supersampled(s, plan_effects(s));
}

// A textured sphere over a plane lit by a shadow-casting point light: edges, texture and a shadow to anti-alias.
Scene busy_scene(int width, int height) {
    Scene s = test::sphere_on_plane(width, height, 48);
    s.lights[0].cast_shadows = true;
    return s;
}

double rmse(const Image& a, const Image& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.pixel_count(); ++i)
        for (int k = 0; k < 3; ++k) sum += std::pow(double(a.rgba[i][k]) - double(b.rgba[i][k]), 2.0);
    return std::sqrt(sum / double(3 * a.pixel_count()));
}

} // namespace

TEST_CASE("Box-filtered edge pixels hold the half-plane's exact covered area", "[raytrace][supersampled]") {
    const int spp = 256;
    PixelHalfPlane h = GENERATE(PixelHalfPlane{{1.0, 0.0}, 7.3}, PixelHalfPlane{{0.6, 0.8}, 9.1},
                                PixelHalfPlane{{-0.28, 0.96}, 2.05});
    Scene s = half_plane_scene(16, 12, h, 5.0);
    RenderResult r = supersampled(s, spp);
    double worst = 0.0, worst_centre = 0.0, sum = 0.0;
    int edge_pixels = 0;
    for (int y = 0; y < 12; ++y) {
        for (int x = 0; x < 16; ++x) {
            double exact = covered_area(h, x, y);
            glm::vec4 c = r.image.at(x, y);
            REQUIRE(c.r == c.g);
            REQUIRE(c.g == c.b);
            REQUIRE(c.a == Approx(c.r).margin(1e-6));  // colour 1 on a black background: coverage itself
            double error = std::abs(double(c.r) - exact);
            if (exact == 0.0 || exact == 1.0) {
                REQUIRE(error == 0.0);  // no sample crosses into a pixel the edge does not cross
                continue;
            }
            ++edge_pixels;
            worst = std::max(worst, error);
            sum += error;
            double centre = glm::dot(h.n, glm::dvec2(x + 0.5, y + 0.5)) < h.c ? 1.0 : 0.0;
            worst_centre = std::max(worst_centre, std::abs(centre - exact));
        }
    }
    INFO("edge pixels " << edge_pixels << ", worst error " << worst << ", mean " << sum / edge_pixels
                        << ", one sample at the centre: worst " << worst_centre);
    REQUIRE(edge_pixels >= 12);
    CHECK(worst <= 0.02);
    CHECK(sum / edge_pixels <= 0.006);
    CHECK(worst_centre >= 0.2);  // the pixel-centre truth misses by far more: aliasing
}

// A vertical edge at pixel x = e under a separable window of radius r: pixel x's value is the share of the
// 1-D window left of the edge, F(e - (x + 1/2)) / F(r), F the window's integral from -r. For Blackman-Harris,
// with t = (u + r) / (2 r): F(u) = 2 r (a0 t - a1 sin(2 pi t) / (2 pi) + a2 sin(4 pi t) / (4 pi)
// - a3 sin(6 pi t) / (6 pi)).
TEST_CASE("A Blackman-Harris filter weights a vertical edge by its window's integral", "[raytrace][supersampled]") {
    const double e = 8.3, r = 2.0;
    Scene s = half_plane_scene(16, 8, {{1.0, 0.0}, e}, 5.0);
    RenderResult rr = supersampled(s, 1024, PixelFilter::blackman_harris);
    auto integral = [&](double u) {
        double t = std::clamp((u + r) / (2.0 * r), 0.0, 1.0), pi = std::numbers::pi;
        return 2.0 * r * (0.35875 * t - 0.48829 * std::sin(2 * pi * t) / (2 * pi) + 0.14128 * std::sin(4 * pi * t) / (4 * pi) -
                          0.01168 * std::sin(6 * pi * t) / (6 * pi));
    };
    for (int x = 4; x < 13; ++x) {
        double exact = integral(e - (x + 0.5)) / integral(r);
        INFO("x = " << x);
        CHECK(rr.image.at(x, 4).r == Approx(exact).margin(0.01));
    }
}

TEST_CASE("The reference converges: RMSE from a 2048-sample image falls like 1/sqrt(spp) or faster",
          "[raytrace][supersampled]") {
    Scene s = busy_scene(32, 24);
    RenderResult limit = supersampled(s, 2048);
    double e16 = rmse(supersampled(s, 16).image, limit.image);
    double e64 = rmse(supersampled(s, 64).image, limit.image);
    double e256 = rmse(supersampled(s, 256).image, limit.image);
    INFO("RMSE against 2048 spp: 16 spp " << e16 << ", 64 spp " << e64 << ", 256 spp " << e256);
    REQUIRE(e64 > 0.0);
    CHECK(e64 <= 0.5 * e16 * 1.05);
    CHECK(e256 <= 0.5 * e64 * 1.05);  // 1/sqrt(spp): a factor 2 per 4x the samples
}

TEST_CASE("The reference counts its rays and times its passes", "[raytrace][supersampled]") {
    Scene s = busy_scene(20, 16);
    RenderResult r = supersampled(s, 9);
    CHECK(r.counters.at("samples_per_pixel") == 9u);
    CHECK(r.counters.at("rays.primary") == 20u * 16u * 9u);
    CHECK(r.counters.at("rays.hit") > 0u);
    CHECK(r.counters.at("rays.hit") < 20u * 16u * 9u);
    CHECK(r.counters.at("rays.shadow") > 0u);  // one light: a shadow ray per hit that faces it
    CHECK(r.counters.at("rays.shadow") <= r.counters.at("rays.hit"));
    CHECK(r.counters.count("rays.reflection") == 0);
    CHECK(r.counters.count("rays.projector") == 0);
    REQUIRE(r.passes.size() == 3);
    CHECK(r.passes[0].name == "bvh_build");
    CHECK(r.passes[1].name == "sample_passes");
    CHECK(r.passes[2].name == "filter");
    CHECK(r.image.aovs.empty());
}

TEST_CASE("The reference is the same bits with 1 and 2 threads at 16 samples per pixel",
          "[raytrace][supersampled][determinism]") {
    Scene s = busy_scene(48, 40);
    auto with_threads = [&](int threads) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        return supersampled(s, 16, PixelFilter::gaussian);
    };
    RenderResult one = with_threads(1), two = with_threads(2);
    REQUIRE(one.image.rgba.size() == two.image.rgba.size());
    CHECK(std::memcmp(one.image.rgba.data(), two.image.rgba.data(), one.image.rgba.size() * sizeof(glm::vec4)) == 0);
    CHECK(one.counters == two.counters);
    Scene other_seed = s;
    other_seed.truth.seed = 1;
    CHECK(rmse(supersampled(other_seed, 16, PixelFilter::gaussian).image, one.image) > 0.0);
}
