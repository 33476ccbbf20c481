// The HDR-aware metrics: tone curves, relative MSE and log RMSE against values computed by hand, SSIM on the
// tone-mapped image in closed form, HDR-FLIP's exposure range and its value against NVIDIA's FLIP tool.
#include "compare/hdr_flip.h"
#include "compare/flip.h"
#include "compare/pair_metrics.h"
#include "compare/relative_error.h"
#include "compare/tone_map.h"
#include "core/image_io.h"

#include <catch2/catch.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>

#include <unistd.h>

namespace {

rt::Image flat(int w, int h, float v) { return rt::Image(w, h, glm::vec4(v, v, v, 1.0f)); }

// A value in [0, 1) from integer coordinates (a fixed integer hash, the same on every machine).
float hash01(int x, int y, int k) {
    std::uint32_t v = std::uint32_t(x) * 73856093u ^ std::uint32_t(y) * 19349663u ^ std::uint32_t(k) * 83492791u;
    v ^= v >> 13, v *= 0x5bd1e995u, v ^= v >> 15;
    return float(v & 0xffffu) / 65536.0f;
}

// The reference of the oracle pair, 96 x 64 linear HDR: a dim tinted gradient, a bright disc (8 to 20) and a
// checkerboard of 0.02 and 2.0 in the lower right.
rt::Image hdr_reference() {
    rt::Image img(96, 64, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const float g = 0.05f + 0.45f * float(x) / 95.0f;
            glm::vec3 c(g, 0.8f * g, 0.6f * g + 0.1f * float(y) / 63.0f);
            const float dx = float(x) - 28.0f, dy = float(y) - 24.0f, r2 = dx * dx + dy * dy;
            if (r2 < 100.0f) c = glm::vec3(20.0f, 16.0f, 8.0f) * (1.0f - r2 / 160.0f);
            if (x >= 60 && y >= 36) c = glm::vec3((((x / 4) + (y / 4)) % 2) ? 2.0f : 0.02f);
            img.at(x, y) = glm::vec4(c, 1.0f);
        }
    return img;
}

// The test image: the reference with multiplicative noise of +-5%, the disc 20% darker and the checkerboard
// moved one pixel right.
rt::Image hdr_test(const rt::Image& ref) {
    rt::Image img = ref;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            glm::vec4& p = img.at(x, y);
            for (int c = 0; c < 3; ++c) p[c] *= 0.95f + 0.1f * hash01(x, y, c);
            if (p.r > 4.0f) p = glm::vec4(glm::vec3(p) * 0.8f, 1.0f);
            if (x >= 61 && y >= 36) p = ref.at(x - 1, y);
        }
    return img;
}

rt::MetricOptions options(const char* which) {
    rt::MetricOptions o;
    o.which = rt::parse_metric_set(which);
    return o;
}

nlohmann::json metrics_of(const rt::Image& a, const rt::Image& b, const char* which) {
    const rt::MetricOptions o = options(which);
    const rt::PairMaps maps = rt::compute_maps(a, b, a, b, o);
    return rt::pair_metrics_json(rt::compute_metrics(a, b, o.threshold), maps, o);
}

} // namespace

