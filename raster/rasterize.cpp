#include "raster/rasterize.h"

namespace rt::raster {

bool is_top_left(const WindowVertex& a, const WindowVertex& b) {
    std::int64_t dx = std::int64_t(b.x) - a.x, dy = std::int64_t(b.y) - a.y;
    return dy < 0 || (dy == 0 && dx > 0);
}

EdgeEquations edge_equations(const RasterTri& t, int x, int y) {
    EdgeEquations eq;
    std::int64_t cx = std::int64_t(x) * subpixel_one + subpixel_half;
    std::int64_t cy = std::int64_t(y) * subpixel_one + subpixel_half;
    for (int i = 0; i < 3; ++i) {
        const WindowVertex& a = t.p[(i + 1) % 3];
        const WindowVertex& b = t.p[(i + 2) % 3];
        eq.e[i] = edge_function(a, b, cx, cy);
        eq.dx[i] = -(std::int64_t(b.y) - a.y) * subpixel_one;
        eq.dy[i] = (std::int64_t(b.x) - a.x) * subpixel_one;
        eq.bias[i] = is_top_left(a, b) ? 0 : 1;
    }
    return eq;
}

void edge_values(const RasterTri& t, int x, int y, std::int64_t (&e)[3]) {
    std::int64_t cx = std::int64_t(x) * subpixel_one + subpixel_half;
    std::int64_t cy = std::int64_t(y) * subpixel_one + subpixel_half;
    for (int i = 0; i < 3; ++i) e[i] = edge_function(t.p[(i + 1) % 3], t.p[(i + 2) % 3], cx, cy);
}

float depth_at(const RasterTri& t, const std::int64_t (&e)[3]) {
    double z = double(e[0]) * t.p[0].z + double(e[1]) * t.p[1].z + double(e[2]) * t.p[2].z;
    return float(z / double(t.area));
}

void VisibilityBuffer::reset(const PixelRect& r, bool triangles) {
    rect = r;
    width = r.empty() ? 0 : r.x1 - r.x0 + 1;
    std::size_t n = r.empty() ? 0 : std::size_t(width) * std::size_t(r.y1 - r.y0 + 1);
    depth.assign(n, std::numeric_limits<float>::infinity());
    triangle.assign(triangles ? n : 0, none);
}

namespace {

// One triangle inside r (within vis.rect), a row at a time. The edge functions are integers below 2^50 (setup.h
// bounds the fixed-point coordinates to 2^24), so in double they and every step of them are exact: E_i at
// pixel k of a row is row_i + k * dx_i, computed per pixel independently, and the coverage test E_i >= bias_i
// and depth_at's arithmetic give the same results as the quad traversal in 64-bit integers. Each pixel's lanes
// are independent, so the compiler vectorises the row.
template <bool with_ids>
std::uint64_t rasterize_triangle(const RasterTri& t, TriangleId id, const PixelRect& r, VisibilityBuffer& vis) {
    EdgeEquations eq = edge_equations(t, r.x0, r.y0);
    const double z0 = t.p[0].z, z1 = t.p[1].z, z2 = t.p[2].z, area = double(t.area);
    const double dx0 = double(eq.dx[0]), dx1 = double(eq.dx[1]), dx2 = double(eq.dx[2]);
    const double b0 = double(eq.bias[0]), b1 = double(eq.bias[1]), b2 = double(eq.bias[2]);
    const int n = r.x1 - r.x0 + 1;
    std::uint64_t covered = 0;
    for (int y = r.y0; y <= r.y1; ++y) {
        std::int64_t dy = y - r.y0;
        const double r0 = double(eq.e[0] + dy * eq.dy[0]), r1 = double(eq.e[1] + dy * eq.dy[1]),
                     r2 = double(eq.e[2] + dy * eq.dy[2]);
        float* depth = vis.depth.data() + vis.index(r.x0, y);
        TriangleId* ids = with_ids ? vis.triangle.data() + vis.index(r.x0, y) : nullptr;
        for (int k = 0; k < n; ++k) {
            double e0 = r0 + double(k) * dx0, e1 = r1 + double(k) * dx1, e2 = r2 + double(k) * dx2;
            bool in = (e0 >= b0) & (e1 >= b1) & (e2 >= b2);  // & not &&: no branch in the loop
            float z = float((e0 * z0 + e1 * z1 + e2 * z2) / area);  // depth_at
            bool nearer = in & (z < depth[k]);                       // false for NaN: never written
            covered += in ? 1 : 0;
            depth[k] = nearer ? z : depth[k];
            if constexpr (with_ids) ids[k] = nearer ? id : ids[k];
        }
    }
    return covered;
}

template <bool with_ids>
std::uint64_t rasterize_all(const Geometry& geometry, std::span<const TriangleId> ids, const PixelRect& rect,
                            VisibilityBuffer& vis) {
    std::uint64_t fragments = 0;
    for (TriangleId id : ids) {
        RasterTri t = geometry.triangle(id);
        PixelRect r = intersect(t.bounds, rect);
        if (!r.empty()) fragments += rasterize_triangle<with_ids>(t, id, r, vis);
    }
    return fragments;
}

} // namespace

std::uint64_t rasterize_tile(const Geometry& geometry, std::span<const TriangleId> ids, const PixelRect& rect,
                             VisibilityBuffer& vis) {
    if (vis.triangle.empty()) return rasterize_all<false>(geometry, ids, rect, vis);
    return rasterize_all<true>(geometry, ids, rect, vis);
}

} // namespace rt::raster
