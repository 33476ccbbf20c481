#include "raster/fragment.h"

#include "core/normal_map.h"
#include "core/shading.h"
#include "core/lanes4.h"
#include "core/shade_quad.h"
#include "raster/interpolate.h"
#include "raster/quad_fragments.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <vector>

namespace rt::raster {

namespace {

// Unit vector along v, or `fallback` when v has no usable length.
glm::vec3 normalize_or(glm::vec3 v, glm::vec3 fallback) {
    float len2 = glm::dot(v, v);
    return (len2 > 1e-30f && std::isfinite(len2)) ? v / std::sqrt(len2) : fallback;
}

// The mesh's own face normal (counter-clockwise front). The setup order is clockwise on screen, so its cross
// product points away from the viewer; a front-facing triangle's face normal is its opposite.
glm::vec3 face_normal(const ShadeContext& ctx, const TriangleRef& t, glm::vec3 position) {
    glm::vec3 n = glm::cross(t.corner[1].world - t.corner[0].world, t.corner[2].world - t.corner[0].world);
    glm::vec3 towards_eye = normalize_or(ctx.view.eye - position, glm::vec3(0.0f, 0.0f, 1.0f));
    bool front = t.tri.front_facing;
    return normalize_or(front ? -n : n, front ? towards_eye : -towards_eye);
}

// Interpolated normal, normalised (the face normal for meshes without normals), normal-mapped (15.2) when
// the material has a normal map, and facing the viewer when the material is double-sided: a back face flips
// its whole frame, i.e. the mapped normal, as glTF viewers do.
glm::vec3 shading_normal(const ShadeContext& ctx, const TriangleRef& t, const Varyings& v, const UvDerivatives& duv) {
    const Mesh& mesh = ctx.scene.meshes[std::size_t(t.tri.mesh)];
    // The face normal only where the interpolated one has no usable length (normalize_or's fallback).
    float len2 = glm::dot(v.normal, v.normal);
    glm::vec3 n = (len2 > 1e-30f && std::isfinite(len2)) ? v.normal / std::sqrt(len2) : face_normal(ctx, t, v.world);
    glm::vec3 mapped = mapped_normal(ctx.scene, mesh, {n, v.tangent, v.uv, duv.dx, duv.dy});
    bool double_sided = ctx.scene.materials[std::size_t(mesh.material)].double_sided;
    return facing_viewer(mapped, n, v.world, ctx.view.eye, double_sided);
}

// The AOVs alone of write_pixel, at slot i of an image that has them.
[[gnu::always_inline]] inline void write_aovs(const OutputChannels& out, std::ptrdiff_t i, float eye_depth,
                                              glm::vec3 normal, int object_id, glm::vec2 uv) {
    out.depth[i] = eye_depth;
    for (int c = 0; c < 3; ++c) out.normal[3 * i + c] = normal[c];
    out.object_id[i] = float(object_id);
    out.uv[2 * i] = uv.x;
    out.uv[2 * i + 1] = uv.y;
}

// Writes pixel (x, y) of a fragment shaded `colour`: its RGBA and, where the image has them, its AOVs (Fragment's
// spaces and units).
[[gnu::always_inline]] inline void write_pixel(const OutputChannels& out, int x, int y, glm::vec3 colour,
                                               float eye_depth, glm::vec3 normal, int object_id, glm::vec2 uv) {
    std::ptrdiff_t i = std::ptrdiff_t(y) * out.row_stride + x;
    out.rgba[i] = glm::vec4(colour, 1.0f);
    if (!out.depth) return;
    write_aovs(out, i, eye_depth, normal, object_id, uv);
}

// The RGBA of a whole quad at (qx, qy) shaded colour[k] (lane k, the batch's quad order), alpha 1, as write_pixel
// writes it lane by lane: the twelve floats loaded as three vectors (as they were stored), each pixel's three
// shuffled into place and its alpha set with an and and an or (baseline SSE2 has no blend), one 32-byte pair per row.
[[gnu::always_inline]] inline void write_quad_rgba(const OutputChannels& out, int qx, int qy,
                                                   const glm::vec3 (&colour)[4]) {
    using lanes4::f32x4, lanes4::i32x4;
    static_assert(sizeof(glm::vec4) == 4 * sizeof(float) && sizeof colour == 3 * sizeof(f32x4));
    f32x4 a, b, c;  // r0 g0 b0 r1 | g1 b1 r2 g2 | b2 r3 g3 b3
    __builtin_memcpy(&a, colour, sizeof a);
    __builtin_memcpy(&b, reinterpret_cast<const float*>(colour) + 4, sizeof b);
    __builtin_memcpy(&c, reinterpret_cast<const float*>(colour) + 8, sizeof c);
    const i32x4 rgb = {-1, -1, -1, 0}, alpha = {0, 0, 0, 0x3f800000};  // 0x3f800000: 1.0f
    auto opaque = [&](f32x4 v) { return f32x4((i32x4(v) & rgb) | alpha); };
    f32x4 p1 = __builtin_shufflevector(__builtin_shufflevector(a, b, 3, 3, 4, 4), b, 0, 2, 5, 5);  // r1 g1 b1 .
    f32x4 p2 = __builtin_shufflevector(b, c, 2, 3, 4, 4), p3 = __builtin_shufflevector(c, c, 1, 2, 3, 3);
    f32x4 top[2] = {opaque(a), opaque(p1)}, bottom[2] = {opaque(p2), opaque(p3)};
    glm::vec4* row = out.rgba + (std::ptrdiff_t(qy) * out.row_stride + qx);
    __builtin_memcpy(row, top, sizeof top);
    __builtin_memcpy(row + out.row_stride, bottom, sizeof bottom);
}

// Writes fragment k of the batch, shaded `colour`, to its pixel.
[[gnu::always_inline]] inline void write(const OutputChannels& out, const FragmentBatch& b, std::size_t k, glm::vec3 colour) {
    write_pixel(out, b.x[k], b.y[k], colour, b.eye_depth[k], b.normal[k], b.object_id[k], b.uv[k]);
}

} // namespace

void QuadCache::begin_quad(bool new_tile) {
    count = 0;
    if (new_tile) recent_count = 0, recent_next = 0;
}

const QuadCache::Recent& QuadCache::find_or_add(const ShadeContext& ctx, FragmentBatch& batch, TriangleId id) {
    for (int i = 0; i < recent_count; ++i)
        if (recent[i].id == id) return recent[last = i];
    last = recent_next;
    Recent& r = recent[recent_next];
    recent_next = (recent_next + 1) % recent_size;
    recent_count = std::min(recent_count + 1, recent_size);
    r.id = id;
    r.batch_index = std::uint32_t(batch.triangles.size());
    batch.triangles.push_back(ctx.geometry.ref(id));
    r.setup = triangle_setup(batch.triangles.back());
    r.mesh = &ctx.scene.meshes[std::size_t(batch.triangles.back().tri.mesh)];
    r.material = r.mesh->material, r.object_id = r.mesh->object_id;
    r.normal_mapped = is_normal_mapped(ctx.scene, *r.mesh);
    const Material& material = ctx.scene.materials[std::size_t(r.mesh->material)];
    r.double_sided = material.double_sided;
    r.mirror = material.mirror;
    return r;
}

const QuadCache::Entry& QuadCache::get(const ShadeContext& ctx, FragmentBatch& batch, TriangleId id, int qx, int qy) {
    for (int i = 0; i < count; ++i)
        if (entries[i].id == id) return entries[i];
    const Recent& r = set_up(ctx, batch, id);
    Entry& e = entries[count++];
    e.id = id;
    e.batch_index = r.batch_index;
    e.setup = r.setup;
    const TriangleRef& ref = batch.triangles[r.batch_index];
    e.weights = quad_weights(r.setup, ref, qx, qy, {ctx.view.width, ctx.view.height}, ctx.interpolation);
    e.duv = quad_uv_derivatives(e.weights, ref);
    return e;
}

namespace {

// Calls f on every per-fragment array of the batch.
template <class F> void for_each_array(FragmentBatch& b, F f) {
    f(b.x), f(b.y), f(b.position), f(b.normal), f(b.uv), f(b.duv_dx), f(b.duv_dy), f(b.material), f(b.object_id);
    f(b.eye_depth), f(b.corners), f(b.weights);
}

} // namespace

void FragmentBatch::begin(std::size_t capacity) {
    for_each_array(*this, [&](auto& v) { v.resize(capacity); });
    triangles.clear(), partial_quads.clear();
    triangles.reserve(capacity);  // references into it stay valid while a tile is gathered
    gathered = 0;
}

void FragmentBatch::end() {
    for_each_array(*this, [&](auto& v) { v.resize(gathered); });
}

void FragmentBatch::push(const Fragment& f, std::uint32_t corners_index) {
    std::size_t k = gathered++;
    x[k] = f.x, y[k] = f.y;
    position[k] = f.point.position, normal[k] = f.point.normal;
    uv[k] = f.point.uv, duv_dx[k] = f.point.duv_dx, duv_dy[k] = f.point.duv_dy;
    material[k] = f.point.material, object_id[k] = f.point.object_id;
    eye_depth[k] = f.eye_depth, corners[k] = corners_index, weights[k] = f.weights;
}

SurfacePoint FragmentBatch::point(std::size_t k) const {
    return {position[k], normal[k], uv[k], duv_dx[k], duv_dy[k], material[k], object_id[k]};
}

Fragment FragmentBatch::fragment(std::size_t k) const {
    return {x[k], y[k], point(k), eye_depth[k], &triangles[corners[k]], weights[k]};
}

namespace {

// Whether `image` is an output image of this size (make_output_image's AOVs, or none).
bool is_output_image(const Image& image, int width, int height, bool aovs) {
    if (image.width != width || image.height != height || image.aovs.size() != (aovs ? 4u : 0u)) return false;
    if (!aovs) return true;  // colour alone: nothing more to match
    for (const char* name : {"depth", "normal", "object_id", "uv"})
        if (!image.aovs.count(name)) return false;
    return true;
}

} // namespace

Image make_output_image(int width, int height, glm::vec3 background, Image recycled, bool aovs, bool cleared) {
    if (is_output_image(recycled, width, height, aovs)) {
        if (!cleared) return recycled;
        std::fill(recycled.rgba.begin(), recycled.rgba.end(), glm::vec4(background, 0.0f));
        for (auto& [name, aov] : recycled.aovs)
            std::fill(aov.data.begin(), aov.data.end(), name == "object_id" ? -1.0f : 0.0f);
        return recycled;
    }
    Image image(width, height, glm::vec4(background, 0.0f));
    if (!aovs) return image;
    image.add_aov("depth", {"Z"}, 0.0f);
    image.add_aov("normal", {"X", "Y", "Z"}, 0.0f);
    image.add_aov("object_id", {"id"}, -1.0f);
    image.add_aov("uv", {"U", "V"}, 0.0f);
    return image;
}

void clear_uncovered(const PixelRect& rect, const VisibilityBuffer& vis, glm::vec3 background,
                     const OutputChannels& out) {
    for (int y = rect.y0; y <= rect.y1; ++y)
        for (int x = rect.x0; x <= rect.x1; ++x) {
            if (vis.triangle[vis.index(x, y)] != VisibilityBuffer::none) continue;
            std::ptrdiff_t i = std::ptrdiff_t(y) * out.row_stride + x;
            out.rgba[i] = glm::vec4(background, 0.0f);
            if (!out.depth) continue;
            out.depth[i] = 0.0f;
            for (int c = 0; c < 3; ++c) out.normal[3 * i + c] = 0.0f;
            out.object_id[i] = -1.0f;
            out.uv[2 * i] = 0.0f, out.uv[2 * i + 1] = 0.0f;
        }
}

OutputChannels output_channels(Image& image) {
    if (image.aovs.empty()) return {image.width, image.width, image.rgba.data()};
    return {image.width,
            image.width,
            image.rgba.data(),
            image.aovs.at("depth").data.data(),
            image.aovs.at("normal").data.data(),
            image.aovs.at("object_id").data.data(),
            image.aovs.at("uv").data.data()};
}

Fragment make_fragment(const ShadeContext& ctx, const TriangleRef& t, const TriangleSetup& setup, int x, int y,
                       const UvDerivatives& duv) {
    glm::dvec3 b = screen_barycentrics(setup, t, x, y, {ctx.view.width, ctx.view.height});
    return make_fragment(ctx, t, setup, x, y, duv, b, varying_weights(b, setup.inv_w, ctx.interpolation));
}

Fragment make_fragment(const ShadeContext& ctx, const TriangleRef& t, const TriangleSetup& setup, int x, int y,
                       const UvDerivatives& duv, glm::dvec3 b, glm::dvec3 weights) {
    const Mesh& mesh = ctx.scene.meshes[std::size_t(t.tri.mesh)];
    Varyings v = interpolate(t, weights);
    Fragment f;
    f.x = x, f.y = y;
    f.point.position = v.world;
    f.point.normal = shading_normal(ctx, t, v, duv);
    f.point.uv = v.uv;
    f.point.duv_dx = duv.dx;
    f.point.duv_dy = duv.dy;
    f.point.material = mesh.material;
    f.point.object_id = mesh.object_id;
    f.eye_depth = float(eye_depth(b, setup.inv_w));
    f.corners = &t;
    f.weights = weights;
    return f;
}

namespace {

// The triangle ids of a tile's visibility buffer, read quad by quad. Copies of the buffer's fields, which the
// stores of gathering and shading could alias as far as the compiler knows: held in registers over the tile.
struct TileIds {
    PixelRect rect;  // the tile's pixels: `none` outside
    const TriangleId* data;
    std::ptrdiff_t width;
    int x0, y0;  // the buffer's first pixel

