#include "core/pixel_filter.h"

#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rt {

namespace {

// The plastic number g, the real root of g^3 = g + 1: R2's steps are 1/g and 1/g^2.
constexpr double plastic = 1.32471795724474602596;
constexpr double r2_step_x = 1.0 / plastic;
constexpr double r2_step_y = 1.0 / (plastic * plastic);

double frac(double v) { return v - std::floor(v); }

// A 32-bit integer hash with full avalanche (the "lowbias32" finaliser of Chris Wellons' hash prospector).
std::uint32_t mix(std::uint32_t v) {
    v ^= v >> 16;
    v *= 0x7feb352dU;
    v ^= v >> 15;
    v *= 0x846ca68bU;
    v ^= v >> 16;
    return v;
}

// Two numbers in [0, 1) for pixel (x, y) under `seed`: the pixel's rotation of the R2 sequence.
glm::dvec2 pixel_rotation(std::uint32_t seed, int x, int y) {
    std::uint32_t h = mix(seed ^ mix(std::uint32_t(x) ^ mix(std::uint32_t(y) + 0x9e3779b9U)));
    std::uint32_t k = mix(h + 0x632be5abU);
    return {double(h) * 0x1p-32, double(k) * 0x1p-32};
}

double gaussian(double x, double sigma) { return std::exp(-x * x / (2.0 * sigma * sigma)); }

double blackman_harris(double t) {
    constexpr double a0 = 0.35875, a1 = 0.48829, a2 = 0.14128, a3 = 0.01168;
    constexpr double tau = 2.0 * std::numbers::pi;
    return a0 - a1 * std::cos(tau * t) + a2 * std::cos(2.0 * tau * t) - a3 * std::cos(3.0 * tau * t);
}

} // namespace

double default_filter_radius(PixelFilter filter) {
    switch (filter) {
    case PixelFilter::box: return 0.5;
    case PixelFilter::gaussian: return 1.5;
    case PixelFilter::blackman_harris: return 2.0;
    }
    return 0.5;
}

double filter_radius(const TruthParams& truth) {
    return truth.pixel_filter_radius > 0.0f ? double(truth.pixel_filter_radius)
                                            : default_filter_radius(truth.pixel_filter);
}

double filter_weight_1d(PixelFilter filter, double radius, double x) {
    RT_CHECK(radius > 0.0);
    if (!(std::abs(x) < radius)) return 0.0;
    switch (filter) {
    case PixelFilter::box: return 1.0;
    case PixelFilter::gaussian: {
        double sigma = radius / 3.0;
        return std::max(0.0, gaussian(x, sigma) - gaussian(radius, sigma));
    }
    case PixelFilter::blackman_harris: return std::max(0.0, blackman_harris((x + radius) / (2.0 * radius)));
    }
    return 0.0;
}

double filter_weight(PixelFilter filter, double radius, glm::dvec2 offset) {
    return filter_weight_1d(filter, radius, offset.x) * filter_weight_1d(filter, radius, offset.y);
}

glm::dvec2 sample_offset(std::uint32_t seed, int x, int y, int index, double radius) {
    RT_CHECK(index >= 0);
    glm::dvec2 shift = pixel_rotation(seed, x, y);
    double u = frac(0.5 + double(index) * r2_step_x + shift.x);
    double v = frac(0.5 + double(index) * r2_step_y + shift.y);
    return {(2.0 * u - 1.0) * radius, (2.0 * v - 1.0) * radius};
}

double sample_footprint_scale(int samples_per_pixel) {
    RT_CHECK(samples_per_pixel >= 1);
    return std::max(0.125, 1.0 / std::sqrt(double(samples_per_pixel)));
}

} // namespace rt
