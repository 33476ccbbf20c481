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

template <class T> T blend(const T& a, const T& b, const T& c, glm::dvec3 w) {
    return float(w.x) * a + float(w.y) * b + float(w.z) * c;
}

} // namespace

namespace {

// A corner's position in NDC (x, y), in double: the divide by w without the snapping of setup.
glm::dvec2 corner_ndc(const ClipVertex& c) {
    return glm::dvec2(c.clip.x, c.clip.y) / double(c.clip.w);
}

double edge(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

} // namespace

TriangleSetup triangle_setup(const TriangleRef& t) {
    TriangleSetup s;
    for (int i = 0; i < 3; ++i) s.ndc[i] = corner_ndc(t.corner[i]);
    s.area = edge(s.ndc[0], s.ndc[1], s.ndc[2]);
    s.inv_w = inverse_w(t);
    return s;
}

glm::dvec3 screen_barycentrics(const TriangleSetup& s, const TriangleRef& t, int x, int y, const PixelGrid& grid) {
    if (s.area == 0.0 || !std::isfinite(s.area)) return screen_barycentrics(t.tri, x, y);
    glm::dvec2 p = pixel_to_ndc(double(x) + 0.5, double(y) + 0.5, grid.width, grid.height);
    const glm::dvec2 &a = s.ndc[0], &b = s.ndc[1], &c = s.ndc[2];
    return {edge(b, c, p) / s.area, edge(c, a, p) / s.area, edge(a, b, p) / s.area};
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

glm::dvec3 varying_weights(glm::dvec3 b, glm::dvec3 inv_w, Interpolation mode) {
    if (mode == Interpolation::affine) return b;
    glm::dvec3 q = b * inv_w;
    double sum = q.x + q.y + q.z;
    return sum > 0.0 ? q / sum : b;
}

double eye_depth(glm::dvec3 b, glm::dvec3 inv_w) {
    return 1.0 / glm::dot(b, inv_w);
}

Varyings interpolate(const TriangleRef& t, glm::dvec3 w) {
    const ClipVertex& a = t.corner[0];
    const ClipVertex& b = t.corner[1];
    const ClipVertex& c = t.corner[2];
    return {blend(a.world, b.world, c.world, w), blend(a.normal, b.normal, c.normal, w), blend(a.uv, b.uv, c.uv, w),
            blend(a.tangent, b.tangent, c.tangent, w)};
}

glm::dvec2 uv_at(const TriangleRef& t, int x, int y, const PixelGrid& grid, Interpolation mode) {
    return uv_at(triangle_setup(t), t, x, y, grid, mode);
}

glm::dvec2 uv_at(const TriangleSetup& s, const TriangleRef& t, int x, int y, const PixelGrid& grid,
                 Interpolation mode) {
    glm::dvec3 w = varying_weights(screen_barycentrics(s, t, x, y, grid), s.inv_w, mode);
    return w.x * glm::dvec2(t.corner[0].uv) + w.y * glm::dvec2(t.corner[1].uv) + w.z * glm::dvec2(t.corner[2].uv);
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

} // namespace rt::raster
