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

std::uint64_t rasterize_tile(const Geometry& geometry, std::span<const TriangleId> ids, const PixelRect& rect,
                             VisibilityBuffer& vis) {
    std::uint64_t fragments = 0;
    bool triangles = !vis.triangle.empty();
    for (TriangleId id : ids) {
        RasterTri t = geometry.triangle(id);
        PixelRect r = intersect(t.bounds, rect);
        if (r.empty()) continue;
        for_each_covered_pixel(t, r, [&](int x, int y, const std::int64_t (&e)[3]) {
            ++fragments;
            float z = depth_at(t, e);
            std::size_t i = vis.index(x, y);
            if (z < vis.depth[i]) {  // false for NaN: never written
                vis.depth[i] = z;
                if (triangles) vis.triangle[i] = id;
            }
        });
    }
    return fragments;
}

} // namespace rt::raster
