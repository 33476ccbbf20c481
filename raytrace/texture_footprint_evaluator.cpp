#include "raytrace/texture_footprint_evaluator.h"

#include "raytrace/primary_rays.h"
#include "raytrace/ray_differentials.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace rt {

namespace {

struct RayFootprintContext {
    RayCamera camera;
    PrimaryDifferentials differentials;
    std::shared_ptr<std::atomic<std::uint64_t>> points;
};

glm::vec2 finite_or_zero(glm::vec2 d) { return std::isfinite(d.x) && std::isfinite(d.y) ? d : glm::vec2(0.0f); }

// primary_uv_footprint() of point k: the traced primary ray through its pixel centre against its triangle's plane
// (unit normal (p1 - p0) x (p2 - p0), offset from the eye), as raytrace/hit.cpp primary_footprint computes it for
// a hit. 0 for a triangle without area.
void footprint(const RayFootprintContext& c, const TexturePointBatch& b, std::size_t k, glm::vec2& dx,
               glm::vec2& dy) {
    glm::dvec3 p0(b.corner[3 * k]), p1(b.corner[3 * k + 1]), p2(b.corner[3 * k + 2]);
    glm::dvec3 n = glm::normalize(glm::cross(p1 - p0, p2 - p0));
    glm::dvec2 uv0(b.uv[3 * k]);
    glm::dvec2 duv1 = glm::dvec2(b.uv[3 * k + 1]) - uv0, duv2 = glm::dvec2(b.uv[3 * k + 2]) - uv0;
    TracedRay ray = to_traced(pixel_center_ray(c.camera, b.pixel[k].x, b.pixel[k].y));
    double offset = glm::dot(n, p0 - glm::dvec3(ray.origin));
    primary_uv_footprint(c.differentials, ray.direction, offset, n, edge_gram(p1 - p0, p2 - p0), duv1, duv2, dx, dy);
    dx = finite_or_zero(dx), dy = finite_or_zero(dy);
}

void evaluate(const RayFootprintContext& c, const TexturePointBatch& b, TextureFootprintOut out) {
    for (std::size_t k = 0; k < b.pixel.size(); ++k) footprint(c, b, k, out.duv_dx[k], out.duv_dy[k]);
    c.points->fetch_add(b.pixel.size(), std::memory_order_relaxed);
}

} // namespace

RayFootprintEvaluator ray_footprint_evaluator(const Scene& scene) {
    auto context = std::make_shared<RayFootprintContext>();
    context->camera = make_ray_camera(scene.camera);
    context->differentials = primary_differentials(context->camera);
    context->points = std::make_shared<std::atomic<std::uint64_t>>(0);
    RayFootprintEvaluator e;
    e.points = context->points;
    e.footprint = make_lent_evaluator<TexturePointBatch, TextureFootprintOut, RayFootprintContext>(
        std::move(context), &evaluate);
    return e;
}

} // namespace rt
