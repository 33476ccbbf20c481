// compute_metrics() against OpenImageIO idiff's analytic case (../shared/data/oracles/EXPECTED.md,
// "Basic statistics") and against closed-form values.
#include "compare/metrics.h"

#include <glm/glm.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace {

// idiff's img1: 64x64, every channel 0.1 (alpha 1 here; alpha is not counted).
rt::Image idiff_img1() { return rt::Image(64, 64, glm::vec4(0.1f, 0.1f, 0.1f, 1.0f)); }

// idiff's img2: img1 with the box x 5..15, y 17..27 inclusive (121 px) set to (0.1, 0.6, 0.1).
rt::Image idiff_img2() {
    rt::Image img = idiff_img1();
    for (int y = 17; y <= 27; ++y)
        for (int x = 5; x <= 15; ++x) img.at(x, y) = glm::vec4(0.1f, 0.6f, 0.1f, 1.0f);
    return img;
}

} // namespace

TEST_CASE("metrics agree with idiff's analytic basic statistics", "[compare][metrics]") {
    // 1e-3 is our tight threshold; 0.004 is idiff's test-suite failthresh. Both give 121 px.
    const float threshold = GENERATE(1e-3f, 0.004f);
    const rt::Metrics m = rt::compute_metrics(idiff_img1(), idiff_img2(), threshold);
    CHECK(m.mae == Approx(0.0049235).margin(5e-8));
    CHECK(m.rmse == Approx(0.049616).margin(5e-7));
    CHECK(m.psnr == Approx(26.0876).margin(5e-5));
    CHECK(m.max == Approx(0.5).margin(5e-7));
    CHECK(m.max_x == 5);
    CHECK(m.max_y == 17);
    CHECK(rt::channel_name(m.max_channel) == std::string("G"));
    CHECK(m.pixels_over == 121);
    CHECK(m.percent_over == Approx(2.95).margin(5e-3));
    CHECK(m.pixels == 64 * 64);
    CHECK(m.nonfinite == 0);
}

TEST_CASE("identical images: zero error, infinite PSNR written as null", "[compare][metrics]") {
    const rt::Image img = idiff_img2();
    const rt::Metrics m = rt::compute_metrics(img, img, 1e-3f);
    CHECK(m.mae == 0.0);
    CHECK(m.rmse == 0.0);
    CHECK(m.max == 0.0);
    CHECK(std::isinf(m.psnr));
    CHECK(m.psnr > 0);
    CHECK(m.pixels_over == 0);
    CHECK(m.percent_over == 0.0);
    const nlohmann::json j = rt::to_json(m);
    CHECK(j["psnr"].is_null());
    CHECK(j.dump().find("inf") == std::string::npos);
}

TEST_CASE("a mask restricts the metrics to its pixels", "[compare][metrics]") {
    // 4x1: reference 0; test errors per pixel (R,G,B): (0.1,0,0) (0.2,0.2,0.2) (0.5,0,0) (0.8,0.8,0.8).
    rt::Image ref(4, 1, glm::vec4(0, 0, 0, 1));
    rt::Image test(4, 1);
    test.at(0, 0) = {0.1f, 0, 0, 1};
    test.at(1, 0) = {0.2f, 0.2f, 0.2f, 1};
    test.at(2, 0) = {0.5f, 0, 0, 1};
    test.at(3, 0) = {0.8f, 0.8f, 0.8f, 1};
    const std::vector<float> mask = {1.0f, 1.0f, 0.0f, 0.4f};  // counts pixels 0 and 1 only
    const rt::Metrics m = rt::compute_metrics(ref, test, 0.15f, mask.data());
    CHECK(m.pixels == 2);
    CHECK(m.mae == Approx((0.1 + 3 * 0.2) / 6).margin(1e-7));
    CHECK(m.rmse == Approx(std::sqrt((0.01 + 3 * 0.04) / 6)).margin(1e-7));
    CHECK(m.max == Approx(0.2).margin(1e-7));
    CHECK(m.max_x == 1);
    CHECK(m.max_channel == 0);
    CHECK(m.pixels_over == 1);
    CHECK(m.percent_over == Approx(50.0));
}

