// From an Embree hit to the SurfacePoint both renderers shade (core/shading.h): barycentric interpolation of
// the hit triangle's vertex normals and uvs with Embree's weights (vertex 0: 1 - u - v, vertex 1: u,
// vertex 2: v), the position on the traced ray in double, and the texture footprint from ray differentials.
#pragma once

#include "core/shading.h"
#include "raytrace/double_lanes.h"
#include "raytrace/embree_scene.h"
#include "raytrace/primary_rays.h"
#include "raytrace/ray_differentials.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace rt {

// The hit triangle: its mesh, vertex indices, and world-space corners in double.
struct HitTriangle {
    const Mesh* mesh = nullptr;
    std::uint32_t vertex[3] = {0, 0, 0};
    glm::dvec3 p[3];
};

HitTriangle hit_triangle(const Scene& scene, const RayHit& hit);

// Unit normal of the triangle's plane, (p1 - p0) x (p2 - p0): it points out of the counter-clockwise front.
glm::dvec3 geometric_normal(const HitTriangle& tri);

// Interpolated unit vertex normal at barycentrics (u, v); the geometric normal where the mesh has no normals
// (or the interpolated normal vanishes). Not yet turned towards the viewer.
glm::vec3 interpolate_normal(const HitTriangle& tri, float u, float v);

// Interpolated tangent (xyz not normalised, w interpolated; 15.2); 0 where the mesh has no tangents.
glm::vec4 interpolate_tangent(const HitTriangle& tri, float u, float v);

// Interpolated uv (texture space of core/texture.h); 0 where the mesh has no uvs.
glm::vec2 interpolate_uv(const HitTriangle& tri, float u, float v);

// d(uv)/dx and d(uv)/dy per pixel step for the hit point's motion `dP` on the triangle's plane; 0 without uvs.
struct UvDerivatives {
    glm::vec2 duv_dx{0.0f};
    glm::vec2 duv_dy{0.0f};
};

UvDerivatives uv_derivatives(const HitTriangle& tri, const SurfaceDifferential& dP);

// What every hit on one triangle shares, computed once for all of them (neighbouring pixels mostly hit the
// same triangles): its corners, unit geometric normal, edges' Gram matrix and uv edges (0 without uvs), and the
// plane offset n . (p0 - O) of transfer_to_plane() for the rays from one origin O (the eye, for primary rays).
// Every value is the one the per-hit functions above compute, bit for bit.
struct TriangleFacts {
    HitTriangle tri;
    glm::dvec3 geometric_normal{0.0};
    EdgeGram gram;
    glm::dvec2 duv1{0.0}, duv2{0.0};  // uv1 - uv0, uv2 - uv0
    glm::dvec3 offset_origin{0.0};     // the origin O of plane_offset
    double plane_offset = 0.0;         // dot(geometric_normal, p0 - O)
    bool has_offset = false;
    bool has_footprint_facts = true;   // gram, duv1 and duv2 are set (TriangleCache may leave them out)
};

TriangleFacts triangle_facts(const Scene& scene, const RayHit& hit);

// The facts of recently hit triangles, direct-mapped by triangle index: one per thread, reused across tiles
// (its entries depend on the scene alone, so what is cached never changes a result).
class TriangleCache {
public:
    // The hit triangle's facts; without `with_footprint_facts` its gram and uv edges may be missing
    // (has_footprint_facts), which a hit without a texture footprint never reads.
    TriangleFacts& facts(const Scene& scene, const RayHit& hit, bool with_footprint_facts = true) {
        TriangleFacts& f = facts_[slot_of(hit)];
        if (holds(hit) && (f.has_footprint_facts || !with_footprint_facts)) return f;  // inline: most hits
        return refresh(scene, hit, with_footprint_facts);
    }

    // Asks the memory for the index triples, then the vertices (positions, normals, uvs), of the triangles of
    // `hits` (misses, and hits on the triangle of the hit before, skipped) that the cache does not hold, all at
    // once: on a mesh of millions of triangles nearly every hit is a new triangle, and facts() and
    // surface_hit_base() would otherwise wait for each hit's loads in turn. Changes no value.
    void prefetch(const Scene& scene, std::span<const RayHit> hits);

private:
    // facts() where the slot holds another triangle or lacks the footprint facts asked for.
    TriangleFacts& refresh(const Scene& scene, const RayHit& hit, bool with_footprint_facts);

    static constexpr std::size_t slots = 64;
    struct Key {
        std::uint32_t mesh = RayHit::no_hit;
        std::uint32_t triangle = 0;
    };
    static std::size_t slot_of(const RayHit& hit) { return (hit.triangle ^ (hit.mesh << 4)) & (slots - 1); }
    bool holds(const RayHit& hit) const {
        const Key& key = keys_[slot_of(hit)];
        return key.mesh == hit.mesh && key.triangle == hit.triangle;
    }
    std::array<Key, slots> keys_{};
    std::array<TriangleFacts, slots> facts_{};
    static constexpr std::size_t max_prefetched = 4096;  // a 64x64 tile's pixels; the vertices of more are not asked for
    std::array<std::uint32_t, max_prefetched> missed_{};  // scratch of prefetch(): the hits it misses
};