TEST_CASE("the ACES fit and Reinhard's curve at known points", "[compare][hdr][tone_map]") {
    // 0.6 x through x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14): at x = 1, 0.9216 / 1.3688.
    CHECK(rt::tone_curve(rt::aces_fit, 1.0f) == Approx(0.9216 / 1.3688).epsilon(1e-6));
    CHECK(rt::tone_curve(rt::aces_fit, 0.0f) == 0.0f);
    // The level 0.85 is reached at the positive root of 0.16002 x^2 - 0.2829 x - 0.119 = 0 (x = 2.11887).
    const float x85 = rt::tone_curve_inverse(rt::aces_fit, 0.85f);
    CHECK(x85 == Approx((0.2829 + std::sqrt(0.2829 * 0.2829 + 4.0 * 0.16002 * 0.119)) / (2.0 * 0.16002)).epsilon(1e-5));
    CHECK(rt::tone_curve(rt::aces_fit, x85) == Approx(0.85).epsilon(1e-6));
    const rt::Image r = rt::reinhard_display(flat(1, 1, 1.0f));
    CHECK(r.rgba[0].r == Approx(rt::linear_to_srgb(0.5f)));  // 1 / (1 + 1)
    rt::Image odd = flat(4, 1, 0.0f);
    odd.rgba[0].r = -2.0f, odd.rgba[1].r = std::numeric_limits<float>::infinity();
    odd.rgba[2].r = std::numeric_limits<float>::quiet_NaN(), odd.rgba[3].r = 3.0f;
    const rt::Image d = rt::reinhard_display(odd);
    CHECK(d.rgba[0].r == 0.0f);
    CHECK(d.rgba[1].r == Approx(1.0f));
    CHECK(d.rgba[2].r == 0.0f);
    CHECK(d.rgba[3].r == Approx(rt::linear_to_srgb(0.75f)));
    const rt::Image e = rt::exposed_tone_mapped(flat(1, 1, 0.5f), 1.0f, rt::aces_fit);  // 2^1 * 0.5 = 1
    CHECK(e.rgba[0].g == Approx(0.9216 / 1.3688).epsilon(1e-6));
}

TEST_CASE("relative MSE is pbrt-v4's MRSE: (b - a)^2 / (a + 0.01)^2 averaged over channels", "[compare][hdr]") {
    rt::Image a(2, 1), b(2, 1);
    a.rgba = {glm::vec4(1.0f, 0.0f, 0.5f, 1.0f), glm::vec4(2.0f, 2.0f, -0.5f, 1.0f)};
    b.rgba = {glm::vec4(1.5f, 0.01f, 0.5f, 1.0f), glm::vec4(1.0f, 1.0f, -0.5f, 1.0f)};
    // Pixel 0: (0.5 / 1.01)^2 + (0.01 / 0.01)^2 + 0 = 0.245074 + 1; pixel 1: 2 (1 / 2.01)^2 + 0 = 0.495037.
    const double p0 = 0.25 / (1.01 * 1.01) + 1.0, p1 = 2.0 / (2.01 * 2.01);
    const std::vector<double> map = rt::relative_squared_error(a, b);
    CHECK(map[0] == Approx(p0).epsilon(1e-6));
    CHECK(map[1] == Approx(p1).epsilon(1e-6));
    CHECK(rt::mean_per_channel(map) == Approx((p0 + p1) / 6.0).epsilon(1e-6));  // 0.290018
    CHECK(rt::mean_per_channel(map) == Approx(0.290018).epsilon(1e-5));
    const float mask[] = {0.0f, 1.0f};
    CHECK(rt::mean_per_channel(map, mask) == Approx(p1 / 3.0).epsilon(1e-6));
    const nlohmann::json j = metrics_of(a, b, "hdr");
    CHECK(j["relmse"].get<double>() == Approx((p0 + p1) / 6.0).epsilon(1e-6));
}

TEST_CASE("log RMSE: the RMS of ln(max(v, 0) + 0.01) differences", "[compare][hdr]") {
    rt::Image a(2, 1), b(2, 1);
    a.rgba = {glm::vec4(1.0f, 0.99f, -1.0f, 1.0f), glm::vec4(0.0f, 3.0f, 3.0f, 1.0f)};
    b.rgba = {glm::vec4(1.0f, 0.09f, 0.0f, 1.0f), glm::vec4(0.09f, 3.1f, 3.0f, 1.0f)};
    // ln(1.00 / 0.10) for 0.99 -> 0.09; -1 counts as 0 (difference 0); ln(0.10 / 0.01) for 0 -> 0.09;
    // ln(3.11 / 3.01) for 3.0 -> 3.1.
    const double l1 = std::log(10.0), l2 = std::log(3.11 / 3.01);
    const double expected = std::sqrt((l1 * l1 + l1 * l1 + l2 * l2) / 6.0);  // sqrt(10.604864 / 6) = 1.329465
    const std::vector<double> map = rt::log_squared_error(a, b);
    CHECK(map[0] == Approx(l1 * l1).epsilon(1e-5));
    CHECK(std::sqrt(rt::mean_per_channel(map)) == Approx(expected).epsilon(1e-5));
    CHECK(metrics_of(a, b, "hdr")["log_rmse"].get<double>() == Approx(1.329465).epsilon(1e-5));
}

