#include "compare/flip.h"

#include "core/error.h"
#include "compare/row_filter.h"
#include "core/image_io.h"

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace rt {
namespace {

constexpr float pi = 3.14159265358979f;

// The constants of the paper (section 4): colour exponent q_c, cut-off p_c, p_t, feature width w, exponent q_f.
constexpr float gqc = 0.7f, gpc = 0.4f, gpt = 0.95f, gw = 0.082f, gqf = 0.5f;

// Contrast-sensitivity filters, one per YCxCz channel, as sums of Gaussians a sqrt(pi / b) exp(-pi^2 x^2 / b)
// (x in degrees); only the blue-yellow channel Cz has a second term.
constexpr glm::vec3 a1{1.0f, 1.0f, 34.1f}, b1{0.0047f, 0.0053f, 0.04f};
constexpr float a2_cz = 13.5f, b2_cz = 0.025f;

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

using Kernel = std::vector<float>;  // 2r + 1 taps, centre at r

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

// The contrast-sensitivity kernels, each 2D kernel normalised to sum 1 (for Cz, the sum of the two separable
// terms, normalised together).
struct ColourKernels {
    Kernel y, cx, cz1, cz2;
};

ColourKernels colour_kernels(float ppd) {
    const int r = spatial_radius(ppd);
    ColourKernels c{gaussian_term(a1.x, b1.x, ppd, r), gaussian_term(a1.y, b1.y, ppd, r),
                    gaussian_term(a1.z, b1.z, ppd, r), gaussian_term(a2_cz, b2_cz, ppd, r)};
    scale(c.y, 1.0f / sum(c.y));
    scale(c.cx, 1.0f / sum(c.cx));
    const float norm = 1.0f / std::sqrt(sum(c.cz1) * sum(c.cz1) + sum(c.cz2) * sum(c.cz2));
    scale(c.cz1, norm), scale(c.cz2, norm);
    return c;
}

// A filtered YCxCz pixel back to linear RGB, clamped to [0, 1], then to Hunt-adjusted CIELab.
glm::vec3 perceptual(glm::vec3 ycxcz) {
    const glm::vec3 rgb = glm::clamp(xyz_to_linear(ycxcz_to_xyz(ycxcz)), 0.0f, 1.0f);
    return hunt(xyz_to_lab(linear_to_xyz(rgb)));
}

// HyAB^q_c remapped to [0, 1]: [0, p_c c_max) to [0, p_t), the rest linearly to [p_t, 1].
float remap_colour(float d, float cmax) {
    const float pccmax = gpc * cmax;
    if (d < pccmax) return d * gpt / pccmax;
    return gpt + (d - pccmax) / (cmax - pccmax) * (1.0f - gpt);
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

// ---- both pipelines, one band of rows at a time ----
//
// Every filter is separable: a horizontal pass per source row into a ring of rows, then a vertical pass per
// output row over the ring. Each output is the same sum in the same order as a direct 2D filter would make it.

// The horizontal passes kept per source row: the colour channels under their kernels, and the normalised
// achromatic channel under the feature kernels g, dg and ddg.
enum Pass { pass_y, pass_cx, pass_cz1, pass_cz2, pass_g, pass_dg, pass_ddg, pass_count };

struct FlipFilters {
    ColourKernels colour;
    FeatureKernels feature;
    int radius = 0;  // the larger kernel radius: rows kept either side of an output row
};

FlipFilters flip_filters(float ppd) {
    FlipFilters f{colour_kernels(ppd), feature_kernels(ppd), 0};
    f.radius = int(std::max(f.colour.y.size(), f.feature.g.size()) / 2);
    return f;
}

// srgb_decode of 8-bit values, remembered: one entry per code, keyed by the exact float bits (a value that
// is not what the entry holds is decoded and replaces it).
class DecodeMemo {
public:
    DecodeMemo() { key_.fill(0xffffffffu); }  // a NaN's bits: never a value in [0, 1]

    float operator()(float c) {
        if (!(c >= 0.0f && c <= 1.0f)) return srgb_decode(c);
        const std::size_t k = std::size_t(c * 255.0f + 0.5f);
        const std::uint32_t bits = std::bit_cast<std::uint32_t>(c);
        if (key_[k] != bits) key_[k] = bits, value_[k] = srgb_decode(c);
        return value_[k];
    }

private:
    std::array<std::uint32_t, 256> key_;
    std::array<float, 256> value_{};
};

// How an input's R, G, B are stored: sRGB-encoded (decoded first) or linear already.
enum class FlipInput { srgb, linear };

// The horizontal passes of one image over the ring of 2 radius + 1 source rows (slot: row modulo the size).
class RowRing {
public:
    RowRing(const Image& img, FlipInput input, const FlipFilters& f)
        : img_(img), input_(input), f_(f), size_(2 * f.radius + 1), w_(img.width),
          rows_(std::size_t(pass_count) * std::size_t(size_) * std::size_t(w_)) {}

    const float* row(int pass, int y) const { return rows_.data() + slot(pass, y); }

    // Fills the slots of source row y: YCxCz, then each horizontal pass, borders clamped to the edge.
    void compute(int y) {
        ycxcz_row(y);
        const int r = f_.radius;
        pad_row(cy_.data(), w_, r, clamp_to_edge, padded_);
        filter_padded_row(padded_, r, f_.colour.y, rows_.data() + slot(pass_y, y), w_);
        pad_row(cx_.data(), w_, r, clamp_to_edge, padded_);
        filter_padded_row(padded_, r, f_.colour.cx, rows_.data() + slot(pass_cx, y), w_);
        pad_row(cz_.data(), w_, r, clamp_to_edge, padded_);
        filter_padded_row(padded_, r, f_.colour.cz1, rows_.data() + slot(pass_cz1, y), w_);
        filter_padded_row(padded_, r, f_.colour.cz2, rows_.data() + slot(pass_cz2, y), w_);
        pad_row(yn_.data(), w_, r, clamp_to_edge, padded_);
        filter_padded_row(padded_, r, f_.feature.g, rows_.data() + slot(pass_g, y), w_);
        filter_padded_row(padded_, r, f_.feature.dg, rows_.data() + slot(pass_dg, y), w_);
        filter_padded_row(padded_, r, f_.feature.ddg, rows_.data() + slot(pass_ddg, y), w_);
    }

private:
    std::size_t slot(int pass, int y) const {
        return (std::size_t(pass) * std::size_t(size_) + std::size_t(y % size_)) * std::size_t(w_);
    }

    // Row y in YCxCz, and its achromatic channel normalised to [0, 1], (Y + 16) / 116.
    void ycxcz_row(int y) {
        cy_.resize(std::size_t(w_)), cx_.resize(std::size_t(w_)), cz_.resize(std::size_t(w_)), yn_.resize(std::size_t(w_));
        for (int x = 0; x < w_; ++x) {
            const glm::vec4& c = img_.at(x, y);
            const glm::vec3 rgb = input_ == FlipInput::srgb ? glm::vec3(decode_(c.r), decode_(c.g), decode_(c.b))
                                                            : glm::vec3(c.r, c.g, c.b);
            const glm::vec3 v = xyz_to_ycxcz(linear_to_xyz(rgb));
            const std::size_t i = std::size_t(x);
            cy_[i] = v.x, cx_[i] = v.y, cz_[i] = v.z, yn_[i] = (v.x + 16.0f) / 116.0f;
        }
    }

    const Image& img_;
    FlipInput input_;
    const FlipFilters& f_;
    int size_, w_;
    std::vector<float> rows_;
    std::vector<float> cy_, cx_, cz_, yn_, padded_;
    DecodeMemo decode_;
};

// The vertical passes of one image at output row y: the filtered colour channels and the feature responses.
struct FilteredRow {
    std::vector<float> y, cx, cz, cz2, ex, ey, px, py;
};

void vertical(const RowRing& ring, int pass, const Kernel& k, int y, int h, std::vector<float>& out, int w) {
    const int r = int(k.size() / 2);
    const float* src[64];
    RT_CHECK(k.size() <= 64);
    for (int t = 0; t < int(k.size()); ++t) src[t] = ring.row(pass, clamp_to_edge(y + t - r, h));
    out.resize(std::size_t(w));
    weighted_rows(src, k.data(), int(k.size()), out.data(), w);
}

void filtered_row(const RowRing& ring, const FlipFilters& f, int y, int h, int w, FilteredRow& o) {
    vertical(ring, pass_y, f.colour.y, y, h, o.y, w);
    vertical(ring, pass_cx, f.colour.cx, y, h, o.cx, w);
    vertical(ring, pass_cz1, f.colour.cz1, y, h, o.cz, w);
    vertical(ring, pass_cz2, f.colour.cz2, y, h, o.cz2, w);
    for (int x = 0; x < w; ++x) o.cz[std::size_t(x)] += o.cz2[std::size_t(x)];
    vertical(ring, pass_dg, f.feature.g, y, h, o.ex, w);
    vertical(ring, pass_g, f.feature.dg, y, h, o.ey, w);
    vertical(ring, pass_ddg, f.feature.g, y, h, o.px, w);
    vertical(ring, pass_g, f.feature.ddg, y, h, o.py, w);
}

// Colour difference: HyAB of the two perceptual pixels to the power q_c, remapped.
float colour_difference(const FilteredRow& r, const FilteredRow& t, std::size_t x, float cmax) {
    const glm::vec3 pr = perceptual({r.y[x], r.cx[x], r.cz[x]}), pt = perceptual({t.y[x], t.cx[x], t.cz[x]});
    return remap_colour(std::pow(hyab(pr, pt), gqc), cmax);
}

// Feature difference: the larger of the edge and point strength differences, normalised, to the power q_f.
float feature_difference(const FilteredRow& r, const FilteredRow& t, std::size_t x) {
    const float er = std::sqrt(r.ex[x] * r.ex[x] + r.ey[x] * r.ey[x]), et = std::sqrt(t.ex[x] * t.ex[x] + t.ey[x] * t.ey[x]);
    const float pr = std::sqrt(r.px[x] * r.px[x] + r.py[x] * r.py[x]), pt = std::sqrt(t.px[x] * t.px[x] + t.py[x] * t.py[x]);
    return std::pow(std::max(std::abs(er - et), std::abs(pr - pt)) / std::sqrt(2.0f), gqf);
}

// The error of rows [y0, y1), colour^(1 - feature) per pixel, into e (row-major).
void flip_band(const Image& reference, const Image& test, FlipInput input, const FlipFilters& f, int y0, int y1,
               float* e) {
    const int w = reference.width, h = reference.height;
    RowRing ring_r(reference, input, f), ring_t(test, input, f);
    FilteredRow fr, ft;
    const float cmax = max_colour_distance();
    for (int y = y0, next = std::max(0, y0 - f.radius); y < y1; ++y) {
        for (; next <= std::min(h - 1, y + f.radius); ++next) ring_r.compute(next), ring_t.compute(next);
        filtered_row(ring_r, f, y, h, w, fr);
        filtered_row(ring_t, f, y, h, w, ft);
        for (std::size_t x = 0; x < std::size_t(w); ++x)
            e[std::size_t(y) * std::size_t(w) + x] = std::pow(colour_difference(fr, ft, x, cmax), 1.0f - feature_difference(fr, ft, x));
    }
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

std::vector<float> error_map(const Image& reference, const Image& test, FlipInput input, float ppd) {
    check_same_size(reference, test);
    RT_CHECK(ppd > 0.0f);
    const FlipFilters f = flip_filters(ppd);
    std::vector<float> e(reference.pixel_count());
    constexpr int band_rows = 64;  // rows per task; the values do not depend on it
    tbb::parallel_for(tbb::blocked_range<int>(0, reference.height, band_rows),
                      [&](const tbb::blocked_range<int>& b) {
                          flip_band(reference, test, input, f, b.begin(), b.end(), e.data());
                      },
                      tbb::simple_partitioner());
    return e;
}

const float magma_srgb[256 * 3] = {
#include "compare/magma_table.inc"
};

} // namespace

float flip_ppd(float distance_m, float resolution_x, float monitor_width_m) {
    return distance_m * (resolution_x / monitor_width_m) * (pi / 180.0f);
}

std::vector<float> flip_error_map(const Image& reference, const Image& test, float ppd) {
    return error_map(reference, test, FlipInput::srgb, ppd);
}

std::vector<float> flip_error_map_linear(const Image& reference, const Image& test, float ppd) {
    return error_map(reference, test, FlipInput::linear, ppd);
}

FlipStats flip_stats(const std::vector<float>& error, const float* mask) {
    std::vector<float> v;
    v.reserve(error.size());
    for (std::size_t i = 0; i < error.size(); ++i)
        if (!mask || mask[i] > 0.5f) v.push_back(error[i]);
    FlipStats s;
    s.pixels = v.size();
    if (v.empty()) return s;
    tbb::parallel_sort(v.begin(), v.end());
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
    Image out;
    out.width = in.width, out.height = in.height;
    out.rgba = in.rgba;
    for (glm::vec4& p : out.rgba)
        for (int c = 0; c < 3; ++c) p[c] = encode(std::isnan(p[c]) ? 0.0f : std::clamp(p[c], 0.0f, 1.0f));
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
