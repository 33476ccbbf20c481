#include "raster/interpolate.h"

#include "core/camera_rays.h"
#include "raster/rasterize.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace rt::raster {

namespace {

glm::vec2 finite_or_zero(glm::dvec2 d) {
    glm::vec2 f(d);
    return std::isfinite(f.x) && std::isfinite(f.y) ? f : glm::vec2(0.0f);
}

// A corner's position in NDC (x, y), in double: the divide by w without the snapping of setup.
glm::dvec2 corner_ndc(const ClipVertex& c) {
    return glm::dvec2(c.clip.x, c.clip.y) / double(c.clip.w);
}

// uv of weights w, in double.
glm::dvec2 uv_of(const TriangleRef& t, glm::dvec3 w) {
    return w.x * glm::dvec2(t.corner[0].uv) + w.y * glm::dvec2(t.corner[1].uv) + w.z * glm::dvec2(t.corner[2].uv);
}

} // namespace

TriangleSetup triangle_setup(const TriangleRef& t) {
    TriangleSetup s;
    for (int i = 0; i < 3; ++i) s.ndc[i] = corner_ndc(t.corner[i]);
    s.area = ndc_edge(s.ndc[0], s.ndc[1], s.ndc[2]);
    s.inv_area = 1.0 / s.area;
    s.inv_w = inverse_w(t);
    return s;
}

glm::dvec3 screen_barycentrics(const TriangleRef& t, int x, int y, const PixelGrid& grid) {
    return screen_barycentrics(triangle_setup(t), t, x, y, grid);
}

glm::dvec3 screen_barycentrics(const RasterTri& t, int x, int y) {
    std::int64_t e[3];
    edge_values(t, x, y, e);
    double inv_area = 1.0 / double(t.area);
    return {double(e[0]) * inv_area, double(e[1]) * inv_area, double(e[2]) * inv_area};
}

glm::dvec3 inverse_w(const TriangleRef& t) {
    return {1.0 / double(t.corner[0].clip.w), 1.0 / double(t.corner[1].clip.w), 1.0 / double(t.corner[2].clip.w)};
}

glm::dvec2 uv_at(const TriangleRef& t, int x, int y, const PixelGrid& grid, Interpolation mode) {
    return uv_at(triangle_setup(t), t, x, y, grid, mode);
}

glm::dvec2 uv_at(const TriangleSetup& s, const TriangleRef& t, int x, int y, const PixelGrid& grid,
                 Interpolation mode) {
    return uv_of(t, varying_weights(screen_barycentrics(s, t, x, y, grid), s.inv_w, mode));
}

UvDerivatives quad_uv_derivatives(const TriangleRef& t, int qx, int qy, const PixelGrid& grid, Interpolation mode) {
    return quad_uv_derivatives(triangle_setup(t), t, qx, qy, grid, mode);
}

UvDerivatives quad_uv_derivatives(const TriangleSetup& s, const TriangleRef& t, int qx, int qy, const PixelGrid& grid,
                                  Interpolation mode) {
    glm::dvec2 uv00 = uv_at(s, t, qx, qy, grid, mode);
    glm::dvec2 uv10 = uv_at(s, t, qx + 1, qy, grid, mode);
    glm::dvec2 uv01 = uv_at(s, t, qx, qy + 1, grid, mode);
    return {finite_or_zero(uv10 - uv00), finite_or_zero(uv01 - uv00)};
}

QuadWeights quad_weights(const TriangleSetup& s, const TriangleRef& t, int qx, int qy, const PixelGrid& grid,
                         Interpolation mode) {
    QuadWeights q;
    for (int k = 0; k < 3; ++k) {
        q.b[k] = screen_barycentrics(s, t, qx + (k & 1), qy + (k >> 1), grid);
        q.w[k] = varying_weights(q.b[k], s.inv_w, mode);
    }
    return q;
}

UvDerivatives quad_uv_derivatives(const QuadWeights& q, const TriangleRef& t) {
    glm::dvec2 uv00 = uv_of(t, q.w[0]), uv10 = uv_of(t, q.w[1]), uv01 = uv_of(t, q.w[2]);
    return {finite_or_zero(uv10 - uv00), finite_or_zero(uv01 - uv00)};
}

} // namespace rt::raster
