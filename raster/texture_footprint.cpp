#include "raster/texture_footprint.h"

#include "raster/assembly.h"
#include "raster/interpolate.h"
#include "raster/view.h"

#include <cmath>

namespace rt::raster {

namespace {

struct QuadFootprintContext {
    View view;
    Interpolation interpolation = Interpolation::perspective;
    std::shared_ptr<std::atomic<std::uint64_t>> points;
};

// The triangle of point k with its corners' clip positions and uvs, in the raster's setup order (clockwise on
// screen, raster/setup.cpp: corners 1 and 2 swapped for a counter-clockwise one), the order its fragments'
// differences are taken in.
TriangleRef projected_triangle(const View& view, const TexturePointBatch& b, std::size_t k) {
    TriangleRef t;
    for (int i = 0; i < 3; ++i) {
        std::size_t c = 3 * k + std::size_t(i);
        t.corner[i].clip = view.view_projection * glm::vec4(b.corner[c], 1.0f);
        t.corner[i].world = b.corner[c];
        t.corner[i].uv = b.uv[c];
    }
    if (triangle_setup(t).area > 0.0) std::swap(t.corner[1], t.corner[2]);  // NDC y up: counter-clockwise
    return t;
}

// interpolate.h quad_uv_derivatives at the quad of pixel p; 0 for a triangle without area in double (the
// raster draws no fragment of it).
UvDerivatives quad_footprint(const QuadFootprintContext& c, const TriangleRef& t, glm::ivec2 p) {
    TriangleSetup s = triangle_setup(t);
    if (!s.usable()) return {};
    return quad_uv_derivatives(s, t, p.x & ~1, p.y & ~1, {c.view.width, c.view.height}, c.interpolation);
}

void evaluate(const QuadFootprintContext& c, const TexturePointBatch& b, TextureFootprintOut out) {
    for (std::size_t k = 0; k < b.pixel.size(); ++k) {
        UvDerivatives d = quad_footprint(c, projected_triangle(c.view, b, k), b.pixel[k]);
        out.duv_dx[k] = d.dx, out.duv_dy[k] = d.dy;
    }
    c.points->fetch_add(b.pixel.size(), std::memory_order_relaxed);
}

} // namespace

QuadFootprintEvaluator quad_footprint_evaluator(const Scene& scene) {
    auto context = std::make_shared<QuadFootprintContext>();
    context->view = camera_view(scene.camera);
    context->interpolation = scene.raster.interpolation;
    context->points = std::make_shared<std::atomic<std::uint64_t>>(0);
    QuadFootprintEvaluator e;
    e.points = context->points;
    e.footprint = make_lent_evaluator<TexturePointBatch, TextureFootprintOut, QuadFootprintContext>(
        std::move(context), &evaluate);
    return e;
}

} // namespace rt::raster
