// SSIM against scikit-image on its camera pair (../shared/data/oracles/EXPECTED.md) and closed forms.
#include "compare/ssim.h"
#include "core/image_io.h"
#include "tests/shared_data.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

TEST_CASE("SSIM of an image with itself is 1", "[compare][ssim]") {
    rt::Image a(20, 20, glm::vec4(0.2f, 0.4f, 0.6f, 1.0f));
    for (int x = 0; x < 20; ++x) a.at(x, x) = glm::vec4(0.9f);
    const std::vector<float> m = rt::ssim_map(a, a);
    CHECK(rt::ssim_mean(m, 20, 20) == Approx(1.0));
}

TEST_CASE("SSIM of two flat images is the luminance term", "[compare][ssim]") {
    // Constant images: variances 0, so SSIM = (2 ux uy + C1) / (ux^2 + uy^2 + C1), C1 = 0.01^2.
    rt::Image a(16, 16, glm::vec4(0.2f, 0.2f, 0.2f, 1.0f)), b(16, 16, glm::vec4(0.4f, 0.4f, 0.4f, 1.0f));
    const double c1 = 1e-4, expected = (2 * 0.2 * 0.4 + c1) / (0.04 + 0.16 + c1);
    CHECK(rt::ssim_mean(rt::ssim_map(a, b), 16, 16) == Approx(expected).epsilon(1e-6));
}

TEST_CASE("SSIM under 11 px is averaged over every pixel, never 1 for different images", "[compare][ssim]") {
    // 8 x 8 flat images 0.1 apart: the border crop would leave nothing, so all 64 pixels count. The reflected
    // window still sees only the constant, so SSIM is the luminance term.
    const int w = GENERATE(8, 10, 1);
    rt::Image a(w, 8, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f)), b(w, 8, glm::vec4(0.6f, 0.6f, 0.6f, 1.0f));
    const double c1 = 1e-4, expected = (2 * 0.5 * 0.6 + c1) / (0.25 + 0.36 + c1);
    const double s = rt::ssim_mean(rt::ssim_map(a, b), w, 8);
    CHECK(s == Approx(expected).epsilon(1e-6));
    CHECK(s < 0.999);
    CHECK(rt::ssim_crop(10) == 0);
    CHECK(rt::ssim_crop(11) == rt::ssim_border);
}

TEST_CASE("SSIM over no pixel is NaN, not 1", "[compare][ssim]") {
    rt::Image a(16, 16, glm::vec4(0.5f)), b(16, 16, glm::vec4(0.6f));
    std::vector<float> mask(16 * 16, 0.0f);
    mask[0] = 1.0f;  // only a border pixel, which the crop leaves out
    CHECK(std::isnan(rt::ssim_mean(rt::ssim_map(a, b), 16, 16, mask.data())));
}

TEST_CASE("SSIM matches scikit-image's Gaussian SSIM on the camera pair", "[compare][ssim][oracle]") {
    if (!rt::test::have_shared_data("oracles/ssim/camera.png")) return;
    const rt::Image a = rt::read_image(rt::test::shared_data("oracles/ssim/camera.png"), rt::Decode::as_stored);
    const rt::Image b = rt::read_image(rt::test::shared_data("oracles/ssim/cam_noisy.png"), rt::Decode::as_stored);
    const double s = rt::ssim_mean(rt::ssim_map(a, b), a.width, a.height);
    INFO("ssim " << s);
    CHECK(s == Approx(0.357959).margin(5e-4));  // EXPECTED.md gives 3 decimals: 0.358
}
