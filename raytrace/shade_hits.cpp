#include "raytrace/shade_hits.h"

#include "core/normal_map.h"
#include "core/shade_quad.h"
#include "core/shading.h"
#include "core/timing.h"
#include "raytrace/reflection_rays.h"
#include "raytrace/texture_masks.h"

#include <glm/geometric.hpp>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>

namespace rt {

namespace {

double ns_since(Clock::time_point start) {
    return std::chrono::duration<double, std::nano>(Clock::now() - start).count();
}

// Runs `step` and adds its thread time to `ns`.
template <class Step>
void timed_ns(double& ns, Step&& step) {
    Clock::time_point start = Clock::now();
    step();
    ns += ns_since(start);
}

// Only a textured or normal-mapped surface needs its footprint (the lod of its texture lookups).
bool needs_footprint(const TruthContext& context, const RayHit& hit) {
    if (!context.plan.texture && !context.plan.normal_map) return false;
    const Mesh& mesh = context.scene.meshes[hit.mesh];
    const Material& m = context.scene.materials[std::size_t(mesh.material)];
    return (m.diffuse_texture >= 0 || m.normal_texture >= 0) && !mesh.uvs.empty();
}

// Whether any evaluator casts rays from the hits (and so needs their geometric normals).
bool casts_secondary_rays(const EffectPlan& plan) { return plan.shadow || plan.projector || plan.reflection; }

// Mask "normal_mapped" (15.2): the visible surface has a normal map or is a height field's fine mesh.
float normal_mapped_mask(const Scene& scene, const RayHit& hit) {
    const Mesh& mesh = scene.meshes[hit.mesh];
    const std::vector<int>& fields = scene.built.height_field_objects;
    bool fine = std::binary_search(fields.begin(), fields.end(), mesh.object_id);
    return fine || is_normal_mapped(scene, mesh) ? 1.0f : 0.0f;
}

// Eye-space depth: distance along the view axis.
float view_depth(glm::dvec3 view_axis, const TracedRay& ray, float t) {
    return float(double(t) * glm::dot(glm::dvec3(ray.direction), view_axis));
}

// Where each pixel's values go: the image's colour and AOV arrays, looked up once (the map is not touched by
// the shading threads).
struct TruthTargets {
    glm::vec4* rgba;
    float* depth;
    float* normal;
    float* object_id;
    float* uv;
    float* shadow;  // null without shadows in the plan
    float* projector_lit;       // null without a projector in the plan
    float* projector_occluded;  // null without a projector in the plan
    float* mirror;              // null without reflections in the plan
    float* normal_mapped;  // null without normal maps in the plan
    float* mirror_shadow;              // null without both reflections and shadows in the plan
    float* mirror_projector_lit;       // null without both reflections and a projector in the plan
    float* mirror_projector_occluded;  // likewise
    float* mirror_reaches = nullptr;   // optional: the object id each mirror pixel's reflected path reaches
    float* texel_footprint = nullptr;  // null without textures in the plan (texture_masks.h)
};

float* aov_or_null(Image& image, const char* name) {
    return image.aovs.count(name) ? image.aovs.at(name).data.data() : nullptr;
}

TruthTargets targets(Image& image) {
    return {image.rgba.data(), image.aovs.at("depth").data.data(), image.aovs.at("normal").data.data(),
            image.aovs.at("object_id").data.data(), image.aovs.at("uv").data.data(),
            aov_or_null(image, "shadow"), aov_or_null(image, "projector_lit"),
            aov_or_null(image, "projector_occluded"), aov_or_null(image, "mirror"),
            aov_or_null(image, "normal_mapped"), aov_or_null(image, "mirror_shadow"),
            aov_or_null(image, "mirror_projector_lit"), aov_or_null(image, "mirror_projector_occluded")};
}

// The surface AOVs of a hit pixel but texel_footprint (finish_hits writes it; its colour and masks are written by the
// evaluators' results).
void write_surface(const TruthContext& context, const TruthTargets& t, std::size_t i, const SurfaceHit& h) {
    t.depth[i] = view_depth(context.differentials.view_axis, h.ray, h.hit.t);
    t.normal[3 * i + 0] = h.point.normal.x;
    t.normal[3 * i + 1] = h.point.normal.y;
    t.normal[3 * i + 2] = h.point.normal.z;
    t.object_id[i] = float(h.point.object_id);
    t.uv[2 * i + 0] = h.point.uv.x;
    t.uv[2 * i + 1] = h.point.uv.y;
    if (t.normal_mapped) t.normal_mapped[i] = normal_mapped_mask(context.scene, h.hit);
}

// Asks for the lines of the tile's rows of every target, to be written, before its rays are traced: the image is
// larger than the caches, and each pixel's stores would otherwise wait for their lines to be read in.
void prefetch_targets(const TruthTargets& t, const Tile& tile, int width) {
    auto rows = [&](const void* target, std::size_t pixel_bytes) {
        if (!target) return;
        std::size_t row_bytes = std::size_t(tile.width) * pixel_bytes;
        for (int y = 0; y < tile.height; ++y) {
            std::size_t first = std::size_t(tile.y0 + y) * std::size_t(width) + std::size_t(tile.x0);
            const char* row = static_cast<const char*>(target) + first * pixel_bytes;
            for (std::size_t b = 0; b < row_bytes; b += 64) __builtin_prefetch(row + b, 1);
            __builtin_prefetch(row + row_bytes - 1, 1);
        }
    };
    rows(t.rgba, sizeof(glm::vec4));
    for (float* mask : {t.depth, t.object_id, t.shadow, t.projector_lit, t.projector_occluded, t.mirror,
                        t.normal_mapped, t.texel_footprint})
        rows(mask, sizeof(float));
    rows(t.normal, 3 * sizeof(float));
    rows(t.uv, 2 * sizeof(float));
}

void write_light(const TruthTargets& t, std::size_t i, const DirectLight& d) {
    t.rgba[i] = glm::vec4(d.radiance, 1.0f);
    if (t.shadow) t.shadow[i] = d.shadow;
    if (t.projector_lit) t.projector_lit[i] = d.projector_lit;
    if (t.projector_occluded) t.projector_occluded[i] = d.projector_occluded;
}

// A tile's mirror hits as a MirrorBatch (core/evaluators.h), seen from their rays' origins.
struct MirrorPoints {
    std::vector<glm::vec3> position, normal, geometric_normal, eye;
    std::vector<int> material, object;

