// HDR-FLIP (Andersson, Nilsson, Shirley, Akenine-Möller, "Visualizing Errors in Rendered High Dynamic Range
// Images", Eurographics 2021 short paper), as NVIDIA's FLIP tool computes it on EXR files: both images are
// exposed by 2^c for exposures c from `start` to `stop`, tone-mapped with the ACES fit (tone_map.h), clamped
// to [0, 1], and compared by LDR-FLIP (flip.h); a pixel's HDR-FLIP is its largest LDR-FLIP over the exposures.
#pragma once

#include "compare/size_mismatch.h"
#include "core/image.h"

#include <vector>

namespace rt {

// The exposures, in stops (powers of 2): `count` values evenly spaced from `start` to `stop`, both included.
struct ExposureRange {
    float start = 0.0f;
    float stop = 0.0f;
    int count = 2;  // >= 2; start == stop gives `count` equal exposures
};

// The paper's range, from the reference's luminance Y = 0.2126 R + 0.7152 G + 0.0722 B (linear) and the
// luminance x_85 at which the ACES fit reaches 0.85: start = log2(x_85 / Y_max) (the brightest pixel just
// reaches 0.85), stop = log2(x_85 / Y_median) (the median pixel does), count = max(2, ceil(stop - start)).
// Y_median is the element at index n / 2 of the n luminances sorted ascending (NVIDIA's choice). Where the tool
// would divide by zero: a median <= 0 is replaced by the median of the positive luminances, and with no
// positive luminance at all the range is {0, 0, 2}. Non-finite channels are taken as 0.
ExposureRange hdrflip_exposure_range(const Image& reference);

// The per-pixel HDR-FLIP, width * height values in [0, 1], row-major, top row first. Inputs: linear RGB,
// unbounded (alpha ignored, non-finite channels taken as 0); `ppd` > 0 as for LDR-FLIP; `range.count` >= 2.
// Throws SizeMismatch when the sizes differ.
std::vector<float> hdrflip_error_map(const Image& reference, const Image& test, float ppd,
                                     const ExposureRange& range);

} // namespace rt
