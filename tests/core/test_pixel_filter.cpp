// core/pixel_filter.h: the filters against their closed forms, and the samples' spread over the support.
#include "core/pixel_filter.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

using namespace rt;

TEST_CASE("The box filter is 1 inside its radius and 0 from it on", "[core][pixel_filter]") {
    CHECK(filter_weight_1d(PixelFilter::box, 0.5, 0.0) == 1.0);
    CHECK(filter_weight_1d(PixelFilter::box, 0.5, -0.4999) == 1.0);
    CHECK(filter_weight_1d(PixelFilter::box, 0.5, 0.5) == 0.0);
    CHECK(filter_weight_1d(PixelFilter::box, 0.5, std::nan("")) == 0.0);
    CHECK(filter_weight(PixelFilter::box, 0.5, {0.2, 0.6}) == 0.0);
}

TEST_CASE("The Gaussian is pbrt-v4's, sigma = r / 3, less its value at the radius", "[core][pixel_filter]") {
    double r = 1.5, sigma = 0.5;
    auto g = [&](double x) { return std::exp(-x * x / (2.0 * sigma * sigma)); };
    CHECK(filter_weight_1d(PixelFilter::gaussian, r, 0.0) == Approx(1.0 - std::exp(-4.5)).epsilon(1e-15));
    CHECK(filter_weight_1d(PixelFilter::gaussian, r, 0.7) == Approx(g(0.7) - g(1.5)).epsilon(1e-15));
    CHECK(filter_weight_1d(PixelFilter::gaussian, r, -0.7) == filter_weight_1d(PixelFilter::gaussian, r, 0.7));
    CHECK(filter_weight_1d(PixelFilter::gaussian, r, 1.5) == 0.0);
    CHECK(filter_weight(PixelFilter::gaussian, r, {0.7, 0.3}) ==
          Approx((g(0.7) - g(1.5)) * (g(0.3) - g(1.5))).epsilon(1e-14));
}

TEST_CASE("The Blackman-Harris window is 1 at the centre and a0 - a1 + a2 - a3 at the edges", "[core][pixel_filter]") {
    double r = 2.0;
    CHECK(filter_weight_1d(PixelFilter::blackman_harris, r, 0.0) == Approx(1.0).epsilon(1e-15));
    CHECK(filter_weight_1d(PixelFilter::blackman_harris, r, -r + 1e-12) ==
          Approx(0.35875 - 0.48829 + 0.14128 - 0.01168).margin(1e-12));
    // At t = 1/4 (x = -r/2): a0 - a1 cos(pi/2) + a2 cos(pi) - a3 cos(3 pi / 2) = a0 - a2.
    CHECK(filter_weight_1d(PixelFilter::blackman_harris, r, -1.0) == Approx(0.35875 - 0.14128).epsilon(1e-14));
    CHECK(filter_weight_1d(PixelFilter::blackman_harris, r, 2.0) == 0.0);
}

TEST_CASE("Default radii and the footprint scale", "[core][pixel_filter]") {
    CHECK(default_filter_radius(PixelFilter::box) == 0.5);
    CHECK(default_filter_radius(PixelFilter::gaussian) == 1.5);
    CHECK(default_filter_radius(PixelFilter::blackman_harris) == 2.0);
    TruthParams t;
    t.pixel_filter = PixelFilter::gaussian;
    CHECK(filter_radius(t) == 1.5);
    t.pixel_filter_radius = 0.75f;
    CHECK(filter_radius(t) == 0.75);
    CHECK(sample_footprint_scale(1) == 1.0);
    CHECK(sample_footprint_scale(16) == 0.25);
    CHECK(sample_footprint_scale(64) == 0.125);
    CHECK(sample_footprint_scale(256) == 0.125);
}

TEST_CASE("Sample offsets lie in the support, depend on seed and pixel, and are the same on every call",
          "[core][pixel_filter]") {
    for (int s = 0; s < 64; ++s) {
        glm::dvec2 o = sample_offset(7, 3, 5, s, 1.5);
        REQUIRE(o.x >= -1.5);
        REQUIRE(o.x < 1.5);
        REQUIRE(o.y >= -1.5);
        REQUIRE(o.y < 1.5);
        REQUIRE(o == sample_offset(7, 3, 5, s, 1.5));
    }
    CHECK(sample_offset(7, 3, 5, 0, 0.5) != sample_offset(8, 3, 5, 0, 0.5));
    CHECK(sample_offset(7, 3, 5, 0, 0.5) != sample_offset(7, 4, 5, 0, 0.5));
    CHECK(sample_offset(7, 3, 5, 0, 0.5) != sample_offset(7, 3, 6, 0, 0.5));
}

// The R2 sequence's points cover the pixel evenly: the share of n samples in any box [0, a) x [0, b) of the unit
// square differs from its area a b by at most the set's star discrepancy, of the order of log(n) / n for this
// sequence. The bound 2 log(n) / n + 1 / n holds here with room (measured: 0.21, 0.055, 0.020, 0.0039 at n = 16,
// 64, 256, 1024); independent uniform samples would miss it at the larger n, their worst box error over these 256
// boxes being several times 1 / (2 sqrt(n)).
TEST_CASE("A pixel's samples spread over it with low discrepancy", "[core][pixel_filter]") {
    for (int n : {16, 64, 256, 1024}) {
        std::vector<glm::dvec2> unit;
        for (int s = 0; s < n; ++s) unit.push_back(sample_offset(11, 2, 9, s, 0.5) + glm::dvec2(0.5));
        double worst = 0.0;
        for (int i = 1; i <= 16; ++i) {
            for (int j = 1; j <= 16; ++j) {
                double a = i / 16.0, b = j / 16.0;
                int inside = 0;
                for (glm::dvec2 p : unit) inside += p.x < a && p.y < b;
                worst = std::max(worst, std::abs(double(inside) / n - a * b));
            }
        }
        INFO("n = " << n << ", worst box error " << worst);
        CHECK(worst <= 2.0 * std::log(double(n)) / double(n) + 1.0 / double(n));
    }
}
