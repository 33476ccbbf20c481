#include "compare/ssim.h"

#include "compare/row_filter.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rt {
namespace {

constexpr double k1 = 0.01, k2 = 0.03, sigma = 1.5;
constexpr int radius = 5;  // int(3.5 sigma + 0.5), scipy's truncate = 3.5

std::vector<double> gaussian_weights() {
    std::vector<double> w(2 * radius + 1);
    double s = 0.0;
    for (int i = -radius; i <= radius; ++i) s += w[std::size_t(i + radius)] = std::exp(-0.5 * i * i / (sigma * sigma));
    for (double& v : w) v /= s;
    return w;
}

// scipy.ndimage's "reflect" border: d c b a | a b c d | d c b a.
int reflect(int i, int n) {
    while (i < 0 || i >= n) i = i < 0 ? -i - 1 : 2 * n - i - 1;
    return i;
}

// The five local statistics of one channel pair, each under the Gaussian window: means of x and y, of x^2,
// y^2 and x y.
enum Moment { mx, my, mxx, myy, mxy, moment_count };

// Horizontal blurs of the five products of one channel, over a ring of 2 radius + 1 source rows (slot: row
// modulo the size), borders reflected.
class MomentRing {
public:
    MomentRing(const Image& a, const Image& b, int c)
        : a_(a), b_(b), c_(c), w_(a.width), rows_(std::size_t(moment_count * size) * std::size_t(w_)) {}

    const double* row(int moment, int y) const { return rows_.data() + slot(moment, y); }

    void compute(int y) {
        static const std::vector<double> k = gaussian_weights();
        const std::size_t w = std::size_t(w_);
        in_.resize(moment_count * w);
        for (std::size_t x = 0; x < w; ++x) {
            const double p = double(a_.rgba[std::size_t(y) * w + x][c_]), q = double(b_.rgba[std::size_t(y) * w + x][c_]);
            in_[x] = p, in_[w + x] = q, in_[2 * w + x] = p * p, in_[3 * w + x] = q * q, in_[4 * w + x] = p * q;
        }
        for (int m = 0; m < moment_count; ++m) {
            pad_row(in_.data() + std::size_t(m) * w, w_, radius, reflect, padded_);
            filter_padded_row(padded_, radius, k, rows_.data() + slot(m, y), w_);
        }
    }

    static constexpr int size = 2 * radius + 1;

private:
    std::size_t slot(int moment, int y) const {
        return (std::size_t(moment) * std::size_t(size) + std::size_t(y % size)) * std::size_t(w_);
    }

    const Image& a_;
    const Image& b_;
    int c_, w_;
    std::vector<double> rows_, in_, padded_;
};

// The vertical blur of one moment at output row y.
void vertical(const MomentRing& ring, int moment, int y, int h, std::vector<double>& out, int w) {
    static const std::vector<double> k = gaussian_weights();
    const double* src[2 * radius + 1];
    for (int t = 0; t <= 2 * radius; ++t) src[t] = ring.row(moment, reflect(y + t - radius, h));
    out.resize(std::size_t(w));
    weighted_rows(src, k.data(), 2 * radius + 1, out.data(), w);
}

// Eq. (13) of the paper from the local statistics of one pixel.
double ssim_from_moments(double ux, double uy, double uxx, double uyy, double uxy) {
    const double c1 = k1 * k1, c2 = k2 * k2;  // data range 1
    const double vx = uxx - ux * ux, vy = uyy - uy * uy, vxy = uxy - ux * uy;
    return ((2 * ux * uy + c1) * (2 * vxy + c2)) / ((ux * ux + uy * uy + c1) * (vx + vy + c2));
}

// Adds channel c's SSIM / 3 of rows [y0, y1) to acc (the band's rows, row-major).
void add_channel_band(const Image& a, const Image& b, int c, int y0, int y1, std::vector<double>& acc) {
    const int w = a.width, h = a.height;
    MomentRing ring(a, b, c);
    std::vector<double> u[moment_count];
    for (int y = y0, next = std::max(0, y0 - radius); y < y1; ++y) {
        for (; next <= std::min(h - 1, y + radius); ++next) ring.compute(next);
        for (int m = 0; m < moment_count; ++m) vertical(ring, m, y, h, u[m], w);
        double* out = acc.data() + std::size_t(y - y0) * std::size_t(w);
        for (std::size_t x = 0; x < std::size_t(w); ++x)
            out[x] += ssim_from_moments(u[mx][x], u[my][x], u[mxx][x], u[myy][x], u[mxy][x]) / 3.0;
    }
}

} // namespace

std::vector<float> ssim_map(const Image& reference, const Image& test) {
    check_same_size(reference, test);
    const int w = reference.width;
    std::vector<float> map(reference.pixel_count());
    constexpr int band_rows = 64;  // rows per task; the values do not depend on it
    tbb::parallel_for(tbb::blocked_range<int>(0, reference.height, band_rows), [&](const tbb::blocked_range<int>& band) {
        std::vector<double> acc(std::size_t(band.size()) * std::size_t(w), 0.0);
        for (int c = 0; c < 3; ++c) add_channel_band(reference, test, c, band.begin(), band.end(), acc);
        std::copy(acc.begin(), acc.end(), map.begin() + std::ptrdiff_t(band.begin()) * w);
    }, tbb::simple_partitioner());
    return map;
}

double ssim_mean(const std::vector<float>& map, int width, int height, const float* mask) {
    const int bx = ssim_crop(width), by = ssim_crop(height);
    double sum = 0.0;
    std::size_t n = 0;
    for (int y = by; y < height - by; ++y)
        for (int x = bx; x < width - bx; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(width) + std::size_t(x);
            if (mask && !(mask[i] > 0.5f)) continue;
            sum += double(map[i]);
            ++n;
        }
    return n > 0 ? sum / double(n) : std::numeric_limits<double>::quiet_NaN();
}

Image ssim_image(const std::vector<float>& map, int width, int height) {
    Image out(width, height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (std::size_t i = 0; i < map.size(); ++i) {
        const float g = std::isfinite(map[i]) ? std::clamp(1.0f - map[i], 0.0f, 1.0f) : 1.0f;
        out.rgba[i] = glm::vec4(g, g, g, 1.0f);
    }
    return out;
}

} // namespace rt
