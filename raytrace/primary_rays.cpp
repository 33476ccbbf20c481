#include "raytrace/primary_rays.h"

#include "core/error.h"
#include "core/pixel_filter.h"
#include "raytrace/double_lanes.h"
#include "raytrace/double_pair.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <tbb/parallel_for.h>

#include <immintrin.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>

namespace rt {

RayCamera make_ray_camera(const Camera& camera) {
    RayCamera rc;
    rc.camera = camera;
    const glm::dmat4& m = rc.inverse_view_projection = glm::inverse(glm::dmat4(view_projection(camera)));
    rc.near_terms = m[2] * -1.0 + m[3];
    rc.far_terms = m[2] * 1.0 + m[3];
    rc.view_axis = glm::normalize(glm::dvec3(camera.target) - glm::dvec3(camera.eye));
    return rc;
}

// core/camera_rays.cpp's primary_ray() with its per-image terms hoisted. glm computes M * (x, y, z, 1) as
// (M[0] x + M[1] y) + (M[2] z + M[3] 1); the second sum is near_terms / far_terms, so every rounding is the same.
PrimaryRay pixel_ray(const RayCamera& camera, double px, double py) {
    const Camera& c = camera.camera;
    const glm::dmat4& m = camera.inverse_view_projection;
    glm::dvec2 ndc = pixel_to_ndc(px, py, c.width, c.height);
    glm::dvec4 xy = m[0] * ndc.x + m[1] * ndc.y;
    glm::dvec4 on_near = xy + camera.near_terms, on_far = xy + camera.far_terms;
    PrimaryRay ray;
    ray.origin = glm::dvec3(c.eye);
    ray.direction = glm::normalize(glm::dvec3(on_far) / on_far.w - glm::dvec3(on_near) / on_near.w);
    double cos_angle = glm::dot(ray.direction, camera.view_axis);
    ray.t_near = double(c.near) / cos_angle;
    ray.t_far = double(c.far) / cos_angle;
    return ray;
}

// What Embree requires of a ray (its ray.valid()): finite origin and direction, 0 <= t_near <= t_far. The
// scene schema's camera limits guarantee it; a violation is our bug, never an abort inside Embree.
bool embree_valid(const TracedRay& r) {
    bool finite = std::isfinite(r.origin.x) && std::isfinite(r.origin.y) && std::isfinite(r.origin.z) &&
                  std::isfinite(r.direction.x) && std::isfinite(r.direction.y) && std::isfinite(r.direction.z);
    return finite && r.t_near >= 0.0f && r.t_near <= r.t_far && !std::isnan(r.t_far);
}

TracedRay to_traced(const PrimaryRay& ray) {
    TracedRay r{glm::vec3(ray.origin), glm::vec3(ray.direction), float(ray.t_near), float(ray.t_far)};
    RT_CHECK(embree_valid(r));
    return r;
}

namespace {

using Pair = DoublePair;  // one lane per pixel

// Where column_terms() keeps m[0][i] * ndc.x of column x0 + k: groups of eight columns, each the four rows of
// m[0] for its eight columns in a row.
std::size_t column_slot(int k, int i) { return (std::size_t(k / 8) * 4 + std::size_t(i)) * 8 + std::size_t(k % 8); }

// m[0] * ndc.x of pixel_ray() for the columns x0 .. x0 + count - 1, for the four rows of m[0]: the terms of a
// row's rays that depend on the column alone, the same for every row (laid out by column_slot()).
void column_terms(const RayCamera& camera, int x0, int count, std::vector<double>& out) {
    const glm::dmat4& m = camera.inverse_view_projection;
    double width = double(camera.camera.width);
    out.assign(32 * std::size_t((count + 7) / 8), 0.0);
    for (int k = 0; k < count; ++k) {
        double ndc_x = 2.0 * (double(x0 + k) + 0.5) / width - 1.0;
        for (int i = 0; i < 4; ++i) out[column_slot(k, i)] = m[0][i] * ndc_x;
    }
}

// The rays of two neighbouring pixels of a row (columns k, k + 1, k even) from their column terms and the row's
// m[1] * ndc.y: pixel_ray()'s steps, lane by lane (glm's dot is (x + y) + z and its normalize
// v * (1 / sqrt(dot(v, v))), both repeated here).
void traced_center_pair(const RayCamera& camera, const double* columns, int k, const double row_terms[4],
                        TracedRay* out) {
    const Camera& c = camera.camera;
    Pair on_near[4], on_far[4];
    for (int i = 0; i < 4; ++i) {
        const double* column = &columns[column_slot(k, i)];
        Pair xy = Pair{column[0], column[1]} + splat(row_terms[i]);
        on_near[i] = xy + splat(camera.near_terms[i]);
        on_far[i] = xy + splat(camera.far_terms[i]);
    }
    Pair d[3];
    for (int i = 0; i < 3; ++i) d[i] = on_far[i] / on_far[3] - on_near[i] / on_near[3];
    Pair length2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    Pair inverse_length = splat(1.0) / __builtin_ia32_sqrtpd(length2);  // each lane's IEEE square root
    for (int i = 0; i < 3; ++i) d[i] = d[i] * inverse_length;
    const glm::dvec3& a = camera.view_axis;
    Pair cos_angle = d[0] * splat(a.x) + d[1] * splat(a.y) + d[2] * splat(a.z);
    Pair t_near = splat(double(c.near)) / cos_angle, t_far = splat(double(c.far)) / cos_angle;
    glm::vec3 origin(glm::dvec3(c.eye));
    for (int j = 0; j < 2; ++j) {
        TracedRay& r = out[j];
        r = {origin, glm::vec3(float(d[0][j]), float(d[1][j]), float(d[2][j])), float(t_near[j]), float(t_far[j])};
        RT_CHECK(embree_valid(r));
    }
}

RT_WIDE_LANES Double8 load8(const double* p) {
    Double8 v;
    __builtin_memcpy(&v, p, sizeof(v));
    return v;
}

// embree_valid() of eight rays' directions and distances, lane by lane (x - x is 0 exactly when x is finite).
RT_WIDE_LANES bool embree_valid8(Float8 dx, Float8 dy, Float8 dz, Float8 t_near, Float8 t_far) {
    Float8 zero{};
    auto valid = (dx - dx == zero) & (dy - dy == zero) & (dz - dz == zero) & (t_near >= zero) & (t_near <= t_far) &
                 (t_far == t_far);
    for (int j = 0; j < 8; ++j)
        if (!valid[j]) return false;
    return true;
}

// traced_center_pair() for the eight pixels of columns k .. k + 7 (k a multiple of 8), one lane each.
RT_WIDE_LANES void traced_center_octet(const RayCamera& camera, const double* columns, int k,
                                       const double row_terms[4], TracedRay* out) {
    const Camera& c = camera.camera;
    Double8 on_near[4], on_far[4];
    for (int i = 0; i < 4; ++i) {
        Double8 xy = load8(&columns[column_slot(k, i)]) + splat8(row_terms[i]);
        on_near[i] = xy + splat8(camera.near_terms[i]);
        on_far[i] = xy + splat8(camera.far_terms[i]);
    }
    Double8 d[3];
    for (int i = 0; i < 3; ++i) d[i] = on_far[i] / on_far[3] - on_near[i] / on_near[3];
    Double8 length2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    Double8 inverse_length = splat8(1.0) / sqrt8(length2);
    for (int i = 0; i < 3; ++i) d[i] = d[i] * inverse_length;
    const glm::dvec3& a = camera.view_axis;
    Double8 cos_angle = d[0] * splat8(a.x) + d[1] * splat8(a.y) + d[2] * splat8(a.z);
    Float8 t_near = __builtin_convertvector(splat8(double(c.near)) / cos_angle, Float8);
    Float8 t_far = __builtin_convertvector(splat8(double(c.far)) / cos_angle, Float8);
    Float8 dx = __builtin_convertvector(d[0], Float8), dy = __builtin_convertvector(d[1], Float8);
    Float8 dz = __builtin_convertvector(d[2], Float8);
    glm::vec3 origin(glm::dvec3(c.eye));
    for (int j = 0; j < 8; ++j) out[j] = {origin, glm::vec3(dx[j], dy[j], dz[j]), t_near[j], t_far[j]};
    if (!embree_valid8(dx, dy, dz, t_near, t_far) || !embree_valid(out[0]))  // the origin is the lanes' one
        for (int j = 0; j < 8; ++j) RT_CHECK(embree_valid(out[j]));
}

// traced_center_row() with the row's column terms (column_terms(camera, x0, count)) at hand; eight pixels at a
// time when `wide` (and the CPU has wide_lanes()), the rest two at a time, then the last alone.
void traced_row(const RayCamera& camera, const std::vector<double>& columns, int x0, int y, int count,
                TracedRay* out, bool wide = true) {
    const Camera& c = camera.camera;
    double ndc_y = pixel_to_ndc(0.0, double(y) + 0.5, c.width, c.height).y;
    double row_terms[4];  // m[1] * ndc.y, the same for the whole row
    for (int i = 0; i < 4; ++i) row_terms[i] = camera.inverse_view_projection[1][i] * ndc_y;
    int k = 0;
    if (wide && wide_lanes())
        for (; k + 7 < count; k += 8) traced_center_octet(camera, columns.data(), k, row_terms, out + k);
    for (; k + 1 < count; k += 2) traced_center_pair(camera, columns.data(), k, row_terms, out + k);
    if (k < count) out[k] = to_traced(pixel_center_ray(camera, x0 + k, y));
}

} // namespace

void traced_center_row(const RayCamera& camera, int x0, int y, int count, TracedRay* out, bool wide) {
    std::vector<double> columns;
    column_terms(camera, x0, count, columns);
    traced_row(camera, columns, x0, y, count, out, wide);
}

const char* to_string(TraceMode mode) {
    switch (mode) {
    case TraceMode::single: return "single (rtcIntersect1)";
    case TraceMode::packet8: return "packet (rtcIntersect8, 4x2)";
    case TraceMode::packet16: return "packet (rtcIntersect16, 4x4)";
    case TraceMode::stream: return "stream (rtcIntersect1M, 8x8)";
    }
    return "?";
}

namespace {

constexpr int max_block_rays = 64;

struct BlockShape {
    int w = 1;
    int h = 1;
};

BlockShape block_shape(TraceMode mode) {
    switch (mode) {
    case TraceMode::single: return {1, 1};
    case TraceMode::packet8: return {4, 2};
    case TraceMode::packet16: return {4, 4};
    case TraceMode::stream: return {8, 8};
    }
    return {1, 1};
}

// The rays of one pixel block clipped to the image, and where their hits go.
struct BlockRays {
    int count = 0;
    int pixel[max_block_rays];  // y * width + x
    TracedRay ray[max_block_rays];
    RayHit hit[max_block_rays];
};

// Fills `block` with the rays of the pixels [x0, x0 + shape.w) x [y0, y0 + shape.h) inside `tile`;
// ray_of(x, y) supplies each pixel's ray, `pixel` is tile-local.
template <class RayOf>
void gather_block(const Tile& tile, int x0, int y0, BlockShape shape, RayOf&& ray_of, BlockRays& block) {
    block.count = 0;
    for (int y = y0; y < std::min(y0 + shape.h, tile.y0 + tile.height); ++y) {
        for (int x = x0; x < std::min(x0 + shape.w, tile.x0 + tile.width); ++x) {
            block.pixel[block.count] = (y - tile.y0) * tile.width + (x - tile.x0);
            block.ray[block.count] = ray_of(x, y);
            ++block.count;
        }
    }
}

RayHit to_hit(float tfar, float u, float v, unsigned geom_id, unsigned prim_id) {
    if (geom_id == RTC_INVALID_GEOMETRY_ID) return {};
    return {tfar, u, v, geom_id, prim_id};
}

void set_ray(RTCRayHit& rh, const TracedRay& r) {
    rh.ray.org_x = r.origin.x, rh.ray.org_y = r.origin.y, rh.ray.org_z = r.origin.z;
    rh.ray.dir_x = r.direction.x, rh.ray.dir_y = r.direction.y, rh.ray.dir_z = r.direction.z;
    rh.ray.tnear = r.t_near;
    rh.ray.tfar = r.t_far;
    rh.ray.time = 0.0f;
    rh.ray.mask = ~0u;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

RTCIntersectContext make_context(bool coherent) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    if (coherent) context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    return context;
}

void trace_single(RTCScene scene, BlockRays& block) {
    RTCIntersectContext context = make_context(false);
    for (int i = 0; i < block.count; ++i) {
        RTCRayHit rh;
        set_ray(rh, block.ray[i]);
        rtcIntersect1(scene, &context, &rh);
        block.hit[i] = to_hit(rh.ray.tfar, rh.hit.u, rh.hit.v, rh.hit.geomID, rh.hit.primID);
    }
}

void trace_stream(RTCScene scene, BlockRays& block) {
    RTCIntersectContext context = make_context(true);
    RTCRayHit rays[max_block_rays];
    for (int i = 0; i < block.count; ++i) set_ray(rays[i], block.ray[i]);
    rtcIntersect1M(scene, &context, rays, unsigned(block.count), sizeof(RTCRayHit));
    for (int i = 0; i < block.count; ++i) {
        const RTCRayHit& rh = rays[i];
        block.hit[i] = to_hit(rh.ray.tfar, rh.hit.u, rh.hit.v, rh.hit.geomID, rh.hit.primID);
    }
}

void intersect_packet(const int* valid, RTCScene s, RTCIntersectContext* c, RTCRayHit8* r) { rtcIntersect8(valid, s, c, r); }
void intersect_packet(const int* valid, RTCScene s, RTCIntersectContext* c, RTCRayHit16* r) { rtcIntersect16(valid, s, c, r); }

// The inputs of lane i of an SOA packet that do not depend on the ray.
template <class Packet> void set_lane_constants(Packet& p, int i) {
    p.ray.time[i] = 0.0f;
    p.ray.mask[i] = ~0u;
    p.ray.id[i] = 0;
    p.ray.flags[i] = 0;
    p.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    p.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
}

// Lane i of an SOA packet: every input Embree reads (no zero fill of the whole packet).
template <class Packet> void set_packet_lane(Packet& p, int i, const TracedRay& r) {
    p.ray.org_x[i] = r.origin.x, p.ray.org_y[i] = r.origin.y, p.ray.org_z[i] = r.origin.z;
    p.ray.dir_x[i] = r.direction.x, p.ray.dir_y[i] = r.direction.y, p.ray.dir_z[i] = r.direction.z;
    p.ray.tnear[i] = r.t_near;
    p.ray.tfar[i] = r.t_far;
    set_lane_constants(p, i);
}

// Packets in SOA layout; lanes past block.count are invalid (valid = 0) and left untouched by Embree.
template <class Packet, int N>
void trace_packet(RTCScene scene, BlockRays& block) {
    RTCIntersectContext context = make_context(true);
    Packet p;
    alignas(64) int valid[N];
    for (int i = 0; i < N; ++i) {
        valid[i] = i < block.count ? -1 : 0;
        set_packet_lane(p, i, block.ray[std::min(i, block.count - 1)]);
    }
    intersect_packet(valid, scene, &context, &p);
    for (int i = 0; i < block.count; ++i)
        block.hit[i] = to_hit(p.ray.tfar[i], p.hit.u[i], p.hit.v[i], p.hit.geomID[i], p.hit.primID[i]);
}

void trace_block(RTCScene scene, TraceMode mode, BlockRays& block) {
    switch (mode) {
    case TraceMode::single: trace_single(scene, block); break;
    case TraceMode::packet8: trace_packet<RTCRayHit8, 8>(scene, block); break;
    case TraceMode::packet16: trace_packet<RTCRayHit16, 16>(scene, block); break;
    case TraceMode::stream: trace_stream(scene, block); break;
    }
}

// Traces one tile block by block into tile-local arrays (either may be null); returns its number of hits.
template <class RayOf>
std::uint64_t trace_tile(RTCScene scene, TraceMode mode, const Tile& tile, RayOf&& ray_of, TracedRay* rays,
                         RayHit* hits) {
    BlockShape shape = block_shape(mode);
    BlockRays block;
    std::uint64_t hit_count = 0;
    for (int y0 = tile.y0; y0 < tile.y0 + tile.height; y0 += shape.h) {
        for (int x0 = tile.x0; x0 < tile.x0 + tile.width; x0 += shape.w) {
            gather_block(tile, x0, y0, shape, ray_of, block);
            trace_block(scene, mode, block);
            for (int i = 0; i < block.count; ++i) {
                const RayHit& h = block.hit[i];
                hit_count += h.hit() ? 1 : 0;
                if (rays) rays[block.pixel[i]] = block.ray[i];
                if (!hits) continue;
                // Member by member: block.hit was just stored so; one wide load of it would wait for the stores.
                RayHit& out = hits[block.pixel[i]];
                out.t = h.t, out.u = h.u, out.v = h.v, out.mesh = h.mesh, out.triangle = h.triangle;
            }
        }
    }
    return hit_count;
}

// The inputs of a packet's lanes that do not depend on the ray, as set_packet_lane() sets them.
void set_packet_constants(RTCRayHit16& p) {
    for (int i = 0; i < 16; ++i) set_lane_constants(p, i);
}

static_assert(sizeof(TracedRay) == 8 * sizeof(float) && offsetof(TracedRay, direction) == 3 * sizeof(float) &&
                  offsetof(TracedRay, t_near) == 6 * sizeof(float) && offsetof(TracedRay, t_far) == 7 * sizeof(float),
              "a TracedRay is eight floats: origin, direction, t_near, t_far");

// set_packet_lane() of lanes 4 row .. 4 row + 3 for the rays of a whole 4x4 block (its rows `stride` rays apart,
// the first at `first`): each ray's eight floats are two SSE registers, and a row's four rays two 4x4 transposes
// into the lanes' arrays, the same values in the same lanes.
void set_packet_rows(RTCRayHit16& p, const TracedRay* first, int stride) {
    for (int row = 0; row < 4; ++row) {
        const float* r = reinterpret_cast<const float*>(first + std::ptrdiff_t(row) * stride);
        __m128 a0 = _mm_loadu_ps(r), a1 = _mm_loadu_ps(r + 8), a2 = _mm_loadu_ps(r + 16), a3 = _mm_loadu_ps(r + 24);
        __m128 b0 = _mm_loadu_ps(r + 4), b1 = _mm_loadu_ps(r + 12), b2 = _mm_loadu_ps(r + 20);
        __m128 b3 = _mm_loadu_ps(r + 28);
        _MM_TRANSPOSE4_PS(a0, a1, a2, a3);  // origin x, y, z, direction x
        _MM_TRANSPOSE4_PS(b0, b1, b2, b3);  // direction y, z, t_near, t_far
        int l = 4 * row;
        _mm_store_ps(p.ray.org_x + l, a0), _mm_store_ps(p.ray.org_y + l, a1), _mm_store_ps(p.ray.org_z + l, a2);
        _mm_store_ps(p.ray.dir_x + l, a3), _mm_store_ps(p.ray.dir_y + l, b0), _mm_store_ps(p.ray.dir_z + l, b1);
        _mm_store_ps(p.ray.tnear + l, b2), _mm_store_ps(p.ray.tfar + l, b3);
    }
}

// The lanes of one 4x4 packet of a tile's rays (tile-local row-major arrays `rays`, `hits`, row length
// tile.width), block (bx, by) clipped to the tile: trace_packet<RTCRayHit16, 16>() on gather_block()'s rays, the
// same rays in the same lanes (row by row, lanes past the clipped block's count invalid and holding its last ray),
// read from and written to the tile's arrays in place (a whole block's lanes by set_packet_rows()). Returns its
// number of hits.
std::uint64_t trace_tile_packet16(RTCScene scene, const Tile& tile, int bx, int by, const TracedRay* rays,
                                  RayHit* hits) {
    int w = std::min(4, tile.width - bx), h = std::min(4, tile.height - by), count = w * h;
    int local[16];  // lane -> tile-local pixel
    alignas(64) int valid[16];
    RTCRayHit16 p;
    if (count == 16) {
        for (int i = 0; i < 16; ++i) local[i] = (by + i / 4) * tile.width + bx + i % 4, valid[i] = -1;
        set_packet_rows(p, rays + local[0], tile.width);
        set_packet_constants(p);
    } else {
        for (int i = 0; i < 16; ++i) {
            int lane = std::min(i, count - 1);
            local[i] = (by + lane / w) * tile.width + bx + lane % w;
            valid[i] = i < count ? -1 : 0;
            set_packet_lane(p, i, rays[local[i]]);
        }
    }
    RTCIntersectContext context = make_context(true);
    rtcIntersect16(valid, scene, &context, &p);
    std::uint64_t hit_count = 0;
    for (int i = 0; i < count; ++i) {
        hits[local[i]] = to_hit(p.ray.tfar[i], p.hit.u[i], p.hit.v[i], p.hit.geomID[i], p.hit.primID[i]);
        hit_count += p.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID ? 1 : 0;
    }
    return hit_count;
}

// Traces every pixel's ray, parallel over image_tiles(); hits (if not null) receives them image-wide.
template <class RayOf>
std::uint64_t trace_image(const EmbreeScene& scene, int width, int height, const TraceOptions& options,
                          RayOf&& ray_of, std::vector<RayHit>* hits) {
    std::vector<Tile> tiles = image_tiles(width, height, options.tile_size);
    if (hits) hits->assign(std::size_t(width) * std::size_t(height), RayHit{});
    std::atomic<std::uint64_t> hit_count{0};
    tbb::parallel_for(std::size_t(0), tiles.size(), [&](std::size_t i) {
        const Tile& tile = tiles[i];
        std::vector<RayHit> tile_hits(hits ? std::size_t(tile.width) * std::size_t(tile.height) : 0);
        hit_count += trace_tile(scene.handle(), options.mode, tile, ray_of, nullptr, hits ? tile_hits.data() : nullptr);
        if (!hits) return;
        for (int y = 0; y < tile.height; ++y)
            std::copy_n(&tile_hits[std::size_t(y) * std::size_t(tile.width)], tile.width,
                        &(*hits)[std::size_t(tile.y0 + y) * std::size_t(width) + std::size_t(tile.x0)]);
    });
    scene.device().check("tracing rays");
    return hit_count;
}

} // namespace

void trace_ray_list(const EmbreeScene& scene, TraceMode mode, std::span<const TracedRay> rays,
                    std::vector<RayHit>& hits) {
    hits.resize(rays.size());
    BlockShape shape = block_shape(mode);
    std::size_t group = std::size_t(shape.w) * std::size_t(shape.h);
    BlockRays block;
    for (std::size_t k0 = 0; k0 < rays.size(); k0 += group) {
        block.count = int(std::min(group, rays.size() - k0));
        for (int i = 0; i < block.count; ++i) block.ray[i] = rays[k0 + std::size_t(i)];
        trace_block(scene.handle(), mode, block);
        for (int i = 0; i < block.count; ++i) hits[k0 + std::size_t(i)] = block.hit[i];
    }
}

std::vector<Tile> image_tiles(int width, int height, int tile_size) {
    RT_CHECK(width > 0 && height > 0);
    RT_CHECK(tile_size > 0 && tile_size % 8 == 0);
    std::vector<Tile> tiles;
    for (int y0 = 0; y0 < height; y0 += tile_size)
        for (int x0 = 0; x0 < width; x0 += tile_size)
            tiles.push_back({x0, y0, std::min(tile_size, width - x0), std::min(tile_size, height - y0)});
    return tiles;
}

TracedRay sampled_pixel_ray(const RayCamera& camera, int x, int y) {
    const PixelSampling& s = camera.sampling;
    if (s.index < 0) return to_traced(pixel_center_ray(camera, x, y));
    glm::dvec2 offset = sample_offset(s.seed, x, y, s.index, s.radius);
    return to_traced(pixel_ray(camera, double(x) + 0.5 + offset.x, double(y) + 0.5 + offset.y));
}

void trace_primary_tile(const EmbreeScene& scene, const RayCamera& camera, TraceMode mode, const Tile& tile,
                        TileRays& out) {
    RT_CHECK(tile.x0 % 8 == 0 && tile.y0 % 8 == 0);
    std::size_t n = std::size_t(tile.width) * std::size_t(tile.height);
    out.rays.resize(n);
    out.hits.resize(n);
    if (camera.sampling.index < 0) column_terms(camera, tile.x0, tile.width, out.columns);
    for (int y = 0; y < tile.height; ++y) {
        TracedRay* row = &out.rays[std::size_t(y) * std::size_t(tile.width)];
        if (camera.sampling.index < 0) {
            traced_row(camera, out.columns, tile.x0, tile.y0 + y, tile.width, row);
            continue;
        }
        for (int x = 0; x < tile.width; ++x) row[x] = sampled_pixel_ray(camera, tile.x0 + x, tile.y0 + y);
    }
    if (mode == TraceMode::packet16) {  // the truth's mode: its packets filled from the tile's rays in place
        out.hit_count = 0;
        for (int by = 0; by < tile.height; by += 4)
            for (int bx = 0; bx < tile.width; bx += 4)
                out.hit_count += trace_tile_packet16(scene.handle(), tile, bx, by, out.rays.data(), out.hits.data());
        return;
    }
    auto ray_of = [&](int x, int y) {
        return out.rays[std::size_t(y - tile.y0) * std::size_t(tile.width) + std::size_t(x - tile.x0)];
    };
    out.hit_count = trace_tile(scene.handle(), mode, tile, ray_of, nullptr, out.hits.data());
}

std::vector<TracedRay> generate_primary_rays(const RayCamera& camera) {
    int width = camera.camera.width, height = camera.camera.height;
    RT_CHECK(width > 0 && height > 0);
    std::vector<TracedRay> rays(std::size_t(width) * std::size_t(height));
    tbb::parallel_for(0, height, [&](int y) {
        TracedRay* row = &rays[std::size_t(y) * std::size_t(width)];
        for (int x = 0; x < width; ++x) row[x] = to_traced(pixel_center_ray(camera, x, y));
    });
    return rays;
}

std::uint64_t trace_rays(const EmbreeScene& scene, const std::vector<TracedRay>& rays, int width, int height,
                         const TraceOptions& options, std::vector<RayHit>* hits) {
    RT_CHECK(rays.size() == std::size_t(width) * std::size_t(height));
    auto ray_of = [&](int x, int y) { return rays[std::size_t(y) * std::size_t(width) + std::size_t(x)]; };
    return trace_image(scene, width, height, options, ray_of, hits);
}

std::uint64_t trace_primary(const EmbreeScene& scene, const RayCamera& camera, const TraceOptions& options,
                            std::vector<RayHit>* hits) {
    auto ray_of = [&](int x, int y) { return to_traced(pixel_center_ray(camera, x, y)); };
    return trace_image(scene, camera.camera.width, camera.camera.height, options, ray_of, hits);
}

} // namespace rt
