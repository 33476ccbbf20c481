#include "compare/ssim.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rt {
namespace {

constexpr double k1 = 0.01, k2 = 0.03, sigma = 1.5;
constexpr int radius = 5;  // int(3.5 sigma + 0.5), scipy's truncate = 3.5

using Plane = std::vector<double>;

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

// Separable Gaussian blur of a w x h plane.
Plane blur(const Plane& in, int w, int h) {
    static const std::vector<double> k = gaussian_weights();
    Plane tmp(in.size()), out(in.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double s = 0.0;
            for (int i = -radius; i <= radius; ++i) s += k[std::size_t(i + radius)] * in[std::size_t(y * w + reflect(x + i, w))];
            tmp[std::size_t(y * w + x)] = s;
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double s = 0.0;
            for (int i = -radius; i <= radius; ++i) s += k[std::size_t(i + radius)] * tmp[std::size_t(reflect(y + i, h) * w + x)];
            out[std::size_t(y * w + x)] = s;
        }
    return out;
}

Plane channel(const Image& img, int c) {
    Plane p(img.pixel_count());
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = double(img.rgba[i][c]);
    return p;
}

Plane product(const Plane& a, const Plane& b) {
    Plane p(a.size());
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = a[i] * b[i];
    return p;
}

// One channel's SSIM map, eq. (13) of the paper with local statistics from the Gaussian window.
Plane channel_ssim(const Plane& x, const Plane& y, int w, int h) {
    const double c1 = k1 * k1, c2 = k2 * k2;  // data range 1
    const Plane ux = blur(x, w, h), uy = blur(y, w, h);
    const Plane uxx = blur(product(x, x), w, h), uyy = blur(product(y, y), w, h), uxy = blur(product(x, y), w, h);
    Plane s(x.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double vx = uxx[i] - ux[i] * ux[i], vy = uyy[i] - uy[i] * uy[i], vxy = uxy[i] - ux[i] * uy[i];
        s[i] = ((2 * ux[i] * uy[i] + c1) * (2 * vxy + c2)) / ((ux[i] * ux[i] + uy[i] * uy[i] + c1) * (vx + vy + c2));
    }
    return s;
}

} // namespace

std::vector<float> ssim_map(const Image& reference, const Image& test) {
    check_same_size(reference, test);
    const int w = reference.width, h = reference.height;
    std::vector<double> acc(reference.pixel_count(), 0.0);
    for (int c = 0; c < 3; ++c) {
        const Plane s = channel_ssim(channel(reference, c), channel(test, c), w, h);
        for (std::size_t i = 0; i < acc.size(); ++i) acc[i] += s[i] / 3.0;
    }
    return std::vector<float>(acc.begin(), acc.end());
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