TEST_CASE("relmse and log_rmse leave non-finite pixels out, as the basic metrics do", "[compare][hdr]") {
    rt::Image a = flat(2, 1, 1.0f), b = flat(2, 1, 2.0f);
    b.rgba[1].g = std::numeric_limits<float>::quiet_NaN();
    const std::vector<double> map = rt::relative_squared_error(a, b);
    CHECK(std::isnan(map[1]));
    CHECK(rt::mean_per_channel(map) == Approx(1.0 / (1.01 * 1.01)).epsilon(1e-6));  // pixel 0 only
    const float none[] = {0.0f, 0.0f};
    CHECK(rt::mean_per_channel(map, none) == 0.0);
}

TEST_CASE("3.0 against 3.1 is seen by the HDR-aware metrics and not by clamped SSIM and FLIP", "[compare][hdr]") {
    const rt::Image a = flat(16, 16, 3.0f), b = flat(16, 16, 3.1f);
    const rt::MetricOptions o = options("all");
    const rt::PairMaps maps = rt::compute_maps(a, b, rt::display_encoded(a), rt::display_encoded(b), o);
    const nlohmann::json j = rt::pair_metrics_json(rt::compute_metrics(a, b, o.threshold), maps, o);
    CHECK(j["ssim"].get<double>() == 1.0);  // both clamp to 1
    CHECK(j["flip_mean"].get<double>() == 0.0);
    CHECK(j["relmse"].get<double>() == Approx(0.01 / (3.01 * 3.01)).epsilon(1e-5));
    CHECK(j["log_rmse"].get<double>() == Approx(std::log(3.11 / 3.01)).epsilon(1e-5));
    // Flat images: SSIM is the luminance term (2 x y + C1) / (x^2 + y^2 + C1) of the tone-mapped values.
    const double x = rt::linear_to_srgb(0.75f), y = rt::linear_to_srgb(3.1f / 4.1f), c1 = 1e-4;
    CHECK(j["ssim_tonemapped"].get<double>() == Approx((2 * x * y + c1) / (x * x + y * y + c1)).epsilon(1e-6));
    CHECK(j["ssim_tonemapped"].get<double>() < 1.0);
    CHECK(j["hdrflip_mean"].get<double>() > 0.01);
    CHECK(j["hdrflip_max"].get<double>() == Approx(j["hdrflip_mean"].get<double>()));  // every pixel alike
    CHECK(j["hdrflip_exposures"] == 2);
}

TEST_CASE("HDR-FLIP's exposure range comes from the reference's maximum and median luminance", "[compare][hdr]") {
    const double x85 = double(rt::tone_curve_inverse(rt::aces_fit, 0.85f));
    const rt::ExposureRange flat_range = rt::hdrflip_exposure_range(flat(4, 4, 3.0f));
    CHECK(flat_range.start == Approx(std::log2(x85 / 3.0)).epsilon(1e-5));
    CHECK(flat_range.stop == Approx(flat_range.start));
    CHECK(flat_range.count == 2);
    // Luminance 0.25 in 9 pixels and 64 in 7: the median (index 8 of the 16 sorted ascending) is 0.25.
    rt::Image img = flat(4, 4, 0.25f);
    for (int i = 0; i < 7; ++i) img.rgba[std::size_t(i)] = glm::vec4(64.0f, 64.0f, 64.0f, 1.0f);
    const rt::ExposureRange r = rt::hdrflip_exposure_range(img);
    CHECK(r.start == Approx(std::log2(x85 / 64.0)).epsilon(1e-5));
    CHECK(r.stop == Approx(std::log2(x85 / 0.25)).epsilon(1e-5));
    CHECK(r.count == 8);  // ceil(log2(64 / 0.25)) = 8 stops
    // Black in more than half of the pixels: the median of the positive luminances (here 64) is used.
    rt::Image dark = flat(4, 4, 0.0f);
    for (int i = 0; i < 3; ++i) dark.rgba[std::size_t(i)] = glm::vec4(64.0f, 64.0f, 64.0f, 1.0f);
    const rt::ExposureRange d = rt::hdrflip_exposure_range(dark);
    CHECK(d.stop == Approx(d.start));
    CHECK(rt::hdrflip_exposure_range(flat(4, 4, 0.0f)).count == 2);
    CHECK(rt::hdrflip_exposure_range(flat(4, 4, 0.0f)).start == 0.0f);
}

