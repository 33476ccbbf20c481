#include "raster/setup.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace rt::raster {

namespace {

constexpr double guard_band_px = 64.0;  // beyond the image edges, for vertices a rounding error outside

std::int32_t snap(double window, int size) {
    double clamped = std::clamp(window, -guard_band_px, double(size) + guard_band_px);
    return std::int32_t(std::llround(clamped * double(subpixel_one)));
}

// floor(a / b) for b > 0.
std::int64_t floor_div(std::int64_t a, std::int64_t b) {
    std::int64_t q = a / b;
    return (a % b != 0 && a < 0) ? q - 1 : q;
}

// Pixels whose centres (i + 0.5) lie in [lo, hi] (fixed point), clamped to [0, size - 1].
std::pair<int, int> centre_range(std::int64_t lo, std::int64_t hi, int size) {
    std::int64_t first = -floor_div(-(lo - subpixel_half), subpixel_one);  // ceil
    std::int64_t last = floor_div(hi - subpixel_half, subpixel_one);
    return {int(std::max<std::int64_t>(first, 0)), int(std::min<std::int64_t>(last, size - 1))};
}

PixelRect centre_bounds(const WindowVertex (&p)[3], int width, int height) {
    auto [x0, x1] = centre_range(std::min({p[0].x, p[1].x, p[2].x}), std::max({p[0].x, p[1].x, p[2].x}), width);
    auto [y0, y1] = centre_range(std::min({p[0].y, p[1].y, p[2].y}), std::max({p[0].y, p[1].y, p[2].y}), height);
    return {x0, y0, x1, y1};
}

} // namespace

std::optional<WindowVertex> to_window(const glm::vec4& clip, int width, int height) {
    if (!(clip.w > 0.0f)) return std::nullopt;
    double inv_w = 1.0 / double(clip.w);
    double nx = double(clip.x) * inv_w, ny = double(clip.y) * inv_w, nz = double(clip.z) * inv_w;
    if (!std::isfinite(nx) || !std::isfinite(ny) || !std::isfinite(nz)) return std::nullopt;
    double wx = (nx + 1.0) * 0.5 * double(width);
    double wy = (1.0 - ny) * 0.5 * double(height);
    return WindowVertex{snap(wx, width), snap(wy, height), float(nz)};
}

PixelRect intersect(const PixelRect& a, const PixelRect& b) {
    return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

std::int64_t edge_function(const WindowVertex& a, const WindowVertex& b, std::int64_t px, std::int64_t py) {
    return (std::int64_t(b.x) - a.x) * (py - a.y) - (std::int64_t(b.y) - a.y) * (px - a.x);
}

RasterTri setup_triangle(const WindowVertex (&p)[3], const std::uint32_t (&v)[3], int mesh, int width,
                         int height) {
    std::int64_t area = edge_function(p[0], p[1], p[2].x, p[2].y);
    RasterTri t;
    // GL's counter-clockwise front face (y up) is clockwise with y down, i.e. area < 0 here.
    t.front_facing = area < 0;
    int i1 = area > 0 ? 1 : 2, i2 = area > 0 ? 2 : 1;
    t.p[0] = p[0], t.p[1] = p[i1], t.p[2] = p[i2];
    t.v[0] = v[0], t.v[1] = v[i1], t.v[2] = v[i2];
    t.area = area > 0 ? area : -area;
    t.mesh = mesh;
    t.bounds = centre_bounds(t.p, width, height);
    return t;
}

} // namespace rt::raster
