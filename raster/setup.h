// Triangle setup: the divide by w, the viewport transform, snapping to a fixed-point grid, orientation and the
// bounding box of the pixel centres a triangle may cover.
//
// Window space: x to the right, y DOWN from the top edge of the image (rows of core/image.h):
//   x_win = (ndc.x + 1) / 2 * W,   y_win = (1 - ndc.y) / 2 * H,
// so pixel (x, y) has its centre at (x + 0.5, y + 0.5), exactly as core/camera_rays.h says.
// Fixed point: window coordinates are snapped to 1/256 pixel and edge functions are evaluated in 64-bit
// integers, so they are exact: the fill rule decides every pixel centre on a shared edge consistently.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <optional>

namespace rt::raster {

constexpr int subpixel_bits = 8;
constexpr std::int64_t subpixel_one = std::int64_t(1) << subpixel_bits;  // one pixel in fixed point
constexpr std::int64_t subpixel_half = subpixel_one / 2;
constexpr int max_image_side = 1 << 15;  // keeps fixed-point products far inside 64 bits

// A vertex in window space: fixed-point x, y (1/256 pixel, y down) and z_ndc in [-1, 1].
struct WindowVertex {
    std::int32_t x = 0;
    std::int32_t y = 0;
    float z = 0.0f;
};

// Divide by w and viewport transform; nullopt when w <= 0 or the result is not finite. x and y are clamped to a
// guard band of the image (a no-op for clipped geometry but for rounding) so the fixed point never overflows.
std::optional<WindowVertex> to_window(const glm::vec4& clip, int width, int height);

// Inclusive range of pixels [x0, x1] x [y0, y1]; empty when x0 > x1 or y0 > y1.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    bool empty() const { return x0 > x1 || y0 > y1; }
    std::uint64_t pixels() const { return empty() ? 0 : std::uint64_t(x1 - x0 + 1) * std::uint64_t(y1 - y0 + 1); }
};

PixelRect intersect(const PixelRect& a, const PixelRect& b);

// A triangle ready to rasterize. Its vertices are ordered so that `area` > 0 (clockwise on screen, y down);
// `front_facing` says whether the original order was counter-clockwise as seen by the camera (GL's front).
struct RasterTri {
    WindowVertex p[3];
    std::uint32_t v[3] = {0, 0, 0};  // the corners' varyings, same order as p: a mesh vertex index, or
                                     // clipped_flag | index of a vertex made by clipping (assembly.h)
    std::int64_t area = 0;           // twice the signed area in fixed-point units^2, > 0
    PixelRect bounds;                // pixels whose centres may be covered, within the image
    std::int32_t mesh = 0;           // index into Scene::meshes
    bool front_facing = true;

    // Whether it can cover a pixel centre: non-zero area and a non-empty bounding box.
    bool rasterizable() const { return area > 0 && !bounds.empty(); }
};

// Twice the signed area of (a, b, c) in fixed point; > 0 when clockwise on screen (y down).
std::int64_t edge_function(const WindowVertex& a, const WindowVertex& b, std::int64_t px, std::int64_t py);

// Sets up the triangle with window vertices p[3] and varyings v[3]. A degenerate triangle has area == 0.
RasterTri setup_triangle(const WindowVertex (&p)[3], const std::uint32_t (&v)[3], int mesh, int width,
                         int height);

} // namespace rt::raster