TEST_CASE("HDR-FLIP is the largest LDR-FLIP over the exposures", "[compare][hdr]") {
    const rt::Image ref = hdr_reference(), test = hdr_test(ref);
    const rt::ExposureRange r{-2.0f, 1.0f, 4};
    const std::vector<float> hdr = rt::hdrflip_error_map(ref, test, 67.0f, r);
    std::vector<float> worst(hdr.size(), 0.0f);
    for (float c : {-2.0f, -1.0f, 0.0f, 1.0f}) {
        const std::vector<float> e = rt::flip_error_map_linear(rt::exposed_tone_mapped(ref, c, rt::aces_fit),
                                                               rt::exposed_tone_mapped(test, c, rt::aces_fit), 67.0f);
        for (std::size_t k = 0; k < e.size(); ++k) worst[k] = std::max(worst[k], e[k]);
    }
    CHECK(hdr == worst);
    CHECK(rt::flip_stats(rt::hdrflip_error_map(ref, ref, 67.0f, r)).max == 0.0);
}

// NVIDIA's FLIP tool (v1.6, NVlabs/flip src/cpp/tool at 1eb247c, built outside the project) on these two
// images written as float EXRs: `flip -r ref.exr -t test.exr -txt` runs HDR-FLIP with its defaults (ACES,
// 67 ppd, exposures from the reference) and prints start exposure -2.9411, stop 3.2762, 7 exposures, mean
// 0.084801, weighted median 0.240599, weighted quartiles 0.052719 / 0.463534, min 0.000013, max 0.749908.
TEST_CASE("HDR-FLIP matches NVIDIA's FLIP tool on a generated EXR pair", "[compare][hdr][oracle]") {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("rt_hdrflip_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    rt::write_image((dir / "ref.exr").string(), hdr_reference());
    rt::write_image((dir / "test.exr").string(), hdr_test(hdr_reference()));
    const rt::Image ref = rt::read_image((dir / "ref.exr").string(), rt::Decode::as_stored);
    const rt::Image test = rt::read_image((dir / "test.exr").string(), rt::Decode::as_stored);
    std::filesystem::remove_all(dir);
    const rt::ExposureRange r = rt::hdrflip_exposure_range(ref);
    const rt::FlipStats s = rt::flip_stats(rt::hdrflip_error_map(ref, test, rt::flip_default_ppd(), r));
    INFO("start " << r.start << " stop " << r.stop << " count " << r.count << " mean " << s.mean << " median "
                  << s.weighted_median << " q1 " << s.q1 << " q3 " << s.q3 << " min " << s.min << " max " << s.max);
    CHECK(r.start == Approx(-2.9411).margin(1e-4));
    CHECK(r.stop == Approx(3.2762).margin(1e-4));
    CHECK(r.count == 7);
    CHECK(s.mean == Approx(0.084801).margin(1e-4));
    CHECK(s.weighted_median == Approx(0.240599).margin(1e-4));
    CHECK(s.q1 == Approx(0.052719).margin(1e-4));
    CHECK(s.q3 == Approx(0.463534).margin(1e-4));
    CHECK(s.min == Approx(0.000013).margin(1e-4));
    CHECK(s.max == Approx(0.749908).margin(1e-4));
}
