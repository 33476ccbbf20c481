#include "raytrace/hit.h"

#include "core/error.h"
#include "core/normal_map.h"
#include "core/shading.h"
#include "raytrace/double_lanes.h"
#include "raytrace/double_pair.h"

#include <glm/geometric.hpp>

namespace rt {

namespace {

// Embree's barycentric weights of the three vertices.
glm::dvec3 weights(float u, float v) {
    return {1.0 - double(u) - double(v), double(u), double(v)};
}

glm::dvec3 interpolate(const std::vector<glm::vec3>& a, const HitTriangle& tri, glm::dvec3 w) {
    return w[0] * glm::dvec3(a[tri.vertex[0]]) + w[1] * glm::dvec3(a[tri.vertex[1]]) + w[2] * glm::dvec3(a[tri.vertex[2]]);
}

glm::dvec4 interpolate(const std::vector<glm::vec4>& a, const HitTriangle& tri, glm::dvec3 w) {
    return w[0] * glm::dvec4(a[tri.vertex[0]]) + w[1] * glm::dvec4(a[tri.vertex[1]]) + w[2] * glm::dvec4(a[tri.vertex[2]]);
}

glm::dvec2 interpolate(const std::vector<glm::vec2>& a, const HitTriangle& tri, glm::dvec3 w) {
    return w[0] * glm::dvec2(a[tri.vertex[0]]) + w[1] * glm::dvec2(a[tri.vertex[1]]) + w[2] * glm::dvec2(a[tri.vertex[2]]);
}

// interpolate_uv(), inlined where every hit asks it (surface_hit_base).
[[gnu::always_inline]] inline glm::vec2 uv_at(const HitTriangle& tri, float u, float v) {
    if (tri.mesh->uvs.empty()) return glm::vec2(0.0f);
    return glm::vec2(interpolate(tri.mesh->uvs, tri, weights(u, v)));
}

// Change of uv for a change (d_u, d_v) of the barycentrics of vertices 1 and 2.
glm::dvec2 uv_delta(const HitTriangle& tri, glm::dvec2 dbary) {
    const std::vector<glm::vec2>& uv = tri.mesh->uvs;
    glm::dvec2 uv0(uv[tri.vertex[0]]), uv1(uv[tri.vertex[1]]), uv2(uv[tri.vertex[2]]);
    return dbary.x * (uv1 - uv0) + dbary.y * (uv2 - uv0);
}

// interpolate_normal() with the triangle's geometric normal `ng` at hand.
glm::vec3 normal_at(const HitTriangle& tri, glm::dvec3 ng, float u, float v) {
    if (tri.mesh->normals.empty()) return glm::vec3(ng);
    glm::dvec3 n = interpolate(tri.mesh->normals, tri, weights(u, v));
    double length = glm::length(n);
    if (!(length > 1e-12)) return glm::vec3(ng);
    DoublePair xy = DoublePair{n.x, n.y} / splat(length);  // n / length, (x, y) as one pair
    return glm::vec3(glm::dvec3(xy[0], xy[1], n.z / length));
}

// uv_derivatives() from the triangle's facts, its plane offset for the ray's origin at hand: (du, dv) per step
// times the uv edges, as uv_delta() computes them.
UvDerivatives uv_derivatives(const TriangleFacts& f, const RayDifferential& ray, double plane_offset) {
    if (f.tri.mesh->uvs.empty()) return {};
    BarycentricSteps s = barycentric_steps(ray, plane_offset, f.geometric_normal, f.gram);
    return {glm::vec2(s.dx.x * f.duv1 + s.dx.y * f.duv2), glm::vec2(s.dy.x * f.duv1 + s.dy.y * f.duv2)};
}

// The plane offset of transfer_to_plane() for rays from `origin`, computed when the facts hold another's.
double plane_offset(TriangleFacts& f, glm::dvec3 origin) {
    if (!f.has_offset || f.offset_origin != origin) {
        f.plane_offset = glm::dot(f.geometric_normal, f.tri.p[0] - origin);
        f.offset_origin = origin;
        f.has_offset = true;
    }
    return f.plane_offset;
}

} // namespace

namespace {

// hit_triangle() written into `tri` in place, its corners also left in `p`: the cache's entries are filled so, with
// no temporary HitTriangle copied in (its copy's wide loads of narrower stores wait for them to reach the cache).
[[gnu::always_inline]] inline void fill_hit_triangle(const Scene& scene, const RayHit& hit, HitTriangle& tri,
                                                     glm::dvec3 (&p)[3]) {
    RT_CHECK(hit.hit() && hit.mesh < scene.meshes.size());
    const Mesh& mesh = scene.meshes[hit.mesh];
    RT_CHECK(3 * std::size_t(hit.triangle) + 2 < mesh.indices.size());
    tri.mesh = &mesh;
    for (int i = 0; i < 3; ++i) {
        tri.vertex[i] = mesh.indices[3 * std::size_t(hit.triangle) + std::size_t(i)];
        p[i] = glm::dvec3(mesh.positions[tri.vertex[i]]);
        tri.p[i] = p[i];
    }
}

// geometric_normal() of the corners p.
[[gnu::always_inline]] inline glm::dvec3 plane_normal(const glm::dvec3 (&p)[3]) {
    return glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
}

} // namespace

HitTriangle hit_triangle(const Scene& scene, const RayHit& hit) {
    HitTriangle tri;
    glm::dvec3 p[3];
    fill_hit_triangle(scene, hit, tri, p);
    return tri;
}

glm::dvec3 geometric_normal(const HitTriangle& tri) { return plane_normal(tri.p); }

glm::vec3 interpolate_normal(const HitTriangle& tri, float u, float v) {
    return normal_at(tri, geometric_normal(tri), u, v);
}

glm::vec2 interpolate_uv(const HitTriangle& tri, float u, float v) { return uv_at(tri, u, v); }

glm::vec4 interpolate_tangent(const HitTriangle& tri, float u, float v) {
    if (tri.mesh->tangents.empty()) return glm::vec4(0.0f);
    return glm::vec4(interpolate(tri.mesh->tangents, tri, weights(u, v)));
}

UvDerivatives uv_derivatives(const HitTriangle& tri, const SurfaceDifferential& dP) {
    if (tri.mesh->uvs.empty()) return {};
    glm::dvec3 e1 = tri.p[1] - tri.p[0], e2 = tri.p[2] - tri.p[0];
    EdgeGram gram = edge_gram(e1, e2);
    return {glm::vec2(uv_delta(tri, barycentric_derivative(gram, dP.dP_dx))),
            glm::vec2(uv_delta(tri, barycentric_derivative(gram, dP.dP_dy)))};
}

namespace {

// The gram and uv edges of the facts' triangle (0 without uvs).
void set_footprint_facts(TriangleFacts& f) {
    f.has_footprint_facts = true;
    const std::vector<glm::vec2>& uv = f.tri.mesh->uvs;
    if (uv.empty()) {
        f.gram = EdgeGram{};
        f.duv1 = f.duv2 = glm::dvec2(0.0);
        return;
    }
    f.gram = edge_gram(f.tri.p[1] - f.tri.p[0], f.tri.p[2] - f.tri.p[0]);
    glm::dvec2 uv0(uv[f.tri.vertex[0]]);
    f.duv1 = glm::dvec2(uv[f.tri.vertex[1]]) - uv0;
    f.duv2 = glm::dvec2(uv[f.tri.vertex[2]]) - uv0;
}

// The facts of `hit`'s triangle into `f` in place: corners and geometric normal, and its gram and uv edges
// when `with_footprint_facts` (as triangle_facts() computes them); no plane offset yet.
void set_triangle_facts(TriangleFacts& f, const Scene& scene, const RayHit& hit, bool with_footprint_facts) {
    glm::dvec3 p[3];
    fill_hit_triangle(scene, hit, f.tri, p);
    f.geometric_normal = plane_normal(p);
    f.has_offset = false;
    f.has_footprint_facts = with_footprint_facts;
    if (with_footprint_facts) set_footprint_facts(f);
}

} // namespace

TriangleFacts triangle_facts(const Scene& scene, const RayHit& hit) {
    TriangleFacts f;
    set_triangle_facts(f, scene, hit, true);
    return f;
}

TriangleFacts& TriangleCache::refresh(const Scene& scene, const RayHit& hit, bool with_footprint_facts) {
    std::size_t slot = slot_of(hit);
    TriangleFacts& f = facts_[slot];
    if (!holds(hit)) {
        set_triangle_facts(f, scene, hit, with_footprint_facts);
        keys_[slot] = {hit.mesh, hit.triangle};
    } else if (with_footprint_facts && !f.has_footprint_facts) {
        set_footprint_facts(f);
    }
    return f;
}

namespace {

template <class T>
void prefetch_vertices(const std::vector<T>& a, const std::uint32_t* vertex) {
    if (a.empty()) return;
    for (int i = 0; i < 3; ++i) __builtin_prefetch(a.data() + vertex[i]);
}

} // namespace

void TriangleCache::prefetch(const Scene& scene, std::span<const RayHit> hits) {
    std::size_t misses = 0;
    Key last;  // the triangle of the last hit asked for: its neighbours in a row mostly hit it again
    for (std::size_t k = 0; k < hits.size(); ++k) {
        const RayHit& hit = hits[k];
        if (!hit.hit() || holds(hit) || (hit.mesh == last.mesh && hit.triangle == last.triangle)) continue;
        last = {hit.mesh, hit.triangle};
        __builtin_prefetch(scene.meshes[hit.mesh].indices.data() + 3 * std::size_t(hit.triangle));
        if (misses < max_prefetched) missed_[misses++] = std::uint32_t(k);
    }
    for (std::size_t m = 0; m < misses; ++m) {
        const RayHit& hit = hits[missed_[m]];
        const Mesh& mesh = scene.meshes[hit.mesh];
        if (3 * std::size_t(hit.triangle) + 2 >= mesh.indices.size()) continue;  // facts() will say so
        const std::uint32_t* vertex = &mesh.indices[3 * std::size_t(hit.triangle)];
        prefetch_vertices(mesh.positions, vertex);
        prefetch_vertices(mesh.normals, vertex);
        prefetch_vertices(mesh.uvs, vertex);
    }
}

namespace {

// normal_at()'s steps after the interpolation, for eight hits, one lane each.
RT_WIDE_LANES void unit_normals(const double (&n)[3][8], const double (&ng)[3][8], glm::vec3* const (&out)[8],
                                int count) {
    Double8 v[3], g[3];
    for (int i = 0; i < 3; ++i) __builtin_memcpy(&v[i], n[i], sizeof(Double8)), __builtin_memcpy(&g[i], ng[i], sizeof(Double8));
    Double8 length = sqrt8(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);  // glm::length()
    auto finite = length > splat8(1e-12);
    Float8 c[3];
    for (int i = 0; i < 3; ++i) c[i] = __builtin_convertvector(finite ? v[i] / length : g[i], Float8);
    for (int j = 0; j < count; ++j) *out[j] = glm::vec3(c[0][j], c[1][j], c[2][j]);
}

} // namespace

void NormalBatch::add(const TriangleFacts& f, float u, float v, glm::vec3& out) {
    const HitTriangle& tri = f.tri;
    if (tri.mesh->normals.empty() || !wide_) {
        out = normal_at(tri, f.geometric_normal, u, v);
        return;
    }
    glm::dvec3 n = interpolate(tri.mesh->normals, tri, weights(u, v));
    for (int i = 0; i < 3; ++i) n_[i][count_] = n[i], ng_[i][count_] = f.geometric_normal[i];
    out_[count_++] = &out;
    if (count_ == 8) flush();
}

void NormalBatch::flush() {
    if (count_ == 0) return;
    for (int j = count_; j < 8; ++j)
        for (int i = 0; i < 3; ++i) n_[i][j] = n_[i][0], ng_[i][j] = ng_[i][0];  // unused lanes kept finite
    unit_normals(n_, ng_, out_, count_);
    count_ = 0;
}

void surface_hit_base(const Scene& scene, const TriangleFacts& f, const TracedRay& ray, const RayHit& hit,
                      bool with_geometric_normal, SurfaceHit& h, NormalBatch* normals) {
    const HitTriangle& tri = f.tri;
    h.ray = ray;
    h.hit = hit;
    h.geometric_normal = with_geometric_normal ? glm::vec3(f.geometric_normal) : glm::vec3(0.0f);
    SurfacePoint& p = h.point;
    p.duv_dx = p.duv_dy = glm::vec2(0.0f);
    glm::dvec3 position = glm::dvec3(ray.origin) + double(hit.t) * glm::dvec3(ray.direction);
    p.position = glm::vec3(position);
    if (normals) normals->add(f, hit.u, hit.v, p.normal);
    else p.normal = normal_at(tri, f.geometric_normal, hit.u, hit.v);
    p.uv = uv_at(tri, hit.u, hit.v);
    p.material = tri.mesh->material;
    p.object_id = tri.mesh->object_id;
    p.footprint_mean = scene.truth.texture_filter == TruthTextureFilter::reference;
    p.diffuse_lod = SurfacePoint::no_lod;
}

void primary_footprint(const PrimaryDifferentials& differentials, TriangleFacts& f, SurfaceHit& h) {
    if (f.tri.mesh->uvs.empty()) return;
    primary_uv_footprint(differentials, h.ray.direction, plane_offset(f, glm::dvec3(h.ray.origin)),
                         f.geometric_normal, f.gram, f.duv1, f.duv2, h.point.duv_dx, h.point.duv_dy);
}

namespace {

// Lane j of `in` from the hit's ray and its triangle's facts (their plane offset set for the ray's origin).
void set_lane(FootprintLanes& in, int j, TriangleFacts& f, const SurfaceHit& h) {
    double offset = plane_offset(f, glm::dvec3(h.ray.origin));
    for (int i = 0; i < 3; ++i) {
        in.direction[i][j] = double(h.ray.direction[i]);
        in.normal[i][j] = f.geometric_normal[i];
        in.e1[i][j] = f.gram.e1[i];
        in.e2[i][j] = f.gram.e2[i];
    }
    in.plane_offset[j] = offset;
    in.a11[j] = f.gram.a11, in.a12[j] = f.gram.a12, in.a22[j] = f.gram.a22, in.det[j] = f.gram.det;
    for (int i = 0; i < 2; ++i) in.duv1[i][j] = f.duv1[i], in.duv2[i][j] = f.duv2[i];
}

// Lane `from`'s inputs into lane `to` (an unused lane of a batch of fewer than eight, kept finite).
void copy_lane(FootprintLanes& in, int from, int to) {
    for (int i = 0; i < 3; ++i) {
        in.direction[i][to] = in.direction[i][from], in.normal[i][to] = in.normal[i][from];
        in.e1[i][to] = in.e1[i][from], in.e2[i][to] = in.e2[i][from];
    }
    in.plane_offset[to] = in.plane_offset[from];
    in.a11[to] = in.a11[from], in.a12[to] = in.a12[from], in.a22[to] = in.a22[from], in.det[to] = in.det[from];
    for (int i = 0; i < 2; ++i) in.duv1[i][to] = in.duv1[i][from], in.duv2[i][to] = in.duv2[i][from];
}

} // namespace

void FootprintBatch::add(TriangleFacts& f, SurfaceHit& h) {
    if (f.tri.mesh->uvs.empty()) return;
    if (!wide_) {
        primary_footprint(differentials_, f, h);
        return;
    }
    set_lane(lanes_, count_, f, h);
    hits_[count_++] = &h;
    if (count_ == 8) flush();
}

void FootprintBatch::flush() {
    if (count_ == 0) return;
    for (int j = count_; j < 8; ++j) copy_lane(lanes_, 0, j);
    glm::vec2 dx[8], dy[8];
    primary_uv_footprints(differentials_, lanes_, dx, dy);
    for (int j = 0; j < count_; ++j) hits_[j]->point.duv_dx = dx[j], hits_[j]->point.duv_dy = dy[j];
    count_ = 0;
}

void finish_surface_hit(const Scene& scene, SurfaceHit& h) {
    const Mesh& mesh = scene.meshes[h.hit.mesh];
    const Material& material = scene.materials[std::size_t(mesh.material)];
    SurfacePoint& p = h.point;
    if (material.diffuse_texture >= 0)
        p.diffuse_lod = texture_lod(scene.textures[std::size_t(material.diffuse_texture)], p.duv_dx, p.duv_dy);
    glm::vec3 n = p.normal;
    // 15.2: the normal map, as the raster applies it (core/normal_map.h); a back face flips the mapped normal.
    glm::vec3 mapped = n;
    if (is_normal_mapped(scene, mesh)) {
        HitTriangle tri = hit_triangle(scene, h.hit);
        mapped = mapped_normal(scene, mesh, {n, interpolate_tangent(tri, h.hit.u, h.hit.v), p.uv, p.duv_dx, p.duv_dy});
    }
    p.normal = facing_viewer(mapped, n, p.position, h.ray.origin, material.double_sided);
}

void surface_hit(const Scene& scene, TriangleFacts& f, const TracedRay& ray, const RayHit& hit,
                 const RayDifferential* differential, bool with_geometric_normal, SurfaceHit& h) {
    surface_hit_base(scene, f, ray, hit, with_geometric_normal, h);
    if (differential) {
        UvDerivatives d = uv_derivatives(f, *differential, plane_offset(f, differential->origin));
        h.point.duv_dx = d.duv_dx;
        h.point.duv_dy = d.duv_dy;
    }
    finish_surface_hit(scene, h);
}

void primary_surface_hit(const Scene& scene, TriangleFacts& f, const PrimaryDifferentials* differentials,
                         const TracedRay& ray, const RayHit& hit, bool with_geometric_normal, SurfaceHit& h) {
    surface_hit_base(scene, f, ray, hit, with_geometric_normal, h);
    if (differentials) primary_footprint(*differentials, f, h);
    finish_surface_hit(scene, h);
}

SurfaceHit surface_hit(const Scene& scene, const TracedRay& ray, const RayHit& hit,
                       const RayDifferential* differential, bool with_geometric_normal) {
    TriangleFacts facts = triangle_facts(scene, hit);
    SurfaceHit h;
    surface_hit(scene, facts, ray, hit, differential, with_geometric_normal, h);
    return h;
}

SurfacePoint surface_point(const Scene& scene, const TracedRay& ray, const RayHit& hit,
                           const RayDifferential* differential) {
    return surface_hit(scene, ray, hit, differential, false).point;
}

} // namespace rt
