// The shading stage of the main pass: the visible fragments of a tile are gathered into a FragmentBatch, the
// technique evaluators (EffectEvaluators) run once over the batch, and core's shade() gives each fragment's
// colour (one call per covered pixel that no evaluator overrides).
#pragma once

#include "core/image.h"
#include "core/shading.h"
#include "raster/assembly.h"
#include "raster/interpolate.h"
#include "raster/quad_fragments.h"
#include "raster/rasterize.h"
#include "raster/view.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

namespace rt::raster {

// A visible fragment of the main pass.
struct Fragment {
    int x = 0, y = 0;          // pixel, y = 0 the top row
    SurfacePoint point;        // world space; normal unit, facing the viewer for double-sided materials
    float eye_depth = 0.0f;    // distance from the eye along the view axis, scene units
    const TriangleRef* corners = nullptr;  // the triangle seen: its corners and their varyings (its tri says
                                           // whether it faces the view), valid while the fragment is shaded
    glm::dvec3 weights{0.0};   // the corners' varying weights at the pixel (interpolate.h varying_weights)
};

// The visible fragments of one tile, gathered before shading, structure of arrays: fragment k is entry k of
// every array, in the tile's quad order (quads row by row, then the quad's pixels top-left, top-right,
// bottom-left, bottom-right). Spaces and units are Fragment's. corners[k] points into `triangles`, the tile's
// triangles set up once each, valid while the batch is evaluated and shaded.
struct FragmentBatch {
    // A per-fragment array: a std::vector whose resize leaves new elements uninitialised (default-initialised, as
    // `new T` does) instead of zeroing them, since gathering writes every element it keeps.
    template <class T> struct Uninitialised : std::allocator<T> {
        template <class U> struct rebind { using other = Uninitialised<U>; };
        Uninitialised() = default;
        template <class U> Uninitialised(const Uninitialised<U>&) noexcept {}
        template <class U> void construct(U* p) noexcept { ::new (static_cast<void*>(p)) U; }
        template <class U, class... Args> void construct(U* p, Args&&... args) {
            ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
        }
    };
    template <class T> using Array = std::vector<T, Uninitialised<T>>;

    Array<int> x, y;
    Array<glm::vec3> position, normal;
    Array<glm::vec2> uv, duv_dx, duv_dy;
    Array<int> material, object_id;
    Array<float> eye_depth;
    Array<std::uint32_t> corners;  // index into `triangles`
    Array<glm::dvec3> weights;
    std::vector<TriangleRef> triangles;
    // The quads that one triangle covers only partly, as a GPU runs them: the covered pixels are fragments of the
    // batch and the others helper lanes, all four shaded at once (core/shade_quad.h) and only the fragments
    // written. Lane k is pixel (qx + (k & 1), qy + (k >> 1)); bit k of `lanes` is set where lane k is a fragment,
    // the fragments being [first, first + popcount(lanes)) in lane order. Each lane's surface point is
    // make_fragment's at its pixel (outside the triangle, its equations extended), with the quad's uv derivatives.
    struct PartialQuad {
        std::uint32_t first = 0;
        unsigned lanes = 0;
        glm::vec3 position[4];
        glm::vec3 normal[4];
        glm::vec2 uv[4];
    };
    std::vector<PartialQuad> partial_quads;  // by `first`, increasing
    PixelCentres centres;                    // the tile's pixel centres in NDC, set by gather_tile

