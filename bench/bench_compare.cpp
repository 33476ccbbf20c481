#include "bench_compare.h"

#include "bench_timing.h"

#include "compare/flip.h"
#include "compare/hdr_flip.h"
#include "compare/relative_error.h"
#include "compare/tone_map.h"
#include "compare/metrics.h"
#include "compare/pair_metrics.h"
#include "compare/shift_tolerant.h"
#include "compare/ssim.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace rt::bench {
namespace {

constexpr int width = 1920, height = 1080;

// Uniform 8-bit noise as stored values k / 255, alpha 1; fixed seed.
Image noise_image() {
    Image img(width, height, glm::vec4(1.0f));
    std::mt19937 rng(1);
    std::uniform_int_distribution<int> code(0, 255);
    for (glm::vec4& p : img.rgba)
        for (int c = 0; c < 3; ++c) p[c] = float(code(rng)) / 255.0f;
    return img;
}

// The 3x3 box blur of `img` (borders clamped), rounded back to 8-bit codes.
Image box_blur(const Image& img) {
    Image out(width, height, glm::vec4(1.0f));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            glm::vec4 s(0.0f);
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    s += img.at(std::clamp(x + dx, 0, width - 1), std::clamp(y + dy, 0, height - 1));
            for (int c = 0; c < 3; ++c) out.at(x, y)[c] = std::round(s[c] / 9.0f * 255.0f) / 255.0f;
        }
    return out;
}

// `img` taken to HDR: each stored value v becomes 2^(12 v - 6), from 1/64 to 64 (median luminance near 1, so
// HDR-FLIP takes about 6 exposures, as a rendered frame with highlights does).
Image hdr_version(const Image& img) {
    Image out = img;
    for (glm::vec4& p : out.rgba)
        for (int c = 0; c < 3; ++c) p[c] = std::exp2(12.0f * p[c] - 6.0f);
    return out;
}

void row(const std::string& name, double ms) { fmt::print("  {:<34} {:>8.1f} ms\n", name, ms); }

// The HDR-aware metrics (--metric hdr, --metric hdrflip) on an HDR pair.
void bench_hdr_metrics(int runs, const Image& a, const Image& b) {
    const ExposureRange r = hdrflip_exposure_range(a);
    fmt::print("HDR-aware metrics: the same pair as 2^(12 v - 6), HDR-FLIP over {} exposures ({:.2f} to {:.2f})\n",
               r.count, r.start, r.stop);
    row("relmse + log_rmse maps", median_ms(runs, [&] { relative_squared_error(a, b), log_squared_error(a, b); }));
    row("ssim_tonemapped (Reinhard + SSIM)", median_ms(runs, [&] { ssim_map(reinhard_display(a), reinhard_display(b)); }));
    row("hdrflip (range + map)", median_ms(runs, [&] { hdrflip_error_map(a, b, flip_default_ppd(), hdrflip_exposure_range(a)); }));
}

} // namespace

void bench_compare(int runs) {
    const Image a = noise_image(), b = box_blur(a);
    fmt::print("\ncompare: {}x{} 8-bit noise against its 3x3 blur, in memory (the CLI adds reading the files)\n",
               width, height);
    row("basic (compute_metrics)", median_ms(runs, [&] { compute_metrics(a, b, 1e-3f); }));
    row("display_encoded_as_stored (x2)", median_ms(runs, [&] { display_encoded_as_stored(a), display_encoded_as_stored(b); }));
    row("ssim_map", median_ms(runs, [&] { ssim_map(a, b); }));
    row("flip_error_map", median_ms(runs, [&] { flip_error_map(a, b, flip_default_ppd()); }));
    const std::vector<float> e = flip_error_map(a, b, flip_default_ppd());
    row("flip_stats", median_ms(runs, [&] { flip_stats(e); }));
    row("shift_tolerant_error (radius 1)", median_ms(runs, [&] { shift_tolerant_error(a, b, 1); }));
    const MetricOptions all;
    row("all: basic, maps and their pooling", median_ms(runs, [&] {
            const Metrics m = compute_metrics(a, b, all.threshold);
            const PairMaps maps = compute_maps(a, b, display_encoded_as_stored(a), display_encoded_as_stored(b), all);
            pair_metrics_json(m, maps, all);
        }));
    bench_hdr_metrics(runs, hdr_version(a), hdr_version(b));
}

} // namespace rt::bench
