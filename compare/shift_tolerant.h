// Shift-tolerant error, as Filament's render tests' shiftRadius: per pixel, the smallest error against any
// reference pixel within a radius, so that an edge rasterized one pixel off is told apart from a wrong colour.
#pragma once

#include "compare/size_mismatch.h"
#include "core/image.h"

#include <cstdint>
#include <vector>

namespace rt {

// Per pixel: min over |dx| <= r, |dy| <= r (inside the image) of max over R, G, B of
// |reference(x + dx, y + dy) - test(x, y)|, linear units, width * height values. r = 0 is the plain error.
// Non-finite inputs give +inf. Throws SizeMismatch when the sizes differ.
std::vector<float> shift_tolerant_error(const Image& reference, const Image& test, int radius);

// Statistics of that error over the pixels whose mask value is > 0.5 (all without a mask); non-finite
// pixels are left out (compute_metrics counts them).
struct ShiftStats {
    int radius = 1;
    double mean = 0.0;             // mean of the per-pixel error
    double max = 0.0;              // largest per-pixel error
    double percent_over = 0.0;     // 100 * pixels with error > threshold / counted pixels, in [0, 100]
    std::uint64_t pixels_over = 0;
};

ShiftStats shift_stats(const std::vector<float>& error, int radius, float threshold, const float* mask = nullptr);

} // namespace rt
