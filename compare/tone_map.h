// Tone curves that take linear, unbounded (HDR) RGB to display values in [0, 1], for the metrics that are
// defined on LDR images: HDR-FLIP's ACES fit (hdr_flip.h) and the Reinhard curve under ssim_tonemapped.
#pragma once

#include "core/image.h"

namespace rt {

// The ACES filmic fit of Narkowicz (2015), x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), applied to 0.6 x
// (the fit's built-in pre-exposure cancelled, as FLIP does): (c0 x^2 + c1 x) / (c3 x^2 + c4 x + c5) with the
// coefficients below. x is a linear value (any real); the result is not clamped (about 0 .. 1.04 for x >= 0).
struct RationalToneCurve {
    float c0, c1, c2, c3, c4, c5;  // (c0 x^2 + c1 x + c2) / (c3 x^2 + c4 x + c5)
};

inline constexpr RationalToneCurve aces_fit{0.6f * 0.6f * 2.51f, 0.6f * 0.03f, 0.0f,
                                            0.6f * 0.6f * 2.43f, 0.6f * 0.59f, 0.14f};

float tone_curve(const RationalToneCurve& t, float x);

// The linear value x >= 0 at which the curve reaches `level` (the larger root of curve(x) = level).
float tone_curve_inverse(const RationalToneCurve& t, float level);

// `linear` scaled by 2^exposure, each of R, G, B through `t` and clamped to [0, 1]: linear display values.
// Non-finite channels are taken as 0; a value that overflows to +-Inf when scaled gives 1. Alpha is kept.
Image exposed_tone_mapped(const Image& linear, float exposure, const RationalToneCurve& t);

// The same into `out` (resized to `linear`'s size, its pixels reused: HDR-FLIP maps every exposure into one pair
// of images rather than touching new memory each time). AOVs of `out` are left as they are.
void exposed_tone_mapped(const Image& linear, float exposure, const RationalToneCurve& t, Image& out);

// Reinhard's global curve per channel, v / (1 + v) for v >= 0 (negative and NaN -> 0, +Inf -> 1), then
// sRGB-encoded: the display image ssim_tonemapped is computed on. It keeps every ratio of HDR values
// visible (3.0 and 3.1 become 0.75 and 0.756) and maps [0, 1] to [0, 0.5] before encoding.
Image reinhard_display(const Image& linear);

} // namespace rt
