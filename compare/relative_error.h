// Scale-free errors for HDR images, on linear, unclamped values: the relative squared error of pbrt-v4's
// `imgtool diff --metric MRSE` (relmse) and the RMSE of log values (log_rmse). Both divide out the
// reference's brightness, so an error of 0.1 on a value of 3 counts as much as 0.01 on 0.3.
#pragma once

#include "compare/size_mismatch.h"
#include "core/image.h"

#include <vector>

namespace rt {

// The epsilon both add to values before dividing or taking logs: pbrt-v4's, in linear units.
inline constexpr double relative_epsilon = 0.01;

// Per pixel, the sum over R, G, B of the relative squared error (b - a)^2 / (a + 0.01)^2 for reference value
// a and test value b (pbrt-v4's Image::MRSE term; a is the reference, negative values as they are), in
// double precision. NaN for a pixel with a non-finite RGB channel in either image (compute_metrics's
// nonfinite). Throws SizeMismatch.
std::vector<double> relative_squared_error(const Image& reference, const Image& test);

// Per pixel, the sum over R, G, B of (ln(max(b, 0) + 0.01) - ln(max(a, 0) + 0.01))^2; NaN as above.
std::vector<double> log_squared_error(const Image& reference, const Image& test);

// The mean of a per-pixel sum map over the channels of its finite counted pixels (mask > 0.5, all without a
// mask): sum / (3 * finite pixels); 0 when no finite pixel is counted. relmse is this of
// relative_squared_error; log_rmse its square root on log_squared_error.
double mean_per_channel(const std::vector<double>& map, const float* mask = nullptr);

} // namespace rt
