#include "compare/metrics.h"

#include "core/error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace rt {
namespace {

// Running sums over the finite counted pixels.
struct Sums {
    double abs_error = 0.0;
    double sqr_error = 0.0;
    std::uint64_t finite_pixels = 0;
    double peak = 1.0;  // idiff's PSNR peak: 1, or the largest |value| seen
};

bool finite_rgb(const glm::vec4& p) {
    return std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b);
}

// The float as the shortest decimal that reads back to it (0.004f -> 0.004), so that the threshold
// compared against and the one reported are the number the user typed.
double as_decimal(float value) {
    return std::stod(fmt::format("{}", value));
}

// Adds one pixel's three channel errors; ties for the maximum keep the first in scan order (as idiff).
void add_pixel(Metrics& m, Sums& s, const glm::vec4& a, const glm::vec4& b, int x, int y) {
    bool over = false;
    for (int c = 0; c < 3; ++c) {
        const double e = std::abs(double(a[c]) - double(b[c]));
        s.peak = std::max({s.peak, std::abs(double(a[c])), std::abs(double(b[c]))});
        s.abs_error += e;
        s.sqr_error += e * e;
        over = over || e > m.threshold;
        if (m.max_channel < 0 || e > m.max) {
            m.max = e;
            m.max_x = x;
            m.max_y = y;
            m.max_channel = c;
        }
    }
    if (over) ++m.pixels_over;
    ++s.finite_pixels;
}

// Peak signal-to-noise ratio in dB; +inf for rmse == 0.
double psnr(double peak, double rmse) {
    return rmse > 0 ? 20.0 * std::log10(peak / rmse) : std::numeric_limits<double>::infinity();
}

// Turns the sums into means, RMS, PSNR and the percentage.
void finish(Metrics& m, const Sums& s) {
    const double values = 3.0 * double(s.finite_pixels);
    m.mae = values > 0 ? s.abs_error / values : 0.0;
    m.rmse = values > 0 ? std::sqrt(s.sqr_error / values) : 0.0;
    m.peak = s.peak;
    m.psnr = psnr(m.peak, m.rmse);
    m.psnr_peak1 = psnr(1.0, m.rmse);
    m.percent_over = m.pixels > 0 ? 100.0 * double(m.pixels_over) / double(m.pixels) : 0.0;
}

// A double for JSON, null when infinite or NaN.
nlohmann::json finite_or_null(double value) {
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json position_json(const Metrics& m) {
    if (m.max_channel < 0) return {{"x", nullptr}, {"y", nullptr}, {"channel", nullptr}};
    return {{"x", m.max_x}, {"y", m.max_y}, {"channel", channel_name(m.max_channel)}};
}

} // namespace

Metrics compute_metrics(const Image& reference, const Image& test, float threshold, const float* mask) {
    check_same_size(reference, test);
    RT_CHECK(reference.pixel_count() == test.pixel_count());
    RT_CHECK(reference.pixel_count() == std::size_t(reference.width) * std::size_t(reference.height));
    Metrics m;
    m.threshold = as_decimal(threshold);
    Sums s;
    for (int y = 0; y < reference.height; ++y) {
        for (int x = 0; x < reference.width; ++x) {
            const std::size_t i = reference.index(x, y);
            if (mask && !(mask[i] > 0.5f)) continue;
            ++m.pixels;
            const glm::vec4& a = reference.rgba[i];
            const glm::vec4& b = test.rgba[i];
            if (finite_rgb(a) && finite_rgb(b)) add_pixel(m, s, a, b, x, y);
            else ++m.nonfinite;
        }
    }
    finish(m, s);
    return m;
}

const char* channel_name(int channel) {
    switch (channel) {
    case 0: return "R";
    case 1: return "G";
    case 2: return "B";
    default: return "";
    }
}

nlohmann::json to_json(const Metrics& m) {
    return {
        {"mae", m.mae},
        {"rmse", m.rmse},
        {"psnr", finite_or_null(m.psnr)},
        {"psnr_peak", m.peak},
        {"psnr_peak1", finite_or_null(m.psnr_peak1)},
        {"max", m.max},
        {"max_at", position_json(m)},
        {"percent_over", m.percent_over},
        {"pixels_over", m.pixels_over},
        {"pixels", m.pixels},
        {"nonfinite", m.nonfinite},
        {"threshold", m.threshold},
    };
}

} // namespace rt
