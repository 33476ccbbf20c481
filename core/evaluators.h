// Evaluators one renderer lends another (DESIGN.md: each effect has an approximate and an exact evaluator, and
// either renderer may call either). They take a batch of surface points in plain arrays, so that neither
// renderer needs the other's types: the raster hands its fragments' points to the truth's shadow rays (a hybrid
// renderer, ray-traced shadows in a rasterized frame), and the truth hands its hits' points to the raster's
// shadow-map lookup (one technique's error alone, for attribution). One call per batch, never per point.
#pragma once

#include <glm/vec3.hpp>

#include <memory>
#include <span>

namespace rt {

// A batch of surface points, point k being entry k of every span. World space; normals unit, facing the viewer
// for double-sided materials.
struct PointBatch {
    std::span<const glm::vec3> position;
    std::span<const glm::vec3> normal;            // the shading normal
    std::span<const glm::vec3> geometric_normal;  // the surface's own, along which secondary rays are offset
};

// An evaluator of one effect over a point batch: evaluate(context, batch, out), with `context` owned by it.
template <class Out> struct PointEvaluator {
    void (*evaluate)(const void* context, const PointBatch& batch, Out out) = nullptr;
    std::shared_ptr<const void> context;

    explicit operator bool() const { return evaluate != nullptr; }
    void operator()(const PointBatch& batch, Out out) const { evaluate(context.get(), batch, out); }
};

// A PointEvaluator from a context object and f(const Context&, const PointBatch&, Out).
template <class Out, class Context>
PointEvaluator<Out> make_point_evaluator(std::shared_ptr<const Context> context,
                                         void (*f)(const Context&, const PointBatch&, Out)) {
    struct Holder {
        std::shared_ptr<const Context> context;
        void (*f)(const Context&, const PointBatch&, Out);
    };
    PointEvaluator<Out> e;
    e.context = std::make_shared<const Holder>(Holder{std::move(context), f});
    e.evaluate = [](const void* h, const PointBatch& batch, Out out) {
        const Holder& holder = *static_cast<const Holder*>(h);
        holder.f(*holder.context, batch, out);
    };
    return e;
}

// Shadow visibility (15.5.2): out[k * lights + l] in [0, 1], the fraction of scene light l that reaches point k,
// for every shadow-casting light l; the caller presets out to 1 (lights that cast no shadows stay 1).
using ShadowVisibility = PointEvaluator<std::span<float>>;

} // namespace rt
