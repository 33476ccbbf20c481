#include "compare/flip.h"

#include "core/error.h"
#include "core/image_io.h"

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

namespace rt {
namespace {

constexpr float pi = 3.14159265358979f;

// The constants of the paper (section 4): colour exponent q_c, cut-off p_c, p_t, feature width w, exponent q_f.
constexpr float gqc = 0.7f, gpc = 0.4f, gpt = 0.95f, gw = 0.082f, gqf = 0.5f;

// Contrast-sensitivity filters, one per YCxCz channel, as sums of Gaussians a sqrt(pi / b) exp(-pi^2 x^2 / b)
// (x in degrees); only the blue-yellow channel Cz has a second term.
constexpr glm::vec3 a1{1.0f, 1.0f, 34.1f}, b1{0.0047f, 0.0053f, 0.04f};
constexpr float a2_cz = 13.5f, b2_cz = 0.025f;

// A single-channel float plane, width * height.
struct Plane {
    int w = 0, h = 0;
    std::vector<float> v;
    Plane(int w_, int h_) : w(w_), h(h_), v(std::size_t(w_) * std::size_t(h_), 0.0f) {}
    float& at(int x, int y) { return v[std::size_t(y) * std::size_t(w) + std::size_t(x)]; }
    float at(int x, int y) const { return v[std::size_t(y) * std::size_t(w) + std::size_t(x)]; }
};

// ---- colour spaces (D65) ----

float srgb_decode(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

glm::vec3 linear_to_xyz(glm::vec3 c) {
    return {(10135552.0f / 24577794.0f) * c.x + (8788810.0f / 24577794.0f) * c.y + (4435075.0f / 24577794.0f) * c.z,
            (2613072.0f / 12288897.0f) * c.x + (8788810.0f / 12288897.0f) * c.y + (887015.0f / 12288897.0f) * c.z,
            (1425312.0f / 73733382.0f) * c.x + (8788810.0f / 73733382.0f) * c.y + (70074185.0f / 73733382.0f) * c.z};
}

glm::vec3 xyz_to_linear(glm::vec3 c) {
    return {3.241003275f * c.x - 1.537398934f * c.y - 0.498615861f * c.z,
            -0.969224334f * c.x + 1.875930071f * c.y + 0.041554224f * c.z,
            0.055639423f * c.x - 0.204011202f * c.y + 1.057148933f * c.z};
}

constexpr glm::vec3 white{0.950428545f, 1.0f, 1.088900371f};          // D65 reference white, XYZ
constexpr glm::vec3 inv_white{1.052156925f, 1.0f, 0.918357670f};

glm::vec3 xyz_to_ycxcz(glm::vec3 xyz) {
    xyz *= inv_white;
    return {116.0f * xyz.y - 16.0f, 500.0f * (xyz.x - xyz.y), 200.0f * (xyz.y - xyz.z)};
}

glm::vec3 ycxcz_to_xyz(glm::vec3 c) {
    const float y = (c.x + 16.0f) / 116.0f;
    return glm::vec3(y + c.y / 500.0f, y, y - c.z / 200.0f) * white;
}

float lab_f(float t) {
    constexpr float d = 6.0f / 29.0f;
    return t > d * d * d ? std::pow(t, 1.0f / 3.0f) : t / (3.0f * d * d) + 4.0f / 29.0f;
}

glm::vec3 xyz_to_lab(glm::vec3 xyz) {
    xyz *= inv_white;
    const float fx = lab_f(xyz.x), fy = lab_f(xyz.y), fz = lab_f(xyz.z);
    return {116.0f * fy - 16.0f, 500.0f * (fx - fy), 200.0f * (fy - fz)};
}

// Hunt effect: chroma scaled by lightness, 0.01 L a and 0.01 L b.
glm::vec3 hunt(glm::vec3 lab) { return {lab.x, 0.01f * lab.x * lab.y, 0.01f * lab.x * lab.z}; }

// HyAB: city-block distance in L plus Euclidean distance in (a, b).
float hyab(glm::vec3 p, glm::vec3 q) {
    return std::abs(p.x - q.x) + std::sqrt((p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z));
}

// The largest colour difference: pure green against pure blue, Hunt-adjusted, to the power q_c.
float max_colour_distance() {
    const glm::vec3 g = hunt(xyz_to_lab(linear_to_xyz({0.0f, 1.0f, 0.0f})));
    const glm::vec3 b = hunt(xyz_to_lab(linear_to_xyz({0.0f, 0.0f, 1.0f})));
    return std::pow(hyab(g, b), gqc);
}

// ---- separable filtering, borders clamped to the edge ----

using Kernel = std::vector<float>;  // 2r + 1 taps, centre at r

Plane filter_x(const Plane& in, const Kernel& k) {
    Plane out(in.w, in.h);
    const int r = int(k.size() / 2);
    for (int y = 0; y < in.h; ++y)
        for (int x = 0; x < in.w; ++x) {
            float s = 0.0f;
            for (int i = -r; i <= r; ++i) s += k[std::size_t(i + r)] * in.at(std::clamp(x + i, 0, in.w - 1), y);
            out.at(x, y) = s;
        }
    return out;
}

Plane filter_y(const Plane& in, const Kernel& k) {
    Plane out(in.w, in.h);
    const int r = int(k.size() / 2);
    for (int y = 0; y < in.h; ++y)
        for (int x = 0; x < in.w; ++x) {
            float s = 0.0f;
            for (int i = -r; i <= r; ++i) s += k[std::size_t(i + r)] * in.at(x, std::clamp(y + i, 0, in.h - 1));
            out.at(x, y) = s;
        }
    return out;
}

Plane filter_xy(const Plane& in, const Kernel& kx, const Kernel& ky) { return filter_y(filter_x(in, kx), ky); }

// ---- the colour pipeline ----

int spatial_radius(float ppd) {
    const float b_max = std::max({b1.x, b1.y, b1.z, b2_cz});
    return int(std::ceil(3.0f * std::sqrt(b_max / (2.0f * pi * pi)) * ppd));
}

// One 1D factor sqrt(a sqrt(pi / b)) exp(-pi^2 x^2 / b) of a 2D Gaussian term, x = (i - r) / ppd degrees.
Kernel gaussian_term(float a, float b, float ppd, int r) {
    Kernel k(std::size_t(2 * r + 1));
    for (int i = -r; i <= r; ++i) {
        const float x = float(i) / ppd;
        k[std::size_t(i + r)] = std::sqrt(a * std::sqrt(pi / b)) * std::exp(-pi * pi * x * x / b);
    }
    return k;
}

float sum(const Kernel& k) {
    float s = 0.0f;
    for (float v : k) s += v;
    return s;
}

void scale(Kernel& k, float f) {
    for (float& v : k) v *= f;
}

// The three channels of an image in YCxCz, from display-encoded sRGB.
std::vector<Plane> to_ycxcz(const Image& srgb) {
    std::vector<Plane> p(3, Plane(srgb.width, srgb.height));
    for (int y = 0; y < srgb.height; ++y)
        for (int x = 0; x < srgb.width; ++x) {
            const glm::vec4& c = srgb.at(x, y);
            const glm::vec3 lin(srgb_decode(c.r), srgb_decode(c.g), srgb_decode(c.b));
            const glm::vec3 v = xyz_to_ycxcz(linear_to_xyz(lin));
            for (int ch = 0; ch < 3; ++ch) p[std::size_t(ch)].at(x, y) = v[ch];
        }
    return p;
}

// The channels filtered by the contrast-sensitivity functions, each 2D kernel normalised to sum 1 (for Cz,
// the sum of the two separable terms, normalised together).
std::vector<Plane> spatial_filter(const std::vector<Plane>& ycxcz, float ppd) {
    const int r = spatial_radius(ppd);
    std::vector<Plane> out;
    for (int ch = 0; ch < 2; ++ch) {
        Kernel k = gaussian_term(a1[ch], b1[ch], ppd, r);
        scale(k, 1.0f / sum(k));
        out.push_back(filter_xy(ycxcz[std::size_t(ch)], k, k));
    }
    Kernel k1 = gaussian_term(a1.z, b1.z, ppd, r), k2 = gaussian_term(a2_cz, b2_cz, ppd, r);
    const float norm = 1.0f / std::sqrt(sum(k1) * sum(k1) + sum(k2) * sum(k2));
    scale(k1, norm), scale(k2, norm);
    Plane cz = filter_xy(ycxcz[2], k1, k1);
    const Plane cz2 = filter_xy(ycxcz[2], k2, k2);
    for (std::size_t i = 0; i < cz.v.size(); ++i) cz.v[i] += cz2.v[i];
    out.push_back(std::move(cz));
    return out;
}

// A filtered YCxCz pixel back to linear RGB, clamped to [0, 1], then to Hunt-adjusted CIELab.
glm::vec3 perceptual(const std::vector<Plane>& f, std::size_t i) {
    const glm::vec3 rgb = glm::clamp(xyz_to_linear(ycxcz_to_xyz({f[0].v[i], f[1].v[i], f[2].v[i]})), 0.0f, 1.0f);
    return hunt(xyz_to_lab(linear_to_xyz(rgb)));
}

// HyAB^q_c remapped to [0, 1]: [0, p_c c_max) to [0, p_t), the rest linearly to [p_t, 1].
float remap_colour(float d, float cmax) {
    const float pccmax = gpc * cmax;
    if (d < pccmax) return d * gpt / pccmax;
    return gpt + (d - pccmax) / (cmax - pccmax) * (1.0f - gpt);
}

std::vector<float> colour_difference(const std::vector<Plane>& ref, const std::vector<Plane>& test, float ppd) {
    const std::vector<Plane> fr = spatial_filter(ref, ppd), ft = spatial_filter(test, ppd);
    const float cmax = max_colour_distance();
    std::vector<float> d(fr[0].v.size());
    for (std::size_t i = 0; i < d.size(); ++i)
        d[i] = remap_colour(std::pow(hyab(perceptual(fr, i), perceptual(ft, i)), gqc), cmax);
    return d;
}

// ---- the feature pipeline ----

// Gaussian g, first derivative dg = -x g and second ddg = (x^2 / s^2 - 1) g, s = w ppd / 2 pixels; g sums to 1,
// the positive and the negative taps of dg and ddg to +1 and -1.
struct FeatureKernels {
    Kernel g, dg, ddg;
};

void normalise_signed(Kernel& k) {
    float pos = 0.0f, neg = 0.0f;
    for (float v : k) (v > 0.0f ? pos : neg) += std::abs(v);
    for (float& v : k) v /= (v > 0.0f ? pos : neg);
}

FeatureKernels feature_kernels(float ppd) {
    const float s = 0.5f * gw * ppd;
    const int r = int(std::ceil(3.0f * s));
    FeatureKernels f{Kernel(std::size_t(2 * r + 1)), Kernel(std::size_t(2 * r + 1)), Kernel(std::size_t(2 * r + 1))};
    for (int i = -r; i <= r; ++i) {
        const float x = float(i), g = std::exp(-(x * x) / (2.0f * s * s));
        f.g[std::size_t(i + r)] = g;
        f.dg[std::size_t(i + r)] = -x * g;
        f.ddg[std::size_t(i + r)] = (x * x / (s * s) - 1.0f) * g;
    }
    scale(f.g, 1.0f / sum(f.g));
    normalise_signed(f.dg);
    normalise_signed(f.ddg);
    return f;
}

// Edge and point strength per pixel of the achromatic channel normalised to [0, 1], (Y + 16) / 116.
struct Features {
    Plane edge, point;
};

Features features(const Plane& y_channel, const FeatureKernels& k) {
    Plane yn = y_channel;
    for (float& v : yn.v) v = (v + 16.0f) / 116.0f;
    const Plane ex = filter_xy(yn, k.dg, k.g), ey = filter_xy(yn, k.g, k.dg);
    const Plane px = filter_xy(yn, k.ddg, k.g), py = filter_xy(yn, k.g, k.ddg);
    Features f{Plane(yn.w, yn.h), Plane(yn.w, yn.h)};
    for (std::size_t i = 0; i < yn.v.size(); ++i) {
        f.edge.v[i] = std::sqrt(ex.v[i] * ex.v[i] + ey.v[i] * ey.v[i]);
        f.point.v[i] = std::sqrt(px.v[i] * px.v[i] + py.v[i] * py.v[i]);
    }
    return f;
}

std::vector<float> feature_difference(const Plane& ref_y, const Plane& test_y, float ppd) {
    const FeatureKernels k = feature_kernels(ppd);
    const Features fr = features(ref_y, k), ft = features(test_y, k);
    std::vector<float> d(fr.edge.v.size());
    for (std::size_t i = 0; i < d.size(); ++i) {
        const float e = std::abs(fr.edge.v[i] - ft.edge.v[i]), p = std::abs(fr.point.v[i] - ft.point.v[i]);
        d[i] = std::pow(std::max(e, p) / std::sqrt(2.0f), gqf);
    }
    return d;
}

// The k-th value (0-based) of FLIP's weighted percentile on ascending `sorted` values summing to `total`.
double weighted_percentile(const std::vector<float>& sorted, double total, double p) {
    double running = 0.0;
    for (float v : sorted) {
        running += v;
        if (running > p * total) return v;
    }
    return 0.0;
}

const float magma_srgb[256 * 3] = {
#include "compare/magma_table.inc"
};

} // namespace

float flip_ppd(float distance_m, float resolution_x, float monitor_width_m) {
    return distance_m * (resolution_x / monitor_width_m) * (pi / 180.0f);
}

std::vector<float> flip_error_map(const Image& reference, const Image& test, float ppd) {
    check_same_size(reference, test);
    RT_CHECK(ppd > 0.0f);
    const std::vector<Plane> ref = to_ycxcz(reference), tst = to_ycxcz(test);
    std::vector<float> e = colour_difference(ref, tst, ppd);
    const std::vector<float> f = feature_difference(ref[0], tst[0], ppd);
    for (std::size_t i = 0; i < e.size(); ++i) e[i] = std::pow(e[i], 1.0f - f[i]);
    return e;
}

FlipStats flip_stats(const std::vector<float>& error, const float* mask) {
    std::vector<float> v;
    v.reserve(error.size());
    for (std::size_t i = 0; i < error.size(); ++i)
        if (!mask || mask[i] > 0.5f) v.push_back(error[i]);
    FlipStats s;
    s.pixels = v.size();
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    double total = 0.0;
    for (float x : v) total += x;
    s.mean = total / double(v.size());
    s.min = v.front(), s.max = v.back();
    s.q1 = weighted_percentile(v, total, 0.25);
    s.weighted_median = weighted_percentile(v, total, 0.5);
    s.q3 = weighted_percentile(v, total, 0.75);
    return s;
}

Image flip_magma(const std::vector<float>& error, int width, int height) {
    RT_CHECK(error.size() == std::size_t(width) * std::size_t(height));
    Image out(width, height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (std::size_t i = 0; i < error.size(); ++i) {
        const float e = std::isfinite(error[i]) ? std::clamp(error[i], 0.0f, 1.0f) : 1.0f;
        const std::size_t k = std::size_t(e * 255.0f + 0.5f) * 3;
        out.rgba[i] = glm::vec4(srgb_to_linear(magma_srgb[k]), srgb_to_linear(magma_srgb[k + 1]),
                                srgb_to_linear(magma_srgb[k + 2]), 1.0f);
    }
    return out;
}

namespace {

template <typename Encode>
Image encoded_copy(const Image& in, Encode encode) {
    Image out(in.width, in.height);
    for (std::size_t i = 0; i < in.rgba.size(); ++i)
        for (int c = 0; c < 4; ++c) {
            const float v = in.rgba[i][c];
            out.rgba[i][c] = c == 3 ? v : encode(std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f));
        }
    return out;
}

} // namespace

Image display_encoded(const Image& linear) {
    return encoded_copy(linear, [](float v) { return linear_to_srgb(v); });
}

Image display_encoded_as_stored(const Image& encoded) {
    return encoded_copy(encoded, [](float v) { return v; });
}

} // namespace rt