    std::size_t size() const { return x.size(); }
    // Gathering: begin() empties the batch and sizes every per-fragment array to `capacity` (a whole tile: no
    // reallocation once a tile that big was gathered, and no element written); the appends below write at
    // `gathered`, and end() trims the arrays to what they wrote. Appending costs a store per array, not a
    // vector's capacity check.
    void begin(std::size_t capacity);
    void end();
    std::size_t gathered = 0;
    void push(const Fragment& f, std::uint32_t corners_index);
    // Fragment k as one struct (its `corners` points into `triangles`).
    Fragment fragment(std::size_t k) const;
    SurfacePoint point(std::size_t k) const;
};

// The four points of a whole 2x2 quad that shade_tile shades straight from its lanes, without gathering them
// into the batch: lane k's world position and unit shading normal at position[k], normal[k] (k = 0..3 in the
// batch's quad order), the values the batch would hold for them.
struct QuadPoints {
    const glm::vec3* position = nullptr;
    const glm::vec3* normal = nullptr;
};

// One effect's evaluator over a batch: evaluate(context, batch, out) fills out for every fragment of the batch,
// one plain call per batch. `context` holds what the evaluator reads (maps, matrices, the scene); the evaluator
// set owns it. An evaluator that reads nothing of a fragment but its position and normal may also evaluate the
// points of whole quads on their own (evaluate_quads: out sized as for a batch of 4 * quads.size() fragments,
// quad j's four points being fragments 4j .. 4j + 3), to the bit what it gives them in a batch: shade_tile then
// shades such quads without the batch, handing over all its pending quads in one call.
template <class Out> struct BatchEvaluator {
    void (*evaluate)(const void* context, const FragmentBatch& batch, Out out) = nullptr;
    // May be empty.
    void (*evaluate_quads)(const void* context, std::span<const QuadPoints> quads, Out out) = nullptr;
    std::shared_ptr<const void> context;

    explicit operator bool() const { return evaluate != nullptr; }
    void operator()(const FragmentBatch& batch, Out out) const { evaluate(context.get(), batch, out); }
    void operator()(std::span<const QuadPoints> quads, Out out) const { evaluate_quads(context.get(), quads, out); }
};

// What the radiance evaluator writes per fragment k: override[k] = 1 and radiance[k] (linear RGB) where the
// fragment's colour is its own (a mirror's reflection, 15.3-15.5.1) instead of shade()'s; untouched elsewhere
// (preset to 0 and black). Only fragments of mirror materials (Material::mirror) may be overridden, and only they
// are sure to be in the batch: shade_tile shades the other materials' whole quads without it.
struct RadianceOut {
    std::span<glm::vec3> radiance;
    std::span<std::uint8_t> override;
};

// What the texture-footprint evaluator writes per fragment k: lent[k] = 1 and duv_dx[k], duv_dy[k] (texture space
// per pixel step) where the fragment's diffuse texture is looked up with that footprint instead of the
// fragment's own; untouched elsewhere (preset to 0).
struct TextureOut {
    std::span<glm::vec2> duv_dx, duv_dy;
    std::span<std::uint8_t> lent;
};

// What the shading-normal evaluator writes: normal[k] (fragment k's world-space unit shading normal, facing the
// viewer as shading_normal's) for the fragments it takes, and the same for every lane of the partly covered
// quads, whose lanes shade_quad shades from PartialQuad::normal; untouched elsewhere (the interpolated or
// mapped normal). The spans are the batch's own arrays.
struct NormalsOut {
    std::span<glm::vec3> normal;
    std::span<FragmentBatch::PartialQuad> partial_quads;
};

// The technique evaluators of the shading stage, one per effect, each empty when the effect is not in the
// plan. The shading stage runs them once per tile on the tile's batch, in this order, then shades every
// fragment without an override with shade() (core/shading.h). An approximate evaluator (shadow-map lookup,
// cube-map lookup, the projector's varying) and an exact one (rays) have the same signature, so either can be
// dropped in per effect.
struct EffectEvaluators {
    // Shading normals (15.2's exact evaluator, raster/exact_normals.h): run first, so the other evaluators and
    // shade() see the normals it writes. Empty: each fragment keeps its interpolated or normal-mapped normal.
    BatchEvaluator<NormalsOut> shading_normal;
    // Shadow visibility (15.5.2): out[k * lights + i] in [0, 1] for fragment k and scene light i, preset to 1.
    BatchEvaluator<std::span<float>> light_visibility;
    // Projector light (15.4): out[k * max_projectors + j] the projected linear RGB of scene projector j at
    // fragment k, preset to 0, which shade() turns into diffuse light.
    BatchEvaluator<std::span<glm::vec3>> projector_light;
    // Mirror radiance (environment 15.3, reflection map 15.5.1): RadianceOut.
    BatchEvaluator<RadianceOut> radiance;
    // How the environment (15.3) is looked up for the background (environment_map.h): approx, the cube map;
    // exact, the environment's source image (core/shading.h environment_radiance).
    Evaluator environment = Evaluator::approx;
    // Texture footprint (15.1) in place of the quad's differences, lent (raster.h LentEvaluators::texture):
    // TextureOut. Empty by default: the raster's own footprint is gathered with the fragments. With it, every
    // fragment is shaded by shade() on its own (no four-lane quad: its fragments' footprints differ).
    BatchEvaluator<TextureOut> texture_footprint;
    bool footprint_mean = false;  // with texture_footprint: the lent fragments' SurfacePoint::footprint_mean
};

// A BatchEvaluator from a context object and a function f(const Context&, const FragmentBatch&, Out), and
// optionally its form over whole quads, quads(const Context&, std::span<const QuadPoints>, Out).
template <class Out, class Context>
BatchEvaluator<Out> make_evaluator(Context context, void (*f)(const Context&, const FragmentBatch&, Out),
                                   void (*quads)(const Context&, std::span<const QuadPoints>, Out) = nullptr) {
    struct Holder {
        Context context;
        void (*f)(const Context&, const FragmentBatch&, Out);
        void (*quads)(const Context&, std::span<const QuadPoints>, Out);
    };
    BatchEvaluator<Out> e;
    e.context = std::make_shared<const Holder>(Holder{std::move(context), f, quads});
    e.evaluate = [](const void* h, const FragmentBatch& batch, Out out) {
        const Holder& holder = *static_cast<const Holder*>(h);
        holder.f(holder.context, batch, out);
    };
    if (quads)
        e.evaluate_quads = [](const void* h, std::span<const QuadPoints> q, Out out) {
            const Holder& holder = *static_cast<const Holder*>(h);
            holder.quads(holder.context, q, out);
        };
    return e;
}

// Everything the shading stage reads.
struct ShadeContext {
    const Scene& scene;
    const Geometry& geometry;
    const View& view;
    Interpolation interpolation = Interpolation::perspective;
    const EffectEvaluators& evaluators;
};

// Where the shading stage writes: the image's RGBA and its AOVs (core/image.h), one slot per pixel. The AOV
// pointers are all set or all null (an image without AOVs). Each pointer is at pixel (0, 0)'s slot.
struct OutputChannels {
    int width = 0;              // image width, pixels
    std::ptrdiff_t row_stride = 0;  // pixel (x, y) is slot y * row_stride + x: width, or -width for rows stored
                                    // bottom-up (a cube face's texels, raster/reflection_map.h)
    glm::vec4* rgba = nullptr;  // linear RGB, alpha 1
    float* depth = nullptr;     // "depth" Z: eye_depth
    float* normal = nullptr;    // "normal" X, Y, Z: world-space shading normal
    float* object_id = nullptr; // "object_id" id
    float* uv = nullptr;        // "uv" U, V
};

// The output image: background colour with alpha 0 and, with `aovs`, AOVs depth 0, normal 0, object_id -1, uv 0
// (without, none: a pass whose consumers read the colour alone, as a cube-map face's). It reuses the memory of
// `recycled` (a previous output image) when that has the same size and AOVs, so a pass repeated into the same
// target writes memory that is already mapped, as a GPU's framebuffer is; with `cleared` false that memory is
// left as it was, for a pass that writes every pixel itself (shaded, or clear_uncovered).
Image make_output_image(int width, int height, glm::vec3 background, Image recycled = {}, bool aovs = true,
                        bool cleared = true);
OutputChannels output_channels(Image& image);

// Writes make_output_image's clear values (background with alpha 0, the AOVs' defaults) into the pixels of `rect`
// that no triangle covers in `vis`: with shade_tile, which writes the covered ones, every pixel of the tile once.
void clear_uncovered(const PixelRect& rect, const VisibilityBuffer& vis, glm::vec3 background,
                     const OutputChannels& out);

// The fragment of the triangle with corners `t` (set up as `setup`) at pixel (x, y), with the uv derivatives of
// its quad.
Fragment make_fragment(const ShadeContext& ctx, const TriangleRef& t, const TriangleSetup& setup, int x, int y,
                       const UvDerivatives& duv);
// The same from the pixel's screen barycentrics b and varying weights w (interpolate.h), computed beforehand.
Fragment make_fragment(const ShadeContext& ctx, const TriangleRef& t, const TriangleSetup& setup, int x, int y,
                       const UvDerivatives& duv, glm::dvec3 b, glm::dvec3 weights);

// The triangles seen in one 2x2 quad, each with its uv derivatives over the quad (helper pixels included) and
// the weights of the quad's pixels, as a GPU runs one quad per triangle. The triangles' setup and their slot
// in the batch's triangles (`batch_index`) are kept over the quads of a tile for the last `recent` triangles
// seen, so a triangle that covers many quads is copied into the batch and set up once.
struct QuadCache {
    struct Entry {
        TriangleId id = 0;
        std::uint32_t batch_index = 0;
        TriangleSetup setup;  // a copy: the recent slot it came from may be reused within the quad
        QuadWeights weights;
        UvDerivatives duv;
    };
    struct Recent {
        TriangleId id = 0;
        std::uint32_t batch_index = 0;
        TriangleSetup setup;
        const Mesh* mesh = nullptr;
        int material = 0, object_id = 0;  // its mesh's
        bool normal_mapped = false;  // core/normal_map.h is_normal_mapped of its mesh
        bool double_sided = false;   // its material's
        bool mirror = false;         // its material's Material::mirror
    };
    static constexpr int recent_size = 8;
    Entry entries[4];
    int count = 0;               // entries of the current quad
    Recent recent[recent_size];  // round robin
    int recent_count = 0, recent_next = 0;
    int last = 0;                // the slot set_up returned last (valid while recent_count > 0)

