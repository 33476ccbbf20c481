#include "compare/shift_tolerant.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rt {
namespace {

float pixel_error(const glm::vec4& a, const glm::vec4& b) {
    float e = 0.0f;
    for (int c = 0; c < 3; ++c) {
        const float d = std::abs(a[c] - b[c]);
        if (!std::isfinite(d)) return std::numeric_limits<float>::infinity();
        e = std::max(e, d);
    }
    return e;
}

float smallest_error(const Image& reference, const glm::vec4& t, int x, int y, int r) {
    float best = std::numeric_limits<float>::infinity();
    for (int yy = std::max(0, y - r); yy <= std::min(reference.height - 1, y + r); ++yy)
        for (int xx = std::max(0, x - r); xx <= std::min(reference.width - 1, x + r); ++xx)
            best = std::min(best, pixel_error(reference.at(xx, yy), t));
    return best;
}

} // namespace

std::vector<float> shift_tolerant_error(const Image& reference, const Image& test, int radius) {
    check_same_size(reference, test);
    std::vector<float> e(reference.pixel_count());
    tbb::parallel_for(tbb::blocked_range<int>(0, reference.height), [&](const tbb::blocked_range<int>& rows) {
        for (int y = rows.begin(); y < rows.end(); ++y)
            for (int x = 0; x < reference.width; ++x)
                e[reference.index(x, y)] = smallest_error(reference, test.at(x, y), x, y, std::max(0, radius));
    });
    return e;
}

ShiftStats shift_stats(const std::vector<float>& error, int radius, float threshold, const float* mask) {
    ShiftStats s;
    s.radius = radius;
    double sum = 0.0;
    std::uint64_t n = 0;
    for (std::size_t i = 0; i < error.size(); ++i) {
        if ((mask && !(mask[i] > 0.5f)) || !std::isfinite(error[i])) continue;
        sum += error[i];
        s.max = std::max(s.max, double(error[i]));
        if (error[i] > threshold) ++s.pixels_over;
        ++n;
    }
    s.mean = n > 0 ? sum / double(n) : 0.0;
    s.percent_over = n > 0 ? 100.0 * double(s.pixels_over) / double(n) : 0.0;
    return s;
}

} // namespace rt
