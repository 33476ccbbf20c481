// Varyings at a pixel (section 15.1, 13.3): screen-space barycentrics b_i = E_i / area, then either
//   perspective-correct: interpolate attr/w and 1/w linearly in screen space and divide, i.e. weights
//                        (b_i / w_i) / sum_j (b_j / w_j);
//   affine:              the screen-space barycentrics themselves (the chapter's warning: wrong under perspective).
// Texture derivatives come from 2x2 quads, as GPUs do: uv is evaluated at the four pixel centres of the quad
// with the triangle's interpolation equations, also at helper pixels outside the triangle.
#pragma once

#include "core/camera_rays.h"
#include "core/scene.h"
#include "raster/assembly.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <cstdint>

namespace rt::raster {

// The image's pixel grid (pixel centres at (x + 0.5, y + 0.5), core/camera_rays.h).
struct PixelGrid {
    int width = 0;
    int height = 0;
};

// What the per-pixel interpolation needs of a triangle, computed once per triangle: the corners' NDC (x, y) in
// double (the divide by w without the snap of setup), twice their signed area and its reciprocal, and 1/w per
// corner. The barycentrics multiply by 1 / area (one division per triangle, not three per pixel: a GPU's
// setup does the same); in double that is within an ulp of dividing, far below the float the varyings are
// blended in.
struct TriangleSetup {
    glm::dvec2 ndc[3];
    double area = 0.0;           // edge(ndc[0], ndc[1], ndc[2])
    double inv_area = 0.0;       // 1 / area
    glm::dvec3 inv_w{1.0};       // inverse_w below
    // Whether the exact corners span a triangle in double: else (area 0, or it or its reciprocal not finite)
    // the pixel's barycentrics come from the snapped vertices.
    bool usable() const { return area != 0.0 && std::isfinite(area) && std::isfinite(inv_area); }
};

TriangleSetup triangle_setup(const TriangleRef& t);

// Screen-space barycentrics at the centre of pixel (x, y); negative outside the triangle. Coverage is decided
// on the snapped fixed-point grid (setup.h), but varyings are interpolated from the corners' exact positions
// in double, so the 1/256-pixel snap does not move texture coordinates (it would put an error of about 5e-5
// of the uv range into every pixel, which is not the error of any technique this tool measures).
glm::dvec3 screen_barycentrics(const TriangleRef& t, int x, int y, const PixelGrid& grid);
inline glm::dvec3 screen_barycentrics(const TriangleSetup& s, const TriangleRef& t, int x, int y,
                                      const PixelGrid& grid);

// The same from the snapped vertices (the fall-back for a triangle degenerate in double).
glm::dvec3 screen_barycentrics(const RasterTri& t, int x, int y);

// Twice the signed area of (a, b, p), NDC, in double.
inline double ndc_edge(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// Inline: called per fragment and per quad.
inline glm::dvec3 screen_barycentrics(const TriangleSetup& s, const TriangleRef& t, int x, int y,
                                      const PixelGrid& grid) {
    if (!s.usable()) return screen_barycentrics(t.tri, x, y);
    glm::dvec2 p = pixel_to_ndc(double(x) + 0.5, double(y) + 0.5, grid.width, grid.height);
    const glm::dvec2 &a = s.ndc[0], &b = s.ndc[1], &c = s.ndc[2];
    return {ndc_edge(b, c, p) * s.inv_area, ndc_edge(c, a, p) * s.inv_area, ndc_edge(a, b, p) * s.inv_area};
}

// 1/w of the triangle's three vertices (clip-space w: the eye-space distance along the view axis).
glm::dvec3 inverse_w(const TriangleRef& t);

// Eye-space distance along the view axis at screen barycentrics b: 1 / (sum b_i / w_i), exact for a plane.
inline double eye_depth(glm::dvec3 b, glm::dvec3 inv_w) {
    return 1.0 / glm::dot(b, inv_w);
}

// Weights of the vertices' varyings for screen barycentrics b: perspective-correct, (b_i / w_i) times the eye
// depth 1 / sum_j (b_j / w_j) (one division, which eye_depth shares), or divided by the sum where that reciprocal
// overflows; they fall back to b where the sum <= 0 (a helper pixel beyond the plane's horizon).
inline glm::dvec3 varying_weights(glm::dvec3 b, glm::dvec3 inv_w, Interpolation mode) {
    if (mode == Interpolation::affine) return b;
    glm::dvec3 q = b * inv_w;
    double sum = q.x + q.y + q.z;
    if (!(sum > 0.0)) return b;
    double depth = 1.0 / sum;
    return std::isfinite(depth) ? q * depth : q / sum;
}

struct Varyings {
    glm::vec3 world{0.0f};
    glm::vec3 normal{0.0f};  // not normalised
    glm::vec2 uv{0.0f};
    glm::vec4 tangent{0.0f};  // not normalised (15.2)
};

// Inline: called per fragment. Each varying is blended in float with the weights rounded to float.
inline Varyings interpolate(const TriangleRef& t, glm::dvec3 w) {
    auto blend = [&](const auto& a, const auto& b, const auto& c) {
        return float(w.x) * a + float(w.y) * b + float(w.z) * c;
    };
    const ClipVertex &a = t.corner[0], &b = t.corner[1], &c = t.corner[2];
    return {blend(a.world, b.world, c.world), blend(a.normal, b.normal, c.normal), blend(a.uv, b.uv, c.uv),
            blend(a.tangent, b.tangent, c.tangent)};
}

// uv at the centre of pixel (x, y), inside the triangle or not (double precision, for differences).
glm::dvec2 uv_at(const TriangleRef& t, int x, int y, const PixelGrid& grid, Interpolation mode);
glm::dvec2 uv_at(const TriangleSetup& s, const TriangleRef& t, int x, int y, const PixelGrid& grid,
                 Interpolation mode);

// Coarse derivatives of uv over the quad whose top-left pixel is (qx, qy): dx = uv(qx+1, qy) - uv(qx, qy),
// dy = uv(qx, qy+1) - uv(qx, qy) (per pixel step right, and down). Zero where a value is not finite.
struct UvDerivatives {
    glm::vec2 dx{0.0f};
    glm::vec2 dy{0.0f};
};

UvDerivatives quad_uv_derivatives(const TriangleRef& t, int qx, int qy, const PixelGrid& grid, Interpolation mode);
UvDerivatives quad_uv_derivatives(const TriangleSetup& s, const TriangleRef& t, int qx, int qy, const PixelGrid& grid,
                                  Interpolation mode);

// Screen barycentrics b and varying weights w at the three pixel centres of a quad that its derivatives read:
// k = 0 (qx, qy), 1 (qx + 1, qy), 2 (qx, qy + 1). Computed once per quad and triangle, they serve both the
// derivatives and those pixels' fragments (the same values as screen_barycentrics and varying_weights there).
struct QuadWeights {
    glm::dvec3 b[3];
    glm::dvec3 w[3];
};

QuadWeights quad_weights(const TriangleSetup& s, const TriangleRef& t, int qx, int qy, const PixelGrid& grid,
                         Interpolation mode);

// quad_uv_derivatives from the quad's weights: the same result.
UvDerivatives quad_uv_derivatives(const QuadWeights& q, const TriangleRef& t);

} // namespace rt::raster