    TileIds(const PixelRect& r, const VisibilityBuffer& vis)
        : rect(r), data(vis.triangle.data()), width(vis.width), x0(vis.rect.x0), y0(vis.rect.y0) {}
    TriangleId at(int x, int y) const { return data[std::ptrdiff_t(y - y0) * width + (x - x0)]; }
    // The triangle seen at each lane of the quad at (qx, qy), whose two rows lie in `rect` when `rows`.
    void quad(int qx, int qy, bool rows, TriangleId (&id)[4]) const {
        if (rows && qx >= rect.x0 && qx + 1 <= rect.x1) {  // inside: every tile's quads but where an edge is odd
            const TriangleId* top = data + (std::ptrdiff_t(qy - y0) * width + (qx - x0));
            const TriangleId* bottom = top + width;
            id[0] = top[0], id[1] = top[1], id[2] = bottom[0], id[3] = bottom[1];
            return;
        }
        for (int k = 0; k < 4; ++k) {
            int x = qx + (k & 1), y = qy + (k >> 1);
            bool inside = x >= rect.x0 && x <= rect.x1 && y >= rect.y0 && y <= rect.y1;
            id[k] = inside ? at(x, y) : VisibilityBuffer::none;
        }
    }
};

// Appends lane k of a quad (quad_fragments.h) as append_quad_lanes appends each of a whole quad's.
void push_lane(FragmentBatch& b, const QuadLanes& q, int k, const QuadStamp& stamp) {
    std::size_t i = b.gathered++;
    b.x[i] = stamp.qx + (k & 1), b.y[i] = stamp.qy + (k >> 1);
    b.position[i] = q.world[k], b.normal[i] = q.normal[k], b.uv[i] = q.uv[k];
    b.duv_dx[i] = q.duv.dx, b.duv_dy[i] = q.duv.dy;
    b.material[i] = stamp.material, b.object_id[i] = stamp.object_id;
    b.eye_depth[i] = q.eye_depth[k], b.corners[i] = stamp.corners, b.weights[i] = q.w[k];
}

// The lanes `lanes` of a partly covered quad as fragments, and the quad as a PartialQuad.
void push_partial(FragmentBatch& b, const QuadLanes& q, unsigned lanes, const QuadStamp& stamp) {
    FragmentBatch::PartialQuad p;
    p.first = std::uint32_t(b.gathered);
    p.lanes = lanes;
    for (int k = 0; k < 4; ++k) p.position[k] = q.world[k], p.normal[k] = q.normal[k], p.uv[k] = q.uv[k];
    b.partial_quads.push_back(p);
    for (int k = 0; k < 4; ++k)
        if (lanes & (1u << k)) push_lane(b, q, k, stamp);
}

// Where shade_tile puts the whole quads it shades straight from their lanes, without the batch: up to `capacity`
// quads at a time, kept as what quad_lanes needs when gathered (their triangle, its setup, their pixel centres) and
// computed and shaded together, stage by stage over them as the batch is (quad_lanes of all, then the shadows,
// then the lighting): each stage is a chain of long latencies (divisions, square roots) that the next quad's
// overlaps only when they follow one another, as in one loop they do. Also the output, the quads' light
// visibilities, and how many fragments were shaded so.
struct DirectQuads {
    static constexpr std::size_t capacity = 16;
    struct Pending {
        QuadLanes q;  // computed by shade_pending
        QuadStamp stamp;
        const TriangleRef* triangle = nullptr;  // in the batch's triangles
        TriangleId id = 0;
        QuadCentres centres;
        std::uint8_t setup = 0;  // its triangle's setup: setups[setup]
        bool double_sided = false;  // its material's
    };
    const OutputChannels& out;
    std::vector<float>& visibility;  // capacity * 4 * lights
    Pending pending[capacity];
    TriangleSetup setups[capacity];  // of the pending quads' triangles, one per run of quads of one triangle
    // shade_pending's arguments for quad_lanes_many and the shadows' evaluator, kept here: as locals, each flush
    // zeroed all sixteen of each (their default member initialisers) before filling `count`.
    QuadInput inputs[capacity];
    QuadPoints points[capacity];
    TriangleId last_id = 0;          // the triangle of setups[setup_count - 1]
    std::size_t count = 0, setup_count = 0;
    std::uint64_t shaded = 0;
};

// Whether shade_tile may shade whole quads without the batch: no evaluator reads or writes a fragment of the batch
// but the shadows' (when it evaluates whole quads on their own) and the radiance evaluator (mirror materials
// alone, RadianceOut: such quads go through the batch).
bool shades_direct_quads(const EffectEvaluators& ev) {
    return !ev.shading_normal && !ev.projector_light && !ev.texture_footprint &&
           (!ev.light_visibility || ev.light_visibility.evaluate_quads);
}

bool gather_lanes(const ShadeContext& ctx, int qx, int qy, TriangleId id, unsigned lanes, QuadCache& quad,
                  FragmentBatch& batch);
void gather_pixels(const ShadeContext& ctx, int qx, int qy, TriangleId id, unsigned lanes, QuadCache& quad,
                   FragmentBatch& batch);

// quad_lanes of every pending quad, in one call (quad_lanes_many). A quad that quad_lanes leaves to make_fragment is
// gathered into the batch instead, as gather_quad would have gathered it, and dropped from the pending ones.
void compute_pending(const ShadeContext& ctx, DirectQuads& direct, QuadCache& quad, FragmentBatch& batch) {
    std::size_t kept = 0;
    QuadInput* in = direct.inputs;
    for (std::size_t j = 0; j < direct.count; ++j) {
        DirectQuads::Pending& p = direct.pending[j];
        in[j] = {&direct.setups[p.setup], p.triangle, &p.centres, p.double_sided, &p.q};
    }
    const std::uint32_t done = quad_lanes_many(in, direct.count, ctx.interpolation, ctx.view.eye);
    for (std::size_t j = 0; j < direct.count; ++j) {
        DirectQuads::Pending& p = direct.pending[j];
        if (done & (1u << j)) {
            if (kept != j) direct.pending[kept] = p;
            ++kept;
            continue;
        }
        quad.begin_quad();
        if (!gather_lanes(ctx, p.stamp.qx, p.stamp.qy, p.id, 15u, quad, batch))
            gather_pixels(ctx, p.stamp.qx, p.stamp.qy, p.id, 15u, quad, batch);
    }
    direct.count = kept;
    direct.setup_count = 0;
}

// The pending quads computed (compute_pending), shaded as shade_batch shades their fragments (the shadows'
// evaluation over whole quads, then shade_quad: the same bits) and written to their pixels.
void shade_pending(const ShadeContext& ctx, DirectQuads& direct, QuadCache& quad, FragmentBatch& batch) {
    compute_pending(ctx, direct, quad, batch);
    const std::size_t per_quad = 4 * ctx.scene.lights.size();
    const bool shadows = bool(ctx.evaluators.light_visibility);
    if (shadows && direct.count > 0) {
        static constexpr float ones[4] = {1.0f, 1.0f, 1.0f, 1.0f};
        for (std::size_t i = 0; i < direct.count * per_quad; i += 4)  // preset to 1, four at a time
            std::memcpy(direct.visibility.data() + i, ones, sizeof ones);
        QuadPoints* points = direct.points;  // every pending quad in one call: quad j's at j * per_quad
        for (std::size_t j = 0; j < direct.count; ++j)
            points[j] = {direct.pending[j].q.world, direct.pending[j].q.normal};
        ctx.evaluators.light_visibility(std::span<const QuadPoints>(points, direct.count),
                                        std::span<float>(direct.visibility).first(direct.count * per_quad));
    }
    const OutputChannels out = direct.out;  // a copy: the compiler need not reload it after each store
    auto surface = [&](std::size_t j) {
        const QuadLanes& q = direct.pending[j].q;
        return SurfaceQuad{q.world, q.normal, q.uv, q.duv.dx, q.duv.dy, direct.pending[j].stamp.material};
    };
    auto visibility = [&](std::size_t j, std::size_t quads) {  // of quads j .. j + quads - 1
        return shadows ? std::span<const float>(direct.visibility).subspan(j * per_quad, quads * per_quad)
                       : std::span<const float>();
    };
    for (std::size_t j = 0; j < direct.count;) {
        glm::vec3 colour[2][4];
        // Two successive quads of one material (most are of one triangle) shaded at once, in 8 lanes with AVX2.
        const std::size_t quads =
            j + 1 < direct.count && direct.pending[j + 1].stamp.material == direct.pending[j].stamp.material ? 2 : 1;
        if (quads == 2)
            shade_quad_pair(ctx.scene, surface(j), surface(j + 1), ctx.view.eye, visibility(j, 2), colour[0],
                            colour[1]);
        else
            shade_quad(ctx.scene, surface(j), ctx.view.eye, visibility(j, 1), colour[0]);
        for (std::size_t h = 0; h < quads; ++h, ++j) {
            const QuadLanes& q = direct.pending[j].q;
            const QuadStamp& stamp = direct.pending[j].stamp;
            write_quad_rgba(out, stamp.qx, stamp.qy, colour[h]);
            if (out.depth)
                for (int k = 0; k < 4; ++k)
                    write_aovs(out, std::ptrdiff_t(stamp.qy + (k >> 1)) * out.row_stride + stamp.qx + (k & 1),
                               q.eye_depth[k], q.normal[k], stamp.object_id, q.uv[k]);
        }
    }
    direct.shaded += 4 * direct.count;
    direct.count = 0;
}

// Keeps the whole quad at (qx, qy), seeing triangle `id`, among `direct`'s pending quads (computed four lanes at
// once and shaded by shade_pending) and returns true where it takes it: a mesh without a normal map, not a mirror
// whose radiance an evaluator gives. False, having added nothing, for the other meshes. Inline in the tile's loop:
// the common quad costs no call.
[[gnu::always_inline]] inline bool gather_direct(const ShadeContext& ctx, int qx, int qy, TriangleId id,
                                                 QuadCache& quad, FragmentBatch& batch, DirectQuads& direct) {
    const QuadCache::Recent& r = quad.set_up(ctx, batch, id);  // as get() would for the quad's first pixel
    if (r.normal_mapped || (r.mirror && ctx.evaluators.radiance)) return false;
    if (direct.setup_count == 0 || direct.last_id != id) {
        direct.setups[direct.setup_count++] = r.setup;
        direct.last_id = id;
    }
    DirectQuads::Pending& p = direct.pending[direct.count];
    p.triangle = &batch.triangles[r.batch_index];
    p.id = id;
    p.centres = batch.centres.quad(qx, qy);
    p.setup = std::uint8_t(direct.setup_count - 1);
    p.double_sided = r.double_sided;
    p.stamp = {qx, qy, r.material, r.object_id, r.batch_index};
    if (++direct.count == DirectQuads::capacity) shade_pending(ctx, direct, quad, batch);
    return true;
}

// The lanes `lanes` of the quad at (qx, qy), all seeing triangle `id` of a mesh without a normal map, computed four
// at once (quad_fragments.h), helper lanes included, gathered into the batch. Returns false, having added no
// fragment, for any other mesh or where quad_lanes leaves the quad to make_fragment.
bool gather_lanes(const ShadeContext& ctx, int qx, int qy, TriangleId id, unsigned lanes, QuadCache& quad,
                  FragmentBatch& batch) {
    const QuadCache::Recent& r = quad.set_up(ctx, batch, id);  // as get() would for the quad's first pixel
    if (r.normal_mapped) return false;
    const TriangleRef& t = batch.triangles[r.batch_index];
    QuadStamp stamp{qx, qy, r.material, r.object_id, r.batch_index};
    QuadCentres centres = batch.centres.quad(qx, qy);
    if (lanes == 15u)
        return append_quad_lanes(r.setup, t, centres, ctx.interpolation, ctx.view.eye, r.double_sided, stamp, batch);
    QuadLanes q;
    if (!quad_lanes(r.setup, t, centres, ctx.interpolation, ctx.view.eye, r.double_sided, q)) return false;
    push_partial(batch, q, lanes, stamp);
    return true;
}

// The lanes `lanes` of the quad at (qx, qy), all seeing triangle `id`, one make_fragment each.
void gather_pixels(const ShadeContext& ctx, int qx, int qy, TriangleId id, unsigned lanes, QuadCache& quad,
                   FragmentBatch& batch) {
    const QuadCache::Entry& e = quad.get(ctx, batch, id, qx, qy);
    const TriangleRef& t = batch.triangles[e.batch_index];
    for (int k = 0; k < 4; ++k) {
        if (!(lanes & (1u << k))) continue;
        int x = qx + (k & 1), y = qy + (k >> 1);
        if (k < 3)
            batch.push(make_fragment(ctx, t, e.setup, x, y, e.duv, e.weights.b[k], e.weights.w[k]), e.batch_index);
        else
            batch.push(make_fragment(ctx, t, e.setup, x, y, e.duv), e.batch_index);
    }
}

// Adds the covered pixels of the quad at (qx, qy) that lie in ids.rect to the batch (`rows`: both its rows do),
// triangle by triangle (in the order of their first lane).
void gather_quad(const ShadeContext& ctx, const TileIds& ids, bool rows, int qx, int qy, QuadCache& quad,
                 FragmentBatch& batch, DirectQuads* direct) {
    quad.begin_quad();
    TriangleId id[4];
    ids.quad(qx, qy, rows, id);
    if (id[0] == id[1] && id[0] == id[2] && id[0] == id[3]) {  // one triangle over the whole quad, or none
        if (id[0] == VisibilityBuffer::none) return;
        if (direct && gather_direct(ctx, qx, qy, id[0], quad, batch, *direct)) return;
        if (!gather_lanes(ctx, qx, qy, id[0], 15u, quad, batch)) gather_pixels(ctx, qx, qy, id[0], 15u, quad, batch);
        return;
    }
    unsigned done = 0;
    for (int k = 0; k < 4; ++k) {
        if (id[k] == VisibilityBuffer::none || (done & (1u << k))) continue;
        unsigned lanes = 0;
        for (int j = k; j < 4; ++j) lanes |= id[j] == id[k] ? 1u << j : 0u;
        done |= lanes;
        if (!gather_lanes(ctx, qx, qy, id[k], lanes, quad, batch))
            gather_pixels(ctx, qx, qy, id[k], lanes, quad, batch);
    }
}

// Runs the plan's evaluators over the batch into the scratch's outputs (presets first).
void evaluate(const ShadeContext& ctx, ShadeScratch& s, std::size_t lights) {
    std::size_t n = s.batch.size();
    const EffectEvaluators& ev = ctx.evaluators;
    if (ev.shading_normal) ev.shading_normal(s.batch, {s.batch.normal, s.batch.partial_quads});
    if (ev.light_visibility) {
        s.visibility.assign(n * lights, 1.0f);
        ev.light_visibility(s.batch, s.visibility);
    }
    if (ev.projector_light) {
        s.projected.assign(n * max_projectors, glm::vec3(0.0f));
        ev.projector_light(s.batch, s.projected);
    }
    if (ev.texture_footprint) {
        s.duv_dx.assign(n, glm::vec2(0.0f)), s.duv_dy.assign(n, glm::vec2(0.0f)), s.footprint_lent.assign(n, 0);
        ev.texture_footprint(s.batch, {s.duv_dx, s.duv_dy, s.footprint_lent});
    }
    s.override.assign(n, 0);
    if (ev.radiance) {
        s.radiance.assign(n, glm::vec3(0.0f));
        ev.radiance(s.batch, {s.radiance, s.override});
    }
}

// gather_tile, the whole quads that `direct` takes shaded and written instead of gathered.
void gather_tile_direct(const ShadeContext& ctx, const PixelRect& rect, const VisibilityBuffer& vis,
                        FragmentBatch& batch, DirectQuads* direct) {
    batch.begin(rect.empty() ? 0 : std::size_t(rect.x1 - rect.x0 + 1) * std::size_t(rect.y1 - rect.y0 + 1));
    batch.centres.set(rect, {ctx.view.width, ctx.view.height});
    QuadCache quad;
    quad.begin_quad(true);
    const TileIds ids(rect, vis);
    const PixelRect& r = ids.rect;
    for (int qy = r.y0 & ~1; qy <= r.y1; qy += 2) {
        bool rows = qy >= r.y0 && qy + 1 <= r.y1;
        for (int qx = r.x0 & ~1; qx <= r.x1; qx += 2) gather_quad(ctx, ids, rows, qx, qy, quad, batch, direct);
    }
    if (direct) shade_pending(ctx, *direct, quad, batch);
    batch.end();
}

} // namespace

void gather_tile(const ShadeContext& ctx, const PixelRect& rect, const VisibilityBuffer& vis, FragmentBatch& batch) {
    gather_tile_direct(ctx, rect, vis, batch, nullptr);
}

namespace {

// Fragment k's colour: shade() unless an evaluator overrides it.
glm::vec3 shade_fragment(const ShadeContext& ctx, const ShadeScratch& s, std::size_t k, std::size_t lights,
                         std::size_t projectors) {
    if (s.override[k]) return s.radiance[k];
    const EffectEvaluators& ev = ctx.evaluators;
    std::span<const float> vis;
    if (ev.light_visibility) vis = std::span<const float>(s.visibility).subspan(k * lights, lights);
    std::span<const glm::vec3> proj;
    if (ev.projector_light) proj = std::span<const glm::vec3>(s.projected).subspan(k * max_projectors, projectors);
    SurfacePoint p = s.batch.point(k);
    if (ev.texture_footprint && s.footprint_lent[k])
        p.duv_dx = s.duv_dx[k], p.duv_dy = s.duv_dy[k], p.footprint_mean = ev.footprint_mean;
    return shade(ctx.scene, p, ctx.view.eye, vis, proj);
}

// Whether fragments [k, k + 4) are for shade_quad: four of one material with the same uv derivatives (bit for bit),
// as the pixels of a quad that one triangle covers are, each shaded by shade() (no override) without projector
// light or a lent texture footprint.
bool shaded_as_quad(const ShadeContext& ctx, const ShadeScratch& s, std::size_t k) {
    const FragmentBatch& b = s.batch;
    if (k + 4 > b.size() || ctx.evaluators.projector_light || ctx.evaluators.texture_footprint) return false;
    if (s.override[k] | s.override[k + 1] | s.override[k + 2] | s.override[k + 3]) return false;
    for (std::size_t i = k + 1; i < k + 4; ++i)
        if (b.material[i] != b.material[k] || std::memcmp(&b.duv_dx[i], &b.duv_dx[k], sizeof(glm::vec2)) != 0 ||
            std::memcmp(&b.duv_dy[i], &b.duv_dy[k], sizeof(glm::vec2)) != 0)
            return false;
    return true;
}

// Shades and writes fragments [k, k + 4) with shade_quad, which gives shade()'s bits.
void shade_quad_at(const ShadeContext& ctx, const OutputChannels& out, const ShadeScratch& s, std::size_t k,
                   std::size_t lights) {
    const FragmentBatch& b = s.batch;
    SurfaceQuad q{b.position.data() + k, b.normal.data() + k, b.uv.data() + k, b.duv_dx[k], b.duv_dy[k], b.material[k]};
    std::span<const float> vis;
    if (ctx.evaluators.light_visibility) vis = std::span<const float>(s.visibility).subspan(k * lights, 4 * lights);
    glm::vec3 colour[4];
    shade_quad(ctx.scene, q, ctx.view.eye, vis, colour);
    for (std::size_t i = 0; i < 4; ++i) write(out, b, k + i, colour[i]);
}

// Whether the partly covered quad p is for shade_quad: no projector light, no lent texture footprint and no
// override of its fragments (its fragments share their material and uv derivatives by construction).
bool partial_shaded_as_quad(const ShadeContext& ctx, const ShadeScratch& s, const FragmentBatch::PartialQuad& p) {
    if (ctx.evaluators.projector_light || ctx.evaluators.texture_footprint) return false;
    std::size_t n = std::size_t(std::popcount(p.lanes));
    for (std::size_t j = 0; j < n; ++j)
        if (s.override[p.first + j]) return false;
    return true;
}

// Shades the four lanes of the partly covered quad p with shade_quad (each lane shade()'s bits) and writes its
// fragments. Returns how many. The helper lanes are given visibility 0, so that no light is computed for them.
std::size_t shade_partial(const ShadeContext& ctx, const OutputChannels& out, ShadeScratch& s,
                          const FragmentBatch::PartialQuad& p, std::size_t lights) {
    const FragmentBatch& b = s.batch;
    SurfaceQuad q{p.position, p.normal, p.uv, b.duv_dx[p.first], b.duv_dy[p.first], b.material[p.first]};
    s.quad_visibility.assign(4 * lights, 0.0f);
    bool evaluated = bool(ctx.evaluators.light_visibility);  // else every light is visible: factor 1, as shade()'s
    for (std::size_t k = 0, j = p.first; k < 4; ++k) {
        if (!(p.lanes & (1u << k))) continue;
        float* lane = s.quad_visibility.data() + k * lights;  // data(): lights may be 0
        if (evaluated)
            std::copy_n(s.visibility.data() + j * lights, lights, lane);
        else
            std::fill_n(lane, lights, 1.0f);
        ++j;
    }
    glm::vec3 colour[4];
    shade_quad(ctx.scene, q, ctx.view.eye, s.quad_visibility, colour);
    std::size_t j = p.first;
    for (int k = 0; k < 4; ++k)
        if (p.lanes & (1u << k)) write(out, b, j++, colour[k]);
    return j - p.first;
}

} // namespace

std::uint64_t shade_batch(const ShadeContext& ctx, const OutputChannels& out, ShadeScratch& s) {
    std::size_t lights = ctx.scene.lights.size();
    std::size_t projectors = std::min(ctx.scene.projectors.size(), max_projectors);
    evaluate(ctx, s, lights);
    const std::vector<FragmentBatch::PartialQuad>& partial = s.batch.partial_quads;
    std::size_t p = 0;
    for (std::size_t k = 0; k < s.batch.size();) {
        while (p < partial.size() && partial[p].first < k) ++p;  // shaded with the quad before it
        if (p < partial.size() && partial[p].first == k && partial_shaded_as_quad(ctx, s, partial[p])) {
            k += shade_partial(ctx, out, s, partial[p++], lights);
        } else if (shaded_as_quad(ctx, s, k)) {
            shade_quad_at(ctx, out, s, k, lights);
            k += 4;
        } else {
            write(out, s.batch, k, shade_fragment(ctx, s, k, lights, projectors));
            ++k;
        }
    }
    return s.batch.size();
}

std::uint64_t shade_tile(const ShadeContext& ctx, const PixelRect& rect, const VisibilityBuffer& vis,
                         const OutputChannels& out, ShadeScratch& scratch) {
    if (!shades_direct_quads(ctx.evaluators)) {
        gather_tile(ctx, rect, vis, scratch.batch);
        return shade_batch(ctx, out, scratch);
    }
    scratch.quad_visibility.resize(DirectQuads::capacity * 4 * ctx.scene.lights.size());
    DirectQuads direct{out, scratch.quad_visibility, {}, {}, {}, {}};
    gather_tile_direct(ctx, rect, vis, scratch.batch, &direct);
    return direct.shaded + shade_batch(ctx, out, scratch);
}

} // namespace rt::raster
