// Rasterization: edge functions with the top-left fill rule, traversal in 2x2 pixel quads, depth test.
//
// Edge i of a triangle runs from p[i+1] to p[i+2] (opposite vertex i); its edge function E_i at a pixel centre
// is twice the area of (p[i+1], p[i+2], centre), exact in 64-bit integers, and >= 0 inside (area > 0).
// Top-left rule (D3D/GL): a centre exactly on an edge is covered only when the edge is a top edge (horizontal,
// interior below) or a left edge (interior to its right), so a centre on an edge shared by two triangles
// belongs to exactly one of them. Screen-space barycentrics are b_i = E_i / area.
#pragma once

#include "raster/assembly.h"
#include "raster/setup.h"

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace rt::raster {

// The edge functions of a triangle at the centre of one pixel, and how they change per pixel step.
struct EdgeEquations {
    std::int64_t e[3] = {0, 0, 0};     // E_i at the centre of the pixel given to edge_equations
    std::int64_t dx[3] = {0, 0, 0};    // change of E_i for one pixel step in x
    std::int64_t dy[3] = {0, 0, 0};    // change of E_i for one pixel step in y (down)
    std::int64_t bias[3] = {0, 0, 0};  // 0 for a top or left edge, 1 otherwise: covered when E_i >= bias_i
};

EdgeEquations edge_equations(const RasterTri& t, int x, int y);

// Just the raw edge functions E_i at the centre of pixel (x, y).
void edge_values(const RasterTri& t, int x, int y, std::int64_t (&e)[3]);

// Whether edge (a -> b) of a triangle with area > 0 is a top or a left edge (y down).
bool is_top_left(const WindowVertex& a, const WindowVertex& b);

inline bool covered(const EdgeEquations& eq, const std::int64_t (&e)[3]) {
    return e[0] >= eq.bias[0] && e[1] >= eq.bias[1] && e[2] >= eq.bias[2];
}

// Visits the pixels of the 2x2 quad at (qx, qy) that lie in `rect` and whose centres are covered; e00 holds the
// edge functions at the quad's top-left centre.
template <class Visit>
void visit_quad(const EdgeEquations& eq, const std::int64_t (&e00)[3], int qx, int qy, const PixelRect& rect,
                Visit& visit) {
    for (int k = 0; k < 4; ++k) {
        int sx = k & 1, sy = k >> 1, x = qx + sx, y = qy + sy;
        if (x < rect.x0 || x > rect.x1 || y < rect.y0 || y > rect.y1) continue;
        std::int64_t e[3];
        for (int i = 0; i < 3; ++i) e[i] = e00[i] + sx * eq.dx[i] + sy * eq.dy[i];
        if (covered(eq, e)) visit(x, y, e);
    }
}

// Calls visit(x, y, e) for each pixel of `rect` whose centre the triangle covers, visiting 2x2 quads (aligned
// to even pixel coordinates) row by row; e holds the raw edge functions E_i at that centre.
template <class Visit> void for_each_covered_pixel(const RasterTri& t, const PixelRect& rect, Visit&& visit) {
    int qx0 = rect.x0 & ~1, qy0 = rect.y0 & ~1;
    EdgeEquations eq = edge_equations(t, qx0, qy0);
    std::int64_t row[3] = {eq.e[0], eq.e[1], eq.e[2]};
    for (int qy = qy0; qy <= rect.y1; qy += 2) {
        std::int64_t e[3] = {row[0], row[1], row[2]};
        for (int qx = qx0; qx <= rect.x1; qx += 2) {
            visit_quad(eq, e, qx, qy, rect, visit);
            for (int i = 0; i < 3; ++i) e[i] += 2 * eq.dx[i];
        }
        for (int i = 0; i < 3; ++i) row[i] += 2 * eq.dy[i];
    }
}

// z_ndc at a point with edge functions e: interpolated affinely in screen space, which is exact for depth.
float depth_at(const RasterTri& t, const std::int64_t (&e)[3]);

// Per pixel of a rectangle of the image (a tile, or the whole image): z_ndc of the nearest surface and its
// triangle.
struct VisibilityBuffer {
    static constexpr TriangleId none = std::numeric_limits<TriangleId>::max();
    PixelRect rect;                    // the pixels held
    int width = 0;                     // rect's width
    std::vector<float> depth;          // cleared to +infinity
    std::vector<TriangleId> triangle;  // cleared to `none`; empty for a depth-only buffer

    VisibilityBuffer() = default;
    explicit VisibilityBuffer(const PixelRect& r, bool triangles = true) { reset(r, triangles); }
    // Holds `r`, cleared (reuses the memory); without triangles, only depth is kept.
    void reset(const PixelRect& r, bool triangles = true);
    std::size_t index(int x, int y) const {
        return std::size_t(y - rect.y0) * std::size_t(width) + std::size_t(x - rect.x0);
    }
};

// Rasterizes the triangles `ids` (in this order) inside `rect` (within vis.rect), keeping the nearest fragment
// per pixel (depth test "less": of equal depths the first submitted stays). Returns the number of covered pixel
// centres.
std::uint64_t rasterize_tile(const Geometry& geometry, std::span<const TriangleId> ids, const PixelRect& rect,
                             VisibilityBuffer& vis);

} // namespace rt::raster
