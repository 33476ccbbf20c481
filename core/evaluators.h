// Evaluators one renderer lends another (DESIGN.md: each effect has an approximate and an exact evaluator, and
// either renderer may call either). They take a batch of surface points in plain arrays, so that neither
// renderer needs the other's types: the raster hands its fragments' points to the truth's shadow, reflection and
// projector rays (a hybrid renderer, ray-traced shadows or reflections in a rasterized frame), and the truth hands
// its hits' points to the raster's shadow-map, cube-map and projective lookups (one technique's error alone, for
// attribution).
// One call per batch, never per point.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <memory>
#include <span>
#include <utility>

namespace rt {

// A batch of surface points, point k being entry k of every span. World space; normals unit, facing the viewer
// for double-sided materials.
struct PointBatch {
    std::span<const glm::vec3> position;
    std::span<const glm::vec3> normal;            // the shading normal
    std::span<const glm::vec3> geometric_normal;  // the surface's own, along which secondary rays are offset
};

// An evaluator of one effect over a batch In: evaluate(context, batch, out), with `context` owned by it.
template <class In, class Out> struct LentEvaluator {
    void (*evaluate)(const void* context, const In& batch, Out out) = nullptr;
    std::shared_ptr<const void> context;

    explicit operator bool() const { return evaluate != nullptr; }
    void operator()(const In& batch, Out out) const { evaluate(context.get(), batch, out); }
};

// A LentEvaluator from a context object and f(const Context&, const In&, Out).
template <class In, class Out, class Context>
LentEvaluator<In, Out> make_lent_evaluator(std::shared_ptr<const Context> context,
                                           void (*f)(const Context&, const In&, Out)) {
    struct Holder {
        std::shared_ptr<const Context> context;
        void (*f)(const Context&, const In&, Out);
    };
    LentEvaluator<In, Out> e;
    e.context = std::make_shared<const Holder>(Holder{std::move(context), f});
    e.evaluate = [](const void* h, const In& batch, Out out) {
        const Holder& holder = *static_cast<const Holder*>(h);
        holder.f(*holder.context, batch, out);
    };
    return e;
}

// An evaluator of one effect over a point batch.
template <class Out> using PointEvaluator = LentEvaluator<PointBatch, Out>;

// A PointEvaluator from a context object and f(const Context&, const PointBatch&, Out).
template <class Out, class Context>
PointEvaluator<Out> make_point_evaluator(std::shared_ptr<const Context> context,
                                         void (*f)(const Context&, const PointBatch&, Out)) {
    return make_lent_evaluator<PointBatch, Out, Context>(std::move(context), f);
}

// Shadow visibility (15.5.2): out[k * lights + l] in [0, 1], the fraction of scene light l that reaches point k,
// for every shadow-casting light l; the caller presets out to 1 (lights that cast no shadows stay 1).
using ShadowVisibility = PointEvaluator<std::span<float>>;

// A batch of mirror points (materials with `mirror`), point k being entry k of every span: the surface as in
// PointBatch, the point it is seen from (the camera's eye for a primary hit or fragment), its material index and
// Mesh::object_id (which picks a reflection probe).
struct MirrorBatch {
    PointBatch points;
    std::span<const glm::vec3> eye;
    std::span<const int> material;
    std::span<const int> object_id;
};

// Mirror radiance (15.5.1, and 15.3 for mirrors that see only the environment): out[k], linear RGB, what mirror
// point k sends towards eye[k], reflectance included: a cube-map lookup along B(v) = reflect(-v, n) (eq. 14.1)
// or the truth's reflected ray. Every entry of out is written.
using MirrorRadiance = LentEvaluator<MirrorBatch, std::span<glm::vec3>>;

// A batch of points on triangles, point k being entry k of every span: the surface as in PointBatch, the
// world-space corners of the triangle it lies on (corner[3k + i], i = 0, 1, 2) and its weights there
// (weights[k], summing to 1: position[k] = sum_i weights[k][i] corner[3k + i] up to rounding), for evaluators
// that interpolate over the triangle as the raster does (15.4's divide at the vertices).
struct TrianglePointBatch {
    PointBatch points;
    std::span<const glm::vec3> corner;
    std::span<const glm::dvec3> weights;
};

// Projector light (15.4): out[k * max_projectors + j] (core/scene.h), linear RGB, the texel scene projector j
// throws on point k (core/projector.h projected_texel; 0 where none reaches it), which shade() turns into light
// (intensity n.l / d^2, core/shading.h), for the first min(projectors, max_projectors) projectors; the caller
// presets out to 0. The raster's projective lookup (no occlusion) or the truth's exact mapping with a
// visibility ray.
using ProjectorLight = LentEvaluator<TrianglePointBatch, std::span<glm::vec3>>;

// A batch of points on textured triangles, each seen at a pixel of the camera's image (scene.camera), point k
// being entry k of every span: the world-space corners of its triangle (corner[3k + i], i = 0, 1, 2), their
// texture coordinates (uv[3k + i], core/texture.h) and the pixel (pixel[k]: x right, y down from the top row,
// centre (x + 0.5, y + 0.5) as core/camera_rays.h). What 15.1's footprint evaluators read: the triangle's
// extended plane and its uv over it, seen from the camera, not the point itself.
struct TexturePointBatch {
    std::span<const glm::vec3> corner;
    std::span<const glm::vec2> uv;
    std::span<const glm::ivec2> pixel;
};

// Texture footprint (15.1): duv_dx[k], duv_dy[k], the derivatives of uv per pixel step right and down at point k
// (texture space per pixel), which core/texture.h texture_lod() turns into the lookup's level. The raster's
// differences over the 2x2 quad holding the pixel (raster/texture_footprint.h) or the truth's ray differentials
// at the pixel centre against the triangle's plane (raytrace/texture_footprint_evaluator.h). Every entry is
// written.
struct TextureFootprintOut {
    std::span<glm::vec2> duv_dx;
    std::span<glm::vec2> duv_dy;
};
using TextureFootprint = LentEvaluator<TexturePointBatch, TextureFootprintOut>;

} // namespace rt