// The surface point of a primary hit: position = origin + t direction of the traced ray (in double), the
// interpolated normal, normal-mapped when the material has a normal map (core/normal_map.h), turned towards
// the eye for double-sided materials, uv, material and object id, and,
// when `differential` is not null, the footprint duv_dx, duv_dy (else 0: lod 0), and with a diffuse texture its
// lod (SurfacePoint::diffuse_lod, once for the shading and the texel_footprint AOV).
SurfacePoint surface_point(const Scene& scene, const TracedRay& ray, const RayHit& hit,
                           const RayDifferential* differential);

// A hit made ready for the truth's evaluators, which take these in batches (a tile's primary hits, the hits
// of a batch of reflected rays): the traced ray, its hit, the surface point, and the unit geometric normal of
// the hit triangle (geometric_normal(), rounded to float) that secondary rays are offset along.
struct SurfaceHit {
    TracedRay ray;
    RayHit hit;
    SurfacePoint point;
    glm::vec3 geometric_normal{0.0f};  // 0 unless asked for
};

// Surface hits written in place into storage kept from batch to batch (no SurfaceHit constructed or copied per
// ray), each with the index it belongs to: its pixel in a tile, or the mirror hit its reflected ray left.
struct HitBuffer {
    std::vector<SurfaceHit> hits;
    std::vector<std::size_t> index;
    std::size_t count = 0;

    void reset(std::size_t capacity) {
        if (hits.size() < capacity) hits.resize(capacity), index.resize(capacity);
        count = 0;
    }
    SurfaceHit& add(std::size_t i) {
        index[count] = i;
        return hits[count++];
    }
    std::span<const SurfaceHit> span() const { return {hits.data(), count}; }
};

// surface_point() with, when `with_geometric_normal`, the geometric normal (computed once for both).
SurfaceHit surface_hit(const Scene& scene, const TracedRay& ray, const RayHit& hit,
                       const RayDifferential* differential, bool with_geometric_normal);

// The same into `out`, with the hit triangle's facts at hand (their plane offset is set for the ray's origin if
// it is not). Every member of `out` is written.
void surface_hit(const Scene& scene, TriangleFacts& facts, const TracedRay& ray, const RayHit& hit,
                 const RayDifferential* differential, bool with_geometric_normal, SurfaceHit& out);

// The same for a primary hit, its footprint (when `differentials` is not null) from the camera's primary
// differentials: bit for bit surface_hit() with primary_ray_differential(*differentials, ray), in fewer steps.
void primary_surface_hit(const Scene& scene, TriangleFacts& facts, const PrimaryDifferentials* differentials,
                         const TracedRay& ray, const RayHit& hit, bool with_geometric_normal, SurfaceHit& out);

// primary_surface_hit() in three steps, for a batch of hits taken step by step, so that the long chains of
// divisions and square roots of one hit overlap with the next hit's: bit for bit the same SurfaceHit.
// 1. Everything but what depends on the footprint: duv_dx, duv_dy 0, diffuse_lod no_lod, and point.normal the
//    interpolated normal, neither normal-mapped nor turned towards the eye yet.
//    With `normals`, point.normal is left to the batch: it is set by its add() that fills it or by its flush().
class NormalBatch;
void surface_hit_base(const Scene& scene, const TriangleFacts& facts, const TracedRay& ray, const RayHit& hit,
                      bool with_geometric_normal, SurfaceHit& out, NormalBatch* normals = nullptr);

// The interpolated normals of step 1 for many hits (interpolate_normal() with the triangle's facts), eight at a
// time in wide lanes where the CPU has them (raytrace/double_lanes.h), else each as it is added; the same bits
// either way. Each normal is written by the add() that fills the batch or by flush(); `out` must stay until then.
class NormalBatch {
public:
    void add(const TriangleFacts& facts, float u, float v, glm::vec3& out);
    void flush();

private:
    double n_[3][8] = {};   // the interpolated normals, not yet unit
    double ng_[3][8] = {};  // the geometric normals, for a normal that vanishes
    glm::vec3* out_[8] = {};
    int count_ = 0;
    bool wide_ = wide_lanes();  // asked once per batch, not per hit
};

// 2. The footprint of a primary hit from the camera's primary differentials (nothing without uvs); `facts` are
//    the hit triangle's (their plane offset is set for the ray's origin if it is not).
void primary_footprint(const PrimaryDifferentials& differentials, TriangleFacts& facts, SurfaceHit& h);

// Step 2 for many hits: primary_footprint() of each hit added, eight at a time in wide lanes where the CPU has
// them (raytrace/double_lanes.h), else one by one as they are added; the same bits either way. A hit's footprint
// is set by the add() that fills the batch or by flush(); the hit must stay in place until then.
class FootprintBatch {
public:
    explicit FootprintBatch(const PrimaryDifferentials& differentials) : differentials_(differentials) {}
    void add(TriangleFacts& facts, SurfaceHit& h);
    void flush();

private:
    const PrimaryDifferentials& differentials_;
    FootprintLanes lanes_;
    SurfaceHit* hits_[8] = {};
    int count_ = 0;
    bool wide_ = wide_lanes();  // asked once per batch, not per hit
};

// 3. The diffuse lod of the footprint, the normal map and the turn towards the eye of double-sided materials.
void finish_surface_hit(const Scene& scene, SurfaceHit& h);

} // namespace rt