    // Starts a quad; `new_tile` also forgets the recent triangles (a new batch).
    void begin_quad(bool new_tile = false);
    const Entry& get(const ShadeContext& ctx, FragmentBatch& batch, TriangleId id, int qx, int qy);
    // Triangle `id` copied into the batch and set up, or found among the recent ones. Inline for the common case,
    // the triangle of the quad before.
    const Recent& set_up(const ShadeContext& ctx, FragmentBatch& batch, TriangleId id) {
        if (recent_count > 0 && recent[last].id == id) return recent[last];
        return find_or_add(ctx, batch, id);
    }
    const Recent& find_or_add(const ShadeContext& ctx, FragmentBatch& batch, TriangleId id);
};

// Scratch space of the shading stage, reused from tile to tile by one thread.
struct ShadeScratch {
    FragmentBatch batch;
    std::vector<float> visibility;     // batch.size() * lights
    std::vector<glm::vec3> projected;  // batch.size() * max_projectors
    std::vector<glm::vec3> radiance;   // batch.size()
    std::vector<std::uint8_t> override;
    std::vector<glm::vec2> duv_dx, duv_dy;  // batch.size(): the lent texture footprints
    std::vector<std::uint8_t> footprint_lent;
    std::vector<float> quad_visibility;  // 4 * lights: a partly covered quad's lanes; or 16 x 4 * lights: the
                                         // whole quads shaded without the batch (fragment.cpp DirectQuads)
};

// Gathers the covered pixels of `rect` into scratch.batch (cleared first), quad by quad.
void gather_tile(const ShadeContext& ctx, const PixelRect& rect, const VisibilityBuffer& vis, FragmentBatch& batch);

// Runs the evaluators over scratch.batch, then shades and writes every fragment. Returns the number shaded.
std::uint64_t shade_batch(const ShadeContext& ctx, const OutputChannels& out, ShadeScratch& scratch);

// Shades every covered pixel of `rect` once: gather_tile, then shade_batch. Where the evaluators allow it (none
// reads or writes the batch but a shadow evaluator with a form over whole quads, and a radiance evaluator for the
// mirror materials), the quads that one triangle of a mesh without a normal map covers whole are shaded and
// written sixteen at a time as they are gathered, without the batch (the shadow evaluator called once for the
// sixteen): the same bits, less memory traffic. Returns the number of fragments.
std::uint64_t shade_tile(const ShadeContext& ctx, const PixelRect& rect, const VisibilityBuffer& vis,
                         const OutputChannels& out, ShadeScratch& scratch);

} // namespace rt::raster
