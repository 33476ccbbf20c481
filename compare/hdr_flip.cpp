#include "compare/hdr_flip.h"

#include "compare/flip.h"
#include "compare/tone_map.h"
#include "core/error.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace rt {
namespace {

// Linear luminance; a sum that overflows counts as the largest float, so that every exposure stays finite.
float luminance(const glm::vec4& p) {
    const auto finite = [](float v) { return std::isfinite(v) ? v : 0.0f; };
    return std::min(0.2126f * finite(p.r) + 0.7152f * finite(p.g) + 0.0722f * finite(p.b), FLT_MAX);
}

// The element at index size / 2 once sorted ascending (the upper median); `values` is reordered.
float upper_median(std::vector<float>& values) {
    const auto mid = values.begin() + std::ptrdiff_t(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    return *mid;
}

// The median of the luminances, or of the positive ones when that is not positive; 0 when none is.
float median_luminance(std::vector<float> y) {
    const float m = upper_median(y);
    if (m > 0.0f) return m;
    y.erase(std::remove_if(y.begin(), y.end(), [](float v) { return !(v > 0.0f); }), y.end());
    return y.empty() ? 0.0f : upper_median(y);
}

} // namespace

ExposureRange hdrflip_exposure_range(const Image& reference) {
    std::vector<float> y(reference.pixel_count());
    std::transform(reference.rgba.begin(), reference.rgba.end(), y.begin(), luminance);
    const float y_max = y.empty() ? 0.0f : *std::max_element(y.begin(), y.end());
    const float y_median = median_luminance(std::move(y));
    if (!(y_max > 0.0f)) return {};
    const float x85 = tone_curve_inverse(aces_fit, 0.85f);
    ExposureRange r;
    r.start = std::log2(x85 / y_max);
    r.stop = std::log2(x85 / y_median);
    r.count = int(std::max(2.0f, std::ceil(r.stop - r.start)));
    return r;
}

std::vector<float> hdrflip_error_map(const Image& reference, const Image& test, float ppd,
                                     const ExposureRange& range) {
    check_same_size(reference, test);
    RT_CHECK(range.count >= 2);
    std::vector<float> worst(reference.pixel_count(), 0.0f);
    Image ldr_reference, ldr_test;  // one pair for every exposure
    const float step = (range.stop - range.start) / float(range.count - 1);
    for (int i = 0; i < range.count; ++i) {
        const float c = range.start + float(i) * step;
        exposed_tone_mapped(reference, c, aces_fit, ldr_reference);
        exposed_tone_mapped(test, c, aces_fit, ldr_test);
        const std::vector<float> e = flip_error_map_linear(ldr_reference, ldr_test, ppd);
        for (std::size_t k = 0; k < e.size(); ++k) worst[k] = std::max(worst[k], e[k]);
    }
    return worst;
}

} // namespace rt