    MirrorBatch batch(std::span<const SurfaceHit> hits) {
        position.clear(), normal.clear(), geometric_normal.clear(), eye.clear(), material.clear(), object.clear();
        for (const SurfaceHit& h : hits) {
            position.push_back(h.point.position), normal.push_back(h.point.normal);
            geometric_normal.push_back(h.geometric_normal), eye.push_back(h.ray.origin);
            material.push_back(h.point.material), object.push_back(h.point.object_id);
        }
        return {PointBatch{position, normal, geometric_normal}, eye, material, object};
    }
};

// A tile's textured hits as a TexturePointBatch (core/evaluators.h), with their indices among the hits and the
// footprints the lent evaluator gives them.
struct TexturePoints {
    std::vector<std::size_t> hit;
    std::vector<glm::vec3> corner;
    std::vector<glm::vec2> uv, duv_dx, duv_dy;
    std::vector<glm::ivec2> pixel;

    void clear() { hit.clear(), corner.clear(), uv.clear(), duv_dx.clear(), duv_dy.clear(), pixel.clear(); }
    void add(const Scene& scene, const HitBuffer& hits, std::size_t k, int width) {
        const RayHit& h = hits.hits[k].hit;
        const Mesh& mesh = scene.meshes[h.mesh];
        const std::uint32_t* vertex = mesh.indices.data() + 3 * std::size_t(h.triangle);
        for (int i = 0; i < 3; ++i) corner.push_back(mesh.positions[vertex[i]]), uv.push_back(mesh.uvs[vertex[i]]);
        std::size_t i = hits.index[k];
        hit.push_back(k), pixel.emplace_back(int(i % std::size_t(width)), int(i / std::size_t(width)));
    }
};

// One thread's scratch space, reused from tile to tile, and its tallies.
struct TileWork {
    TileRays traced;
    TriangleCache triangles;  // the facts of the triangles the thread's primary rays hit
    HitBuffer ordinary, mirrors;  // the tile's hits by kind, each with its image index
    std::vector<DirectLight> lit;
    std::vector<glm::vec3> mirrored;
    std::vector<DirectLight> seen;  // what the mirrors show (its masks)
    ReflectionScratch reflection;   // the mirrors' reflected rays
    MirrorPoints lent_mirrors;      // the mirrors as a MirrorBatch, for a lent mirror-radiance evaluator
    TexturePoints lent_textures;    // the textured hits as a TexturePointBatch, for a lent footprint evaluator
    std::vector<glm::vec3> mask_radiance;  // dropped: the reflected paths traced for the masks alone
    LightScratch scratch;
    std::vector<std::uint32_t> block_of;     // the 4x4 block of each ordinary hit, tile-local, row by row
    std::vector<std::uint32_t> block_start;  // scratch of block_order()
    std::vector<std::uint32_t> order;        // the ordinary hits block by block (block_order)
    EvaluatorTally tally;
    double ns = 0.0;  // thread time of the tiles
};

// Finishes a tile's hits (finish_surface_hit) and writes their surface AOVs, each step in its own loop over the
// hits: a hit's chain of square root, log2 (its lod) and exp2 (its texel_footprint) then overlaps the next hits'
// instead of waiting inside one long loop body.
void finish_hits(const TruthContext& context, const TruthTargets& out, HitBuffer& hits) {
    for (std::size_t k = 0; k < hits.count; ++k) finish_surface_hit(context.scene, hits.hits[k]);
    for (std::size_t k = 0; k < hits.count; ++k) write_surface(context, out, hits.index[k], hits.hits[k]);
    if (!out.texel_footprint) return;
    for (std::size_t k = 0; k < hits.count; ++k)
        out.texel_footprint[hits.index[k]] = texel_footprint(context.scene, hits.hits[k].point);
}

// Whether a primary hit's diffuse texture takes a lent footprint: a diffuse texture and uvs.
bool lends_footprint(const TruthContext& context, const RayHit& hit) {
    const Mesh& mesh = context.scene.meshes[hit.mesh];
    return context.scene.materials[std::size_t(mesh.material)].diffuse_texture >= 0 && !mesh.uvs.empty();
}

// The lent evaluator's footprint for the diffuse texture of the tile's textured hits (after finish_hits, so that
// their normal maps and masks keep the truth's): their duv_dx, duv_dy and diffuse lod, with the material's filter.
void lent_footprints(const TruthContext& context, HitBuffer& hits, TexturePoints& points) {
    points.clear();
    for (std::size_t k = 0; k < hits.count; ++k)
        if (lends_footprint(context, hits.hits[k].hit)) points.add(context.scene, hits, k, context.camera.camera.width);
    if (points.hit.empty()) return;
    points.duv_dx.resize(points.hit.size()), points.duv_dy.resize(points.hit.size());
    context.lent_texture(TexturePointBatch{points.corner, points.uv, points.pixel}, {points.duv_dx, points.duv_dy});
    for (std::size_t j = 0; j < points.hit.size(); ++j) {
        SurfacePoint& p = hits.hits[points.hit[j]].point;
        const Texture& tex =
            context.scene.textures[std::size_t(context.scene.materials[std::size_t(p.material)].diffuse_texture)];
        p.duv_dx = points.duv_dx[j], p.duv_dy = points.duv_dy[j], p.footprint_mean = false;
        p.diffuse_lod = texture_lod(tex, p.duv_dx, p.duv_dy);
    }
}

// Traces one tile, writes its background pixels and surface AOVs, and sorts its hits into `work`, row by row
// (the image's memory order). Notes each ordinary hit's 4x4 pixel block for block_order(). The hits' surfaces
// are made in the three steps of hit.h, steps 1 and 2 in one loop over the hits (their normals and footprints
// batched eight at a time: one hit's divisions overlap the next's) while the hit triangle's facts are at hand
// (on a mesh of millions of triangles the cache would no longer hold them in a second loop), step 3 in another.
void trace_tile_hits(const TruthContext& context, TraceMode mode, const Tile& tile, const TruthTargets& out,
                     TileWork& work) {
    trace_primary_tile(context.embree, context.camera, mode, tile, work.traced);
    work.triangles.prefetch(context.scene, work.traced.hits);
    std::size_t pixels = std::size_t(tile.width) * std::size_t(tile.height);
    work.ordinary.reset(pixels), work.mirrors.reset(pixels);
    work.block_of.resize(pixels);
    bool with_ng = casts_secondary_rays(context.plan);
    NormalBatch normals;
    FootprintBatch footprints(context.differentials);
    int width = context.camera.camera.width, blocks_per_row = (tile.width + 3) / 4;
    for (int y = 0; y < tile.height; ++y) {
        for (int x = 0; x < tile.width; ++x) {
            std::size_t k = std::size_t(y) * std::size_t(tile.width) + std::size_t(x);
            std::size_t i = std::size_t(tile.y0 + y) * std::size_t(width) + std::size_t(tile.x0 + x);
            const TracedRay& ray = work.traced.rays[k];
            const RayHit& hit = work.traced.hits[k];
            if (!hit.hit()) {
                out.rgba[i] = glm::vec4(environment_radiance(context.scene, ray.direction, context.environment), 0.0f);
                continue;
            }
            bool footprint = needs_footprint(context, hit);
            TriangleFacts& facts = work.triangles.facts(context.scene, hit, footprint);
            const Material& material = context.scene.materials[std::size_t(facts.tri.mesh->material)];
            bool mirror = context.plan.reflection && material.mirror;
            if (!mirror) work.block_of[work.ordinary.count] = std::uint32_t((y / 4) * blocks_per_row + x / 4);
            SurfaceHit& h = (mirror ? work.mirrors : work.ordinary).add(i);
            surface_hit_base(context.scene, facts, ray, hit, with_ng, h, &normals);
            if (footprint) footprints.add(facts, h);  // primary_footprint(); the hit stays in place
        }
    }
    normals.flush();
    footprints.flush();
    for (HitBuffer* hits : {&work.ordinary, &work.mirrors}) {
        finish_hits(context, out, *hits);
        if (context.lent_texture) lent_footprints(context, *hits, work.lent_textures);
    }
}

// The tile's ordinary hits 4x4 pixel block by block (row by row within a block), as indices into them: a
// counting sort of their block numbers, so each packet of 16 shadow rays holds neighbours in both directions.
void block_order(TileWork& work, int blocks) {
    std::size_t n = work.ordinary.count;
    work.block_start.assign(std::size_t(blocks) + 1, 0);
    for (std::size_t k = 0; k < n; ++k) ++work.block_start[work.block_of[k] + 1];
    for (int b = 0; b < blocks; ++b) work.block_start[std::size_t(b) + 1] += work.block_start[std::size_t(b)];
    work.order.resize(n);
    for (std::size_t k = 0; k < n; ++k) work.order[work.block_start[work.block_of[k]]++] = std::uint32_t(k);
}

// The lent evaluator's radiance of the tile's mirror hits into work.mirrored; with `masks_seen`, their reflected
// paths traced for work.seen alone (their radiance and secondary rays dropped, their reflected rays tallied as
// mirror_mask_rays).
void lent_mirror_radiance(const TruthContext& context, bool masks_seen, TileWork& work) {
    work.mirrored.resize(work.mirrors.count);
    context.lent_reflection(work.lent_mirrors.batch(work.mirrors.span()), work.mirrored);
    if (!masks_seen) return;
    EvaluatorTally masks;
    timed_ns(work.tally.reflection_ns, [&] {
        mirror_radiance(context, work.mirrors.span(), 1, work.reflection, work.mask_radiance, masks, &work.seen);
    });
    work.tally.mirror_mask_rays += masks.reflection_rays;
}

// Evaluates the sorted hits of one tile, batch by batch, and writes their colours and masks.
void shade_tile_hits(const TruthContext& context, const TruthTargets& out, TileWork& work) {
    direct_light(context, work.ordinary.span(), work.scratch, work.lit, work.tally, work.order);
    for (std::size_t k = 0; k < work.lit.size(); ++k) write_light(out, work.ordinary.index[k], work.lit[k]);
    if (work.mirrors.count == 0) return;
    bool masks_seen = out.mirror_shadow || out.mirror_projector_lit || out.mirror_reaches;
    if (context.lent_reflection) {
        lent_mirror_radiance(context, masks_seen, work);
    } else {
        timed_ns(work.tally.reflection_ns, [&] {
            mirror_radiance(context, work.mirrors.span(), 1, work.reflection, work.mirrored, work.tally,
                            masks_seen ? &work.seen : nullptr);
        });
    }
    for (std::size_t k = 0; k < work.mirrored.size(); ++k) {
        std::size_t i = work.mirrors.index[k];
        out.rgba[i] = glm::vec4(work.mirrored[k], 1.0f);
        out.mirror[i] = 1.0f;
        if (out.mirror_shadow) out.mirror_shadow[i] = work.seen[k].shadow;
        if (out.mirror_reaches) out.mirror_reaches[i] = work.seen[k].object;
        if (out.mirror_projector_lit) {
            out.mirror_projector_lit[i] = work.seen[k].projector_lit;
            out.mirror_projector_occluded[i] = work.seen[k].projector_occluded;
        }
    }
}

// The lent shadow evaluator on the hits: scratch.shadow's visibility (preset 1) and its mask "shadow" where a
// shadow-casting light reaches less than half.
// The hits as a PointBatch, in scratch.
PointBatch point_batch(std::span<const SurfaceHit> hits, LightScratch& scratch) {
    scratch.position.clear(), scratch.normal.clear(), scratch.geometric_normal.clear();
    for (const SurfaceHit& h : hits) {
        scratch.position.push_back(h.point.position);
        scratch.normal.push_back(h.point.normal);
        scratch.geometric_normal.push_back(h.geometric_normal);
    }
    return {scratch.position, scratch.normal, scratch.geometric_normal};
}

void lent_shadow_visibility(const TruthContext& context, std::span<const SurfaceHit> hits, LightScratch& scratch) {
    std::size_t lights = context.scene.lights.size();
    PointBatch points = point_batch(hits, scratch);
    ShadowBatch& out = scratch.shadow;
    out.visibility.assign(hits.size() * lights, 1.0f);
    out.shadowed.assign(hits.size(), 0);
    out.rays = 0;
    context.lent_shadow(points, out.visibility);
    for (std::size_t i = 0; i < hits.size(); ++i)
        for (std::size_t l = 0; l < lights; ++l)
            if (out.visibility[i * lights + l] < 0.5f) out.shadowed[i] = 1;
}

// The hits as a TrianglePointBatch, in scratch: the world-space corners of the triangles they hit and their
// barycentric weights, (1 - u - v, u, v).
TrianglePointBatch triangle_point_batch(const Scene& scene, std::span<const SurfaceHit> hits, LightScratch& scratch) {
    PointBatch points = point_batch(hits, scratch);
    scratch.corner.resize(3 * hits.size());
    scratch.weights.resize(hits.size());
    for (std::size_t k = 0; k < hits.size(); ++k) {
        const RayHit& hit = hits[k].hit;
        const Mesh& mesh = scene.meshes[hit.mesh];
        for (std::size_t i = 0; i < 3; ++i)
            scratch.corner[3 * k + i] = mesh.positions[mesh.indices[3 * std::size_t(hit.triangle) + i]];
        scratch.weights[k] = {1.0 - double(hit.u) - double(hit.v), double(hit.u), double(hit.v)};
    }
    return {points, scratch.corner, scratch.weights};
}

// scratch.projector as trace_projector_rays() leaves it for n hits that no projector reaches, with no ray.
void no_projector_rays(const Scene& scene, std::size_t n, ProjectorBatch& out) {
    out.projectors = std::min(scene.projectors.size(), max_projectors);
    out.projected.assign(n * out.projectors, glm::vec3(0.0f));
    out.lit.assign(n, 0);
    out.occluded.assign(n, 0);
    out.rays = 0;
}

// The lent evaluator's projected texels of the hits in place of the exact mapping's in scratch.projector, whose
// masks (traced before) stay the truth's.
void lent_projector_light(const TruthContext& context, std::span<const SurfaceHit> hits, LightScratch& scratch) {
    scratch.lent_projected.assign(hits.size() * max_projectors, glm::vec3(0.0f));
    context.lent_projector(triangle_point_batch(context.scene, hits, scratch), scratch.lent_projected);
    ProjectorBatch& out = scratch.projector;
    for (std::size_t i = 0; i < hits.size(); ++i)
        for (std::size_t j = 0; j < out.projectors; ++j)
            out.projected[i * out.projectors + j] = scratch.lent_projected[i * max_projectors + j];
}

// Whether hits i .. i + 3 can be shaded together (shade_points): one material, each seen from its ray's origin
// (the eye for primary hits, its mirror point for a reflected ray's).
bool shades_four(std::span<const SurfaceHit> hits, std::size_t i) {
    if (i + 4 > hits.size()) return false;
    int material = hits[i].point.material;
    return hits[i + 1].point.material == material && hits[i + 2].point.material == material &&
           hits[i + 3].point.material == material;
}

// direct_light()'s results for hits i .. i + 3, their shading in four lanes: the bits of shade() per hit.
void shade_four(const TruthContext& context, std::span<const SurfaceHit> hits, const LightScratch& scratch,
                std::size_t i, std::vector<DirectLight>& out) {
    std::size_t lights = context.scene.lights.size(), projectors = scratch.projector.projectors;
    std::span<const float> visibility;
    if (context.plan.shadow)
        visibility = std::span<const float>(scratch.shadow.visibility).subspan(i * lights, 4 * lights);
    std::span<const glm::vec3> projected;
    if (context.plan.projector)
        projected = std::span<const glm::vec3>(scratch.projector.projected).subspan(i * projectors, 4 * projectors);
    const SurfacePoint* points[4] = {&hits[i].point, &hits[i + 1].point, &hits[i + 2].point, &hits[i + 3].point};
    const glm::vec3 eyes[4] = {hits[i].ray.origin, hits[i + 1].ray.origin, hits[i + 2].ray.origin,
                               hits[i + 3].ray.origin};
    glm::vec3 radiance[4];
    shade_points(context.scene, points, eyes, visibility, radiance, projected);
    for (std::size_t k = 0; k < 4; ++k) {
        DirectLight& d = out[i + k];
        d.radiance = radiance[k];
        if (context.plan.shadow) d.shadow = scratch.shadow.shadowed[i + k] ? 1.0f : 0.0f;
        if (context.plan.projector) {
            d.projector_lit = scratch.projector.lit[i + k] ? 1.0f : 0.0f;
            d.projector_occluded = scratch.projector.occluded[i + k] ? 1.0f : 0.0f;
        }
        d.object = float(hits[i + k].point.object_id);
    }
}

} // namespace

void direct_light(const TruthContext& context, std::span<const SurfaceHit> hits, LightScratch& scratch,
                  std::vector<DirectLight>& out, EvaluatorTally& tally, std::span<const std::uint32_t> order) {
    const Scene& scene = context.scene;
    out.resize(hits.size());
    const EmbreeScene& occluders = context.casters ? *context.casters : context.embree;
    if (context.plan.shadow && context.lent_shadow) {  // 15.5.2's approximation, lent (attribution)
        timed_ns(tally.shadow_ns, [&] { lent_shadow_visibility(context, hits, scratch); });
    } else if (context.plan.shadow) {  // 15.5.2's truth
        timed_ns(tally.shadow_ns, [&] { trace_shadow_rays(occluders, scene, hits, scratch.shadow, order); });
        tally.shadow_rays += scratch.shadow.rays;
    }
    if (context.plan.projector && context.lent_projector && !context.projector_masks) {
        no_projector_rays(scene, hits.size(), scratch.projector);
    } else if (context.plan.projector) {  // 15.4's truth: the mapping at the exact hit, in double
        timed_ns(tally.projector_ns, [&] {
            trace_projector_rays(occluders, scene, context.projector_matrices, hits, scratch.projector);
        });
        (context.lent_projector ? tally.projector_mask_rays : tally.projector_rays) += scratch.projector.rays;
    }
    if (context.plan.projector && context.lent_projector) lent_projector_light(context, hits, scratch);  // 15.4 approx
    std::size_t lights = scene.lights.size(), projectors = scratch.projector.projectors;
    for (std::size_t i = 0; i < hits.size();) {
        if (shades_four(hits, i)) {
            shade_four(context, hits, scratch, i, out);
            i += 4;
            continue;
        }
        std::span<const float> visibility;
        std::span<const glm::vec3> projected;
        DirectLight& d = out[i];
        if (context.plan.shadow) {
            visibility = std::span<const float>(scratch.shadow.visibility).subspan(i * lights, lights);
            d.shadow = scratch.shadow.shadowed[i] ? 1.0f : 0.0f;
        }
        if (context.plan.projector) {
            projected = std::span<const glm::vec3>(scratch.projector.projected).subspan(i * projectors, projectors);
            d.projector_lit = scratch.projector.lit[i] ? 1.0f : 0.0f;
            d.projector_occluded = scratch.projector.occluded[i] ? 1.0f : 0.0f;
        }
        d.object = float(hits[i].point.object_id);
        d.radiance = shade(scene, hits[i].point, hits[i].ray.origin, visibility, projected);
        ++i;
    }
}

Image empty_truth_image(const Scene& scene, const EffectPlan& plan) {
    const Camera& c = scene.camera;
    Image image(c.width, c.height, glm::vec4(scene.background, 0.0f));
    image.add_aov("depth", {"Z"}, 0.0f);
    image.add_aov("normal", {"X", "Y", "Z"}, 0.0f);
    image.add_aov("object_id", {"id"}, -1.0f);
    image.add_aov("uv", {"U", "V"}, 0.0f);
    if (plan.shadow) image.add_aov("shadow", {"mask"}, 0.0f);
    if (plan.projector) {
        image.add_aov("projector_lit", {"mask"}, 0.0f);
        image.add_aov("projector_occluded", {"mask"}, 0.0f);
    }
    if (plan.reflection) image.add_aov("mirror", {"mask"}, 0.0f);
    if (plan.reflection && plan.shadow) image.add_aov("mirror_shadow", {"mask"}, 0.0f);
    if (plan.reflection && plan.projector) {
        image.add_aov("mirror_projector_lit", {"mask"}, 0.0f);
        image.add_aov("mirror_projector_occluded", {"mask"}, 0.0f);
    }
    if (plan.normal_map) image.add_aov("normal_mapped", {"mask"}, 0.0f);
    if (plan.texture) image.add_aov("texel_footprint", {"rho"}, 0.0f);
    return image;
}

PrimaryPass render_primary_pass(const TruthContext& context, const TraceOptions& options, Image& image,
                                float* mirror_reaches) {
    TruthTargets out = targets(image);
    out.mirror_reaches = mirror_reaches;
    out.texel_footprint = aov_or_null(image, "texel_footprint");
    std::vector<Tile> tiles = image_tiles(image.width, image.height, options.tile_size);
    std::atomic<std::uint64_t> hits{0};
    tbb::enumerable_thread_specific<TileWork> works;
    tbb::parallel_for(std::size_t(0), tiles.size(), [&](std::size_t t) {
        TileWork& work = works.local();
        timed_ns(work.ns, [&] {
            const Tile& tile = tiles[t];
            prefetch_targets(out, tile, image.width);
            trace_tile_hits(context, options.mode, tile, out, work);
            if (context.plan.shadow) block_order(work, ((tile.width + 3) / 4) * ((tile.height + 3) / 4));
            else work.order.clear();
            shade_tile_hits(context, out, work);
        });
        hits += work.traced.hit_count;
    });
    context.embree.device().check("tracing primary and secondary rays");
    PrimaryPass pass;
    pass.hits = hits;
    EvaluatorTally sum;
    double total_ns = 0.0;
    for (const TileWork& w : works) {
        sum.shadow_rays += w.tally.shadow_rays, sum.shadow_ns += w.tally.shadow_ns;
        sum.projector_rays += w.tally.projector_rays, sum.projector_ns += w.tally.projector_ns;
        sum.reflection_rays += w.tally.reflection_rays, sum.reflection_ns += w.tally.reflection_ns;
        sum.mirror_mask_rays += w.tally.mirror_mask_rays;
        sum.projector_mask_rays += w.tally.projector_mask_rays;
        total_ns += w.ns;
    }
    pass.shadow_rays = sum.shadow_rays;
    pass.projector_rays = context.lent_projector ? sum.projector_mask_rays : sum.projector_rays;
    pass.reflection_rays = sum.reflection_rays, pass.mirror_mask_rays = sum.mirror_mask_rays;
    // Each share is of the tiles' thread time; together they never exceed it.
    auto share = [&](double ns, double taken) { return total_ns > 0.0 ? std::min(1.0 - taken, ns / total_ns) : 0.0; };
    pass.shadow_share = share(sum.shadow_ns, 0.0);
    pass.projector_share = share(sum.projector_ns, pass.shadow_share);
    pass.reflection_share = share(sum.reflection_ns, pass.shadow_share + pass.projector_share);
    return pass;
}

} // namespace rt