TEST_CASE("a NaN pixel is counted in nonfinite and does not poison the means", "[compare][metrics]") {
    rt::Image ref = idiff_img1();
    rt::Image test = idiff_img2();
    test.at(40, 40).b = std::numeric_limits<float>::quiet_NaN();
    ref.at(41, 40).r = std::numeric_limits<float>::infinity();
    const rt::Metrics m = rt::compute_metrics(ref, test, 1e-3f);
    CHECK(m.nonfinite == 2);
    CHECK(m.pixels == 64 * 64);
    CHECK(std::isfinite(m.mae));
    CHECK(m.mae == Approx(121 * 0.5 / (3.0 * (64 * 64 - 2))).margin(1e-9));
    CHECK(m.max == Approx(0.5).margin(5e-7));
    CHECK(m.pixels_over == 121);
    CHECK(rt::to_json(m)["nonfinite"] == 2);
}

TEST_CASE("different sizes throw SizeMismatch naming both sizes", "[compare][metrics]") {
    const rt::Image a(64, 64), b(32, 64);
    CHECK_THROWS_AS(rt::compute_metrics(a, b, 1e-3f), rt::SizeMismatch);
    CHECK_THROWS_WITH(rt::compute_metrics(a, b, 1e-3f), Catch::Contains("64x64") && Catch::Contains("32x64"));
}

TEST_CASE("JSON has exactly the documented keys", "[compare][metrics]") {
    const nlohmann::json j = rt::to_json(rt::compute_metrics(idiff_img1(), idiff_img2(), 0.004f));
    std::vector<std::string> keys;
    for (const auto& item : j.items()) keys.push_back(item.key());
    std::sort(keys.begin(), keys.end());
    CHECK(keys == std::vector<std::string>{"mae", "max", "max_at", "nonfinite", "percent_over", "pixels",
                                           "pixels_over", "psnr", "psnr_peak", "psnr_peak1", "rmse", "threshold"});
    CHECK(j["max_at"] == nlohmann::json{{"x", 5}, {"y", 17}, {"channel", "G"}});
    CHECK(j["threshold"] == 0.004);  // the decimal the user gave, not 0.004000000189989805
    CHECK(j["pixels_over"] == 121);
}

TEST_CASE("an empty mask gives zero pixels and no position", "[compare][metrics]") {
    const std::vector<float> mask(64 * 64, 0.0f);
    const rt::Metrics m = rt::compute_metrics(idiff_img1(), idiff_img2(), 1e-3f, mask.data());
    CHECK(m.pixels == 0);
    CHECK(m.mae == 0.0);
    CHECK(m.percent_over == 0.0);
    CHECK(rt::to_json(m)["max_at"]["x"].is_null());
}

// PSNR as idiff defines it: 20 log10(peak / rmse), peak = max(1, largest |value| of either image). The values are
// what the installed idiff (OpenImageIO 2.4.7, Debian 12's openimageio-tools) printed as "Peak SNR" for 8x8
// float EXRs of these constants (oiiotool --pattern constant:color=...); tests/app/test_false_pass.cpp checks the
// live idiff too when it is installed.
TEST_CASE("PSNR on HDR values is idiff's, psnr_peak1 keeps peak 1.0", "[compare][metrics][oracle]") {
    struct Case {
        glm::vec3 a, b;
        double idiff_psnr, peak;
    };
    const Case c = GENERATE(Case{{3.0f, 3.0f, 3.0f}, {3.1f, 3.1f, 3.1f}, 29.8272, 3.1},   // the example
                            Case{{3.0f, 2.0f, 0.5f}, {3.1f, 3.1f, 3.1f}, 5.57842, 3.1},
                            Case{{-5.0f, -5.0f, -5.0f}, {-4.0f, -4.0f, -4.0f}, 13.9794, 5.0},  // |value|
                            Case{{0.2f, 0.2f, 0.2f}, {0.3f, 0.3f, 0.3f}, 20.0, 1.0});          // peak at least 1
    const rt::Image a(8, 8, glm::vec4(c.a, 1.0f)), b(8, 8, glm::vec4(c.b, 1.0f));
    const rt::Metrics m = rt::compute_metrics(a, b, 1e-6f);
    CHECK(m.peak == Approx(c.peak).epsilon(1e-6));
    CHECK(m.psnr == Approx(c.idiff_psnr).epsilon(1e-5));
    CHECK(m.psnr_peak1 == Approx(20.0 * std::log10(1.0 / m.rmse)));
    CHECK(rt::to_json(m)["psnr"].get<double>() == Approx(c.idiff_psnr).epsilon(1e-5));
}

TEST_CASE("idiff's analytic case keeps PSNR 26.0876 (peak 1)", "[compare][metrics][oracle]") {
    const rt::Metrics m = rt::compute_metrics(idiff_img1(), idiff_img2(), 0.004f);
    CHECK(m.psnr == Approx(26.0876).epsilon(1e-5));
    CHECK(m.psnr_peak1 == m.psnr);
}
