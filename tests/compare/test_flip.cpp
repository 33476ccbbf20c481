// LDR-FLIP against NVIDIA's tool on its tree pair (../shared/data/oracles/EXPECTED.md).
#include "compare/flip.h"
#include "core/image_io.h"
#include "core/error.h"
#include "tests/shared_data.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

#include <unistd.h>
#include <cmath>

namespace {

// Largest per-channel difference, in 1/255 steps, between two 8-bit sRGB PNGs' stored values.
int largest_step(const rt::Image& a, const rt::Image& b) {
    float worst = 0.0f;
    for (std::size_t i = 0; i < a.rgba.size(); ++i)
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a.rgba[i][c] - b.rgba[i][c]));
    return int(std::lround(worst * 255.0f));
}

} // namespace

TEST_CASE("default ppd is FLIP's 67.02 pixels per degree", "[compare][flip]") {
    CHECK(rt::flip_default_ppd() == Approx(67.0206).epsilon(1e-5));
    CHECK(rt::flip_ppd(0.5f, 1920.0f, 0.5f) == Approx(33.5103).epsilon(1e-5));
}

TEST_CASE("identical images have zero FLIP error", "[compare][flip]") {
    rt::Image a(24, 16, glm::vec4(0.3f, 0.5f, 0.7f, 1.0f));
    a.at(3, 4) = glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
    const rt::FlipStats s = rt::flip_stats(rt::flip_error_map(a, a, 67.0f));
    CHECK(s.mean == 0.0);
    CHECK(s.max == 0.0);
}

TEST_CASE("FLIP stats pool over a mask and weight percentiles by value", "[compare][flip]") {
    const std::vector<float> e = {0.1f, 0.2f, 0.3f, 0.4f};
    const rt::FlipStats all = rt::flip_stats(e);
    CHECK(all.mean == Approx(0.25));
    CHECK(all.weighted_median == Approx(0.3));  // running sums 0.1 0.3 0.6 > 0.5
    CHECK(all.q1 == Approx(0.2));               // 0.3 > 0.25
    CHECK(all.q3 == Approx(0.4));               // 1.0 > 0.75
    const float mask[] = {0.0f, 1.0f, 1.0f, 0.0f};
    CHECK(rt::flip_stats(e, mask).mean == Approx(0.25));
    CHECK(rt::flip_stats(e, mask).pixels == 2);
}

TEST_CASE("LDR-FLIP matches NVIDIA's tool on the tree pair", "[compare][flip][oracle]") {
    if (!rt::test::have_shared_data("oracles/flip/tree-ref.png")) return;
    const rt::Image ref = rt::read_image(rt::test::shared_data("oracles/flip/tree-ref.png"), rt::Decode::as_stored);
    const rt::Image test = rt::read_image(rt::test::shared_data("oracles/flip/tree-test.png"), rt::Decode::as_stored);
    const std::vector<float> e = rt::flip_error_map(ref, test, rt::flip_default_ppd());
    const rt::FlipStats s = rt::flip_stats(e);
    INFO("mean " << s.mean << " q1 " << s.q1 << " median " << s.weighted_median << " q3 " << s.q3 << " max " << s.max);
    CHECK(s.mean == Approx(0.133285).margin(1e-4));
    CHECK(s.q1 == Approx(0.184924).margin(1e-4));
    CHECK(s.weighted_median == Approx(0.333241).margin(1e-4));
    CHECK(s.q3 == Approx(0.503441).margin(1e-4));
    CHECK(s.max == Approx(0.983044).margin(1e-4));

    const auto dir = std::filesystem::temp_directory_path() / ("rastertruth-test-flip-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    rt::write_image((dir / "magma.png").string(), rt::flip_magma(e, ref.width, ref.height));
    const rt::Image ours = rt::read_image((dir / "magma.png").string(), rt::Decode::as_stored);
    const rt::Image theirs =
        rt::read_image(rt::test::shared_data("oracles/flip/tree-comparison-cli.png"), rt::Decode::as_stored);
    REQUIRE(ours.width == theirs.width);
    REQUIRE(ours.height == theirs.height);
    CHECK(largest_step(ours, theirs) <= 3);
}
