#include "raster/rasterize.h"

#include "core/lanes4.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>

namespace rt::raster {

bool is_top_left(const WindowVertex& a, const WindowVertex& b) {
    std::int64_t dx = std::int64_t(b.x) - a.x, dy = std::int64_t(b.y) - a.y;
    return dy < 0 || (dy == 0 && dx > 0);
}

EdgeEquations edge_equations(const RasterTri& t, int x, int y) {
    EdgeEquations eq;
    std::int64_t cx = std::int64_t(x) * subpixel_one + subpixel_half;
    std::int64_t cy = std::int64_t(y) * subpixel_one + subpixel_half;
    for (int i = 0; i < 3; ++i) {
        const WindowVertex& a = t.p[(i + 1) % 3];
        const WindowVertex& b = t.p[(i + 2) % 3];
        eq.e[i] = edge_function(a, b, cx, cy);
        eq.dx[i] = -(std::int64_t(b.y) - a.y) * subpixel_one;
        eq.dy[i] = (std::int64_t(b.x) - a.x) * subpixel_one;
        eq.bias[i] = is_top_left(a, b) ? 0 : 1;
    }
    return eq;
}

void edge_values(const RasterTri& t, int x, int y, std::int64_t (&e)[3]) {
    std::int64_t cx = std::int64_t(x) * subpixel_one + subpixel_half;
    std::int64_t cy = std::int64_t(y) * subpixel_one + subpixel_half;
    for (int i = 0; i < 3; ++i) e[i] = edge_function(t.p[(i + 1) % 3], t.p[(i + 2) % 3], cx, cy);
}

float depth_at(const RasterTri& t, const std::int64_t (&e)[3]) {
    double z = double(e[0]) * t.p[0].z + double(e[1]) * t.p[1].z + double(e[2]) * t.p[2].z;
    return float(z / double(t.area));
}

void VisibilityBuffer::reset(const PixelRect& r, bool triangles) {
    rect = r;
    width = r.empty() ? 0 : r.x1 - r.x0 + 1;
    std::size_t n = r.empty() ? 0 : std::size_t(width) * std::size_t(r.y1 - r.y0 + 1);
    depth.assign(n, std::numeric_limits<float>::infinity());
    triangle.assign(triangles ? n : 0, none);
}

namespace {

// Four pixels of a row at once (core/lanes4.h): each lane does the scalar loop's double and float operations in the
// same order, so the bits are the same; baseline x86-64 runs a 4-lane double operation as two SSE2 ones, the AVX2
// build of rasterize_tile's loops as one.
using lanes4::f32x4, lanes4::f64x4, lanes4::i32x4, lanes4::i64x4, lanes4::u32x4;

// A row's edge functions and depth plane.
struct RowEquations {
    double r0, r1, r2;     // E_i at the row's first pixel
    double dx0, dx1, dx2;  // per pixel step
    double b0, b1, b2;     // fill-rule bias
    double z0, z1, z2, area;
};

// Four pixels of a row (`lanes` of them used, 1 to 4) with edge functions e[i] held in `depth` / `ids`: the depth
// test with the triangle's depth, writing the nearer; returns how many of the used lanes are covered. The lanes'
// coverage as four bits (one SSE movemask) decides, and counts, without a lane extracted.
template <bool with_ids>
[[gnu::always_inline]] inline int rasterize_lanes(const RowEquations& q, const f64x4 (&e)[3], int lanes, float* depth,
                                                  TriangleId* ids, TriangleId id) {
    const i32x4 lane_index = {0, 1, 2, 3};
    i64x4 in64 = (e[0] >= q.b0) & (e[1] >= q.b1) & (e[2] >= q.b2);
    i32x4 in = __builtin_convertvector(in64, i32x4) & (lane_index < lanes);
    unsigned mask = unsigned(_mm_movemask_ps(__m128(in)));
    if (mask == 0) return 0;  // outside the triangle: no depth to compute or test
    f32x4 z = __builtin_convertvector((e[0] * q.z0 + e[1] * q.z1 + e[2] * q.z2) / q.area, f32x4);  // depth_at
    f32x4 old;
    __builtin_memcpy(&old, depth, sizeof old);
    i32x4 nearer = in & (z < old);  // false for NaN: never written
    f32x4 kept = nearer ? z : old;
    __builtin_memcpy(depth, &kept, sizeof kept);
    if constexpr (with_ids) {
        u32x4 old_ids;
        __builtin_memcpy(&old_ids, ids, sizeof old_ids);
        u32x4 kept_ids = nearer ? u32x4{id, id, id, id} : old_ids;
        __builtin_memcpy(ids, &kept_ids, sizeof kept_ids);
    }
    return int((0x4332322132212110ull >> (4 * mask)) & 15u);  // the bits set in mask
}

// The first `n` (1 to 3) elements of `from` copied to `to`, element by element: a loop of variable length would
// be a library memcpy call.
template <class T> [[gnu::always_inline]] inline void copy_first(T* to, const T* from, int n) {
    to[0] = from[0];
    if (n > 1) to[1] = from[1];
    if (n > 2) to[2] = from[2];
}

// The last 1 to 3 pixels of a row, through a 4-lane copy so that no lane reads or writes past the row.
template <bool with_ids>
[[gnu::always_inline]] inline int rasterize_tail(const RowEquations& q, const f64x4 (&e)[3], int lanes, float* depth,
                                                 TriangleId* ids, TriangleId id) {
    float d[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    TriangleId t[4] = {0, 0, 0, 0};
    copy_first(d, depth, lanes);
    if constexpr (with_ids) copy_first(t, ids, lanes);
    int covered = rasterize_lanes<with_ids>(q, e, lanes, d, t, id);
    copy_first(depth, d, lanes);
    if constexpr (with_ids) copy_first(ids, t, lanes);
    return covered;
}

// The pixels [k0, k1) of a row of n pixels outside which some edge function of the row is below its bias, so no
// pixel is covered: E_i = r_i + k dx_i >= b_i bounds k from one side per edge with dx_i != 0. The quotients are
// rounded a pixel outwards each side, so the bound is conservative and the lanes' own tests decide every pixel
// inside it; k0 == k1 when the row is empty.
[[gnu::always_inline]] inline void row_span(const RowEquations& q, int n, int& k0, int& k1) {
    const double r[3] = {q.r0, q.r1, q.r2}, dx[3] = {q.dx0, q.dx1, q.dx2}, b[3] = {q.b0, q.b1, q.b2};
    double lo = 0.0, hi = double(n);
    for (int i = 0; i < 3; ++i) {
        if (dx[i] > 0.0) lo = std::max(lo, std::floor((b[i] - r[i]) / dx[i]) - 1.0);
        else if (dx[i] < 0.0) hi = std::min(hi, std::ceil((b[i] - r[i]) / dx[i]) + 2.0);
        else if (r[i] < b[i]) hi = 0.0;
    }
    k0 = lo < hi ? int(lo) : 0;
    k1 = lo < hi ? int(hi) : 0;
}

// One triangle inside r (within vis.rect), a row at a time, over each row's row_span. The edge functions are
// integers below 2^50 (setup.h bounds the fixed-point coordinates to 2^24), so in double they and every step of
// them are exact: E_i at pixel k of a row, row_i + k * dx_i at the span's first four pixels and then stepped four
// pixels at a time, is the integer however it is reached, and the coverage test E_i >= bias_i and depth_at's
// arithmetic give the same results as the quad traversal in 64-bit integers.
template <bool with_ids>
[[gnu::always_inline]] inline std::uint64_t rasterize_triangle(const RasterTri& t, TriangleId id, const PixelRect& r,
                                                               VisibilityBuffer& vis) {
    EdgeEquations eq = edge_equations(t, r.x0, r.y0);
    RowEquations q{0.0, 0.0, 0.0, double(eq.dx[0]), double(eq.dx[1]), double(eq.dx[2]), double(eq.bias[0]),
                   double(eq.bias[1]), double(eq.bias[2]), t.p[0].z, t.p[1].z, t.p[2].z, double(t.area)};
    const int n = r.x1 - r.x0 + 1;
    const f64x4 lane = {0.0, 1.0, 2.0, 3.0};
    const f64x4 step[3] = {4.0 * (f64x4{} + q.dx0), 4.0 * (f64x4{} + q.dx1), 4.0 * (f64x4{} + q.dx2)};
    std::uint64_t covered = 0;
    for (int y = r.y0; y <= r.y1; ++y) {
        std::int64_t dy = y - r.y0;
        q.r0 = double(eq.e[0] + dy * eq.dy[0]), q.r1 = double(eq.e[1] + dy * eq.dy[1]),
        q.r2 = double(eq.e[2] + dy * eq.dy[2]);
        float* depth = vis.depth.data() + vis.index(r.x0, y);
        TriangleId* ids = with_ids ? vis.triangle.data() + vis.index(r.x0, y) : nullptr;
        int k = 0, end = 0;
        row_span(q, n, k, end);
        if (k >= end) continue;
        f64x4 kd = double(k) + lane;  // exact: small integers
        f64x4 e[3] = {q.r0 + kd * q.dx0, q.r1 + kd * q.dx1, q.r2 + kd * q.dx2};
        for (; k + 4 <= end; k += 4) {
            covered += std::uint64_t(rasterize_lanes<with_ids>(q, e, 4, depth + k, with_ids ? ids + k : nullptr, id));
            e[0] += step[0], e[1] += step[1], e[2] += step[2];
        }
        if (k < end)
            covered +=
                std::uint64_t(rasterize_tail<with_ids>(q, e, end - k, depth + k, with_ids ? ids + k : nullptr, id));
    }
    return covered;
}

template <bool with_ids>
[[gnu::always_inline]] inline std::uint64_t rasterize_all(const Geometry& geometry, std::span<const TriangleId> ids, const PixelRect& rect,
                            VisibilityBuffer& vis) {
    std::uint64_t fragments = 0;
    for (TriangleId id : ids) {
        RasterTri t = geometry.triangle(id);
        PixelRect r = intersect(t.bounds, rect);
        if (!r.empty()) fragments += rasterize_triangle<with_ids>(t, id, r, vis);
    }
    return fragments;
}

// The loops built twice, for AVX2 and for baseline x86-64, picked at load time by the CPU (AVX2 without FMA: no
// operation is contracted, both builds give the same bits).
[[gnu::target_clones("avx2", "default")]] std::uint64_t rasterize_depths(const Geometry& geometry,
                                                                        std::span<const TriangleId> ids,
                                                                        const PixelRect& rect, VisibilityBuffer& vis) {
    return rasterize_all<false>(geometry, ids, rect, vis);
}

[[gnu::target_clones("avx2", "default")]] std::uint64_t rasterize_ids(const Geometry& geometry,
                                                                     std::span<const TriangleId> ids,
                                                                     const PixelRect& rect, VisibilityBuffer& vis) {
    return rasterize_all<true>(geometry, ids, rect, vis);
}

} // namespace

std::uint64_t rasterize_tile(const Geometry& geometry, std::span<const TriangleId> ids, const PixelRect& rect,
                             VisibilityBuffer& vis) {
    if (vis.triangle.empty()) return rasterize_depths(geometry, ids, rect, vis);
    return rasterize_ids(geometry, ids, rect, vis);
}

} // namespace rt::raster
