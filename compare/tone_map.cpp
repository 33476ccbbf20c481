#include "compare/tone_map.h"

#include "core/image_io.h"

#include <algorithm>
#include <cmath>

namespace rt {
namespace {

// The pixels of `in` without its AOVs.
Image pixels_only(const Image& in) {
    Image out;
    out.width = in.width, out.height = in.height;
    out.rgba = in.rgba;
    return out;
}

} // namespace

float tone_curve(const RationalToneCurve& t, float x) {
    return ((x * x) * t.c0 + x * t.c1 + t.c2) / (x * x * t.c3 + x * t.c4 + t.c5);
}

// curve(x) = level <=> (c0 - level c3) x^2 + (c1 - level c4) x + (c2 - level c5) = 0.
float tone_curve_inverse(const RationalToneCurve& t, float level) {
    const float a = t.c0 - level * t.c3, b = t.c1 - level * t.c4, c = t.c2 - level * t.c5;
    if (a == 0.0f) return -c / b;
    const float half = -0.5f * (b / a);
    return half + std::sqrt(half * half - c / a);
}

Image exposed_tone_mapped(const Image& linear, float exposure, const RationalToneCurve& t) {
    Image out;
    exposed_tone_mapped(linear, exposure, t, out);
    return out;
}

void exposed_tone_mapped(const Image& linear, float exposure, const RationalToneCurve& t, Image& out) {
    const float scale = std::pow(2.0f, exposure);
    out.width = linear.width, out.height = linear.height;
    out.rgba.resize(linear.rgba.size());
    for (std::size_t i = 0; i < linear.rgba.size(); ++i) {
        glm::vec4 p = linear.rgba[i];
        for (int c = 0; c < 3; ++c) {
            const float v = std::isfinite(p[c]) ? p[c] * scale : 0.0f;
            const float mapped = tone_curve(t, v);  // NaN only for |v| = Inf, whose limit c0 / c3 is >= 1
            p[c] = std::isnan(mapped) ? 1.0f : std::clamp(mapped, 0.0f, 1.0f);
        }
        out.rgba[i] = p;
    }
}

namespace {

float reinhard(float v) {
    if (!(v > 0.0f)) return 0.0f;  // negative, zero and NaN
    return std::isinf(v) ? 1.0f : v / (1.0f + v);
}

} // namespace

Image reinhard_display(const Image& linear) {
    Image out = pixels_only(linear);
    for (glm::vec4& p : out.rgba)
        for (int c = 0; c < 3; ++c) p[c] = linear_to_srgb(reinhard(p[c]));
    return out;
}

} // namespace rt
