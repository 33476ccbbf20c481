#include "raster/quad_fragments.h"

#include "core/lanes4.h"
#include "core/lanes8.h"
#include "raster/fragment.h"

#include <immintrin.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace rt::raster {

namespace {

// Four lanes (core/lanes4.h); the AVX2 build of quad_lanes is AVX2 without FMA: no operation is contracted, both
// builds give the same bits.
using namespace lanes4;

// std::sqrt of each lane in one SSE instruction (correctly rounded, as std::sqrt), without the scalar call's
// errno check per lane.
[[gnu::always_inline]] inline f32x4 sqrt_lanes(f32x4 v) { return f32x4(_mm_sqrt_ps(__m128(v))); }

// interpolate.h ndc_edge(a, b, p) * inv_area per lane (by reference: 32-byte vectors are not passed in registers
// by the baseline build).
[[gnu::always_inline]] inline void barycentric(glm::dvec2 a, glm::dvec2 b, const f64x4& px, const f64x4& py,
                                               double inv_area, f64x4& out) {
    out = ((b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x)) * inv_area;
}

// interpolate.h interpolate's blend of one varying's component: weights rounded to float, summed left to right.
[[gnu::always_inline]] inline f32x4 blend(const f32x4 (&w)[3], float a, float b, float c) {
    return w[0] * a + w[1] * b + w[2] * c;
}

[[gnu::always_inline]] inline Vec3x4 blend(const f32x4 (&w)[3], glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    return {blend(w, a.x, b.x, c.x), blend(w, a.y, b.y, c.y), blend(w, a.z, b.z, c.z)};
}

// glm::dot(a, b) of vec3 per lane: (x + y) + z.
[[gnu::always_inline]] inline f32x4 dot(const Vec3x4& a, const Vec3x4& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

// fragment.cpp shading_normal without a normal map: n / sqrt(len2), turned towards the eye for a double-sided
// material (core/shading.h facing_viewer in four lanes). False where a lane's len2 is not above 1e-30 or not finite.
[[gnu::always_inline]] inline bool unit_normal(Vec3x4& n, const Vec3x4& world, glm::vec3 eye, bool double_sided) {
    f32x4 len2 = dot(n, n);
    i32x4 usable = (len2 > 1e-30f) & ((len2 - len2) == 0.0f);  // the difference is NaN for infinities and NaN
    if (!all_lanes(usable)) return false;
    f32x4 len = sqrt_lanes(len2);
    n = {n.x / len, n.y / len, n.z / len};
    if (!double_sided) return true;
    Vec3x4 to_eye{eye.x - world.x, eye.y - world.y, eye.z - world.z};
    // -n where n faces away: the sign bits flipped (what negation does) by one xor per component.
    i32x4 flip = (dot(n, to_eye) < 0.0f) & std::int32_t(0x80000000u);
    n = {f32x4(i32x4(n.x) ^ flip), f32x4(i32x4(n.y) ^ flip), f32x4(i32x4(n.z) ^ flip)};
    return true;
}

// interpolate.h quad_uv_derivatives from the weights of lanes 0, 1, 2 (uv_of per lane: (w0 a + w1 b) + w2 c in
// double, then the differences rounded to float, zero unless both components are finite).
[[gnu::always_inline]] inline UvDerivatives uv_derivatives(const f64x4 (&w)[3], const TriangleRef& t) {
    // Corner i's uv in double, (u_i, v_i), from one conversion of its two floats (exact), then broadcast.
    f64x2 c[3];
    for (int i = 0; i < 3; ++i) {  // cvtps2pd as an intrinsic: the generic conversion became two cvtss2sd
        double two_floats;
        __builtin_memcpy(&two_floats, &t.corner[i].uv, sizeof two_floats);
        c[i] = f64x2(_mm_cvtps_pd(_mm_castpd_ps(_mm_set_sd(two_floats))));
    }
    f64x4 u = w[0] * __builtin_shufflevector(c[0], c[0], 0, 0, 0, 0) +
              w[1] * __builtin_shufflevector(c[1], c[1], 0, 0, 0, 0) +
              w[2] * __builtin_shufflevector(c[2], c[2], 0, 0, 0, 0);
    f64x4 v = w[0] * __builtin_shufflevector(c[0], c[0], 1, 1, 1, 1) +
              w[1] * __builtin_shufflevector(c[1], c[1], 1, 1, 1, 1) +
              w[2] * __builtin_shufflevector(c[2], c[2], 1, 1, 1, 1);
    // dx = (u1 - u0, v1 - v0), dy = (u2 - u0, v2 - v0) in one vector, rounded to float in one conversion.
    f64x4 ahead = __builtin_shufflevector(u, v, 1, 5, 2, 6), from = __builtin_shufflevector(u, v, 0, 4, 0, 4);
    f32x4 d = __builtin_convertvector(ahead - from, f32x4);
    i32x4 finite = (d - d) == 0.0f;  // the difference is NaN for infinities and NaN
    finite &= __builtin_shufflevector(finite, finite, 1, 0, 3, 2);  // both components of each derivative
    d = finite ? d : f32x4{0.0f, 0.0f, 0.0f, 0.0f};
    static_assert(sizeof(UvDerivatives) == sizeof d);
    UvDerivatives duv;
    __builtin_memcpy(static_cast<void*>(&duv), &d, sizeof d);  // two trivially copyable glm::vec2
    return duv;
}

} // namespace

QuadCentres quad_centres(int qx, int qy, const PixelGrid& grid) {
    glm::dvec2 top_left = pixel_to_ndc(double(qx) + 0.5, double(qy) + 0.5, grid.width, grid.height);
    glm::dvec2 bottom_right = pixel_to_ndc(double(qx + 1) + 0.5, double(qy + 1) + 0.5, grid.width, grid.height);
    return {{top_left.x, bottom_right.x}, {top_left.y, bottom_right.y}};
}

void PixelCentres::set(const PixelRect& rect, const PixelGrid& grid) {
    x0_ = rect.x0 & ~1, y0_ = rect.y0 & ~1;
    x_.resize(std::size_t((rect.x1 | 1) - x0_ + 1));
    y_.resize(std::size_t((rect.y1 | 1) - y0_ + 1));
    for (std::size_t i = 0; i < x_.size(); ++i) x_[i] = pixel_to_ndc(double(x0_ + int(i)) + 0.5, 0.5, grid.width, grid.height).x;
    for (std::size_t j = 0; j < y_.size(); ++j) y_[j] = pixel_to_ndc(0.5, double(y0_ + int(j)) + 0.5, grid.width, grid.height).y;
}

namespace {

// A quad's four lanes as computed, one vector per component: what QuadLanes holds, before it is stored.
struct LaneValues {
    f64x4 w[3];       // varying weights, corner i's in w[i]
    f32x4 eye_depth;
    Vec3x4 world, normal;
    f32x4 u, v;
    UvDerivatives duv;
};

// quad_lanes' double arithmetic: the varying weights and the eye depth of the quad's lanes. False where the
// triangle is degenerate in double.
[[gnu::always_inline]] inline bool weight_lanes(const TriangleSetup& s, const QuadCentres& centres, Interpolation mode,
                                                f64x4 (&w)[3], f32x4& eye_depth) {
    if (!s.usable()) return false;
    f64x4 nx = {centres.x[0], centres.x[1], centres.x[0], centres.x[1]};
    f64x4 ny = {centres.y[0], centres.y[0], centres.y[1], centres.y[1]};
    const glm::dvec2 &a = s.ndc[0], &b = s.ndc[1], &c = s.ndc[2];
    f64x4 bary[3];
    barycentric(b, c, nx, ny, s.inv_area, bary[0]);
    barycentric(c, a, nx, ny, s.inv_area, bary[1]);
    barycentric(a, b, nx, ny, s.inv_area, bary[2]);
    // varying_weights and eye_depth: sum b_i / w_i is also dot(b, inv_w), its reciprocal the eye depth.
    f64x4 q[3] = {bary[0] * s.inv_w.x, bary[1] * s.inv_w.y, bary[2] * s.inv_w.z};
    f64x4 sum = q[0] + q[1] + q[2];
    f64x4 reciprocal = 1.0 / sum;
    for (int i = 0; i < 3; ++i) w[i] = bary[i];
    if (mode == Interpolation::perspective) {
        i64x4 ahead = sum > 0.0;
        i64x4 overflow = ahead & ~(reciprocal < std::numeric_limits<double>::infinity());
        for (int i = 0; i < 3; ++i) w[i] = ahead ? q[i] * reciprocal : bary[i];
        if (any_lane(overflow))  // varying_weights divides there
            for (int i = 0; i < 3; ++i) w[i] = overflow ? q[i] / sum : w[i];
    }
    eye_depth = __builtin_convertvector(reciprocal, f32x4);
    return true;
}

// The weights rounded to float, as interpolate does.
[[gnu::always_inline]] inline void float_weights(const f64x4 (&w)[3], f32x4 (&fw)[3]) {
    for (int i = 0; i < 3; ++i) fw[i] = __builtin_convertvector(w[i], f32x4);
}

// quad_lanes' arithmetic (its contract), into vectors.
[[gnu::always_inline]] inline bool lane_values(const TriangleSetup& s, const TriangleRef& t, const QuadCentres& centres,
                                               Interpolation mode, glm::vec3 eye, bool double_sided, LaneValues& out) {
    if (!weight_lanes(s, centres, mode, out.w, out.eye_depth)) return false;
    f32x4 fw[3];
    float_weights(out.w, fw);
    const ClipVertex &v0 = t.corner[0], &v1 = t.corner[1], &v2 = t.corner[2];
    out.world = blend(fw, v0.world, v1.world, v2.world);
    out.normal = blend(fw, v0.normal, v1.normal, v2.normal);
    if (!unit_normal(out.normal, out.world, eye, double_sided)) return false;
    out.u = blend(fw, v0.uv.x, v1.uv.x, v2.uv.x), out.v = blend(fw, v0.uv.y, v1.uv.y, v2.uv.y);
    out.duv = uv_derivatives(out.w, t);
    return true;
}

// Lanes (w[0]_k, w[1]_k, w[2]_k) stored as four consecutive glm::dvec3.
[[gnu::always_inline]] inline void store_dvec3s(glm::dvec3* out, const f64x4 (&w)[3]) {
    static_assert(sizeof(glm::dvec3) == 3 * sizeof(double));
    f64x2 packed[6] = {__builtin_shufflevector(w[0], w[1], 0, 4), __builtin_shufflevector(w[2], w[0], 0, 5),
                       __builtin_shufflevector(w[1], w[2], 1, 5), __builtin_shufflevector(w[0], w[1], 2, 6),
                       __builtin_shufflevector(w[2], w[0], 2, 7), __builtin_shufflevector(w[1], w[2], 3, 7)};
    __builtin_memcpy(out, packed, sizeof packed);
}

// The same glm::vec2 four times.
[[gnu::always_inline]] inline void store_four(glm::vec2* out, glm::vec2 a) {
    f32x4 pair = {a.x, a.y, a.x, a.y};
    f32x4 packed[2] = {pair, pair};
    __builtin_memcpy(out, packed, sizeof packed);
}

// The lanes into a QuadLanes (its weights only with `weights`).
[[gnu::always_inline]] inline void store_lanes(const LaneValues& l, bool weights, QuadLanes& out) {
    out.duv = l.duv;
    if (weights) store_dvec3s(out.w, l.w);
    __builtin_memcpy(out.eye_depth, &l.eye_depth, sizeof l.eye_depth);
    store_vec3s(out.world, l.world);
    store_vec3s(out.normal, l.normal);
    store_vec2s(out.uv, {l.u, l.v});
}

} // namespace

[[gnu::target_clones("avx2", "default")]] bool quad_lanes(const TriangleSetup& s, const TriangleRef& t,
                                                          const QuadCentres& centres, Interpolation mode,
                                                          glm::vec3 eye, bool double_sided, QuadLanes& out,
                                                          bool weights) {
    LaneValues l;
    if (!lane_values(s, t, centres, mode, eye, double_sided, l)) return false;
    store_lanes(l, weights, out);
    return true;
}

namespace {

// quad_lanes_many's loop, one quad at a time in 4 lanes.
std::uint32_t quad_lanes_each(const QuadInput* in, std::size_t count, Interpolation mode, glm::vec3 eye) {
    std::uint32_t done = 0;
    for (std::size_t j = 0; j < count; ++j) {
        LaneValues l;
        if (!lane_values(*in[j].setup, *in[j].triangle, *in[j].centres, mode, eye, in[j].double_sided, l)) continue;
        store_lanes(l, false, *in[j].out);
        done |= 1u << j;
    }
    return done;
}

// Two quads of one triangle side by side in 8 lanes (core/lanes8.h: lanes 0-3 the first quad's, 4-7 the second's):
// each quad's double arithmetic in 4 lanes (weight_lanes), then the float arithmetic of both (the blends, the unit
// normal) in 8. Each lane does lane_values' operations in the same order, so the same bits. Built for AVX2 only.
namespace pair8 {

using lanes8::f32x8, lanes8::i32x8, lanes8::Vec3x8;
#define RT_PAIR_LANES [[gnu::always_inline, gnu::target("avx2")]] inline

RT_PAIR_LANES f32x8 blend(const f32x8 (&w)[3], float a, float b, float c) { return w[0] * a + w[1] * b + w[2] * c; }

RT_PAIR_LANES Vec3x8 blend(const f32x8 (&w)[3], glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    return {blend(w, a.x, b.x, c.x), blend(w, a.y, b.y, c.y), blend(w, a.z, b.z, c.z)};
}

// unit_normal of both quads: bit 0 of the result whether the first quad's lanes all have a usable length, bit 1
// the second's. A quad without is dropped, so its lanes' values (NaN, say) are read by nothing.
RT_PAIR_LANES unsigned unit_normals(Vec3x8& n, const Vec3x8& world, glm::vec3 eye, bool double_sided) {
    f32x8 len2 = lanes8::dot(n, n);
    i32x8 usable = (len2 > 1e-30f) & ((len2 - len2) == 0.0f);  // the difference is NaN for infinities and NaN
    unsigned lanes = unsigned(_mm256_movemask_ps(__m256(usable)));
    unsigned quads = ((lanes & 15u) == 15u ? 1u : 0u) | ((lanes >> 4) == 15u ? 2u : 0u);
    if (quads == 0) return 0;
    f32x8 len = lanes8::sqrt_lanes(len2);
    n = {n.x / len, n.y / len, n.z / len};
    if (!double_sided) return quads;
    Vec3x8 to_eye{eye.x - world.x, eye.y - world.y, eye.z - world.z};
    i32x8 flip = (lanes8::dot(n, to_eye) < 0.0f) & std::int32_t(0x80000000u);
    n = {f32x8(i32x8(n.x) ^ flip), f32x8(i32x8(n.y) ^ flip), f32x8(i32x8(n.z) ^ flip)};
    return quads;
}

// lane_values of quads a and b (centres ca and cb) of one triangle: bit 0 of the result a's return value, bit 1 b's.
RT_PAIR_LANES unsigned lane_values(const TriangleSetup& s, const TriangleRef& t, const QuadCentres& ca,
                                   const QuadCentres& cb, Interpolation mode, glm::vec3 eye, bool double_sided,
                                   LaneValues& a, LaneValues& b) {
    if (!weight_lanes(s, ca, mode, a.w, a.eye_depth) || !weight_lanes(s, cb, mode, b.w, b.eye_depth)) return 0;
    f32x4 fa[3], fb[3];
    float_weights(a.w, fa), float_weights(b.w, fb);
    const f32x8 fw[3] = {lanes8::join(fa[0], fb[0]), lanes8::join(fa[1], fb[1]), lanes8::join(fa[2], fb[2])};
    const ClipVertex &v0 = t.corner[0], &v1 = t.corner[1], &v2 = t.corner[2];
    const Vec3x8 world = blend(fw, v0.world, v1.world, v2.world);
    Vec3x8 normal = blend(fw, v0.normal, v1.normal, v2.normal);
    const unsigned quads = unit_normals(normal, world, eye, double_sided);
    if (quads == 0) return 0;
    const f32x8 u = blend(fw, v0.uv.x, v1.uv.x, v2.uv.x), v = blend(fw, v0.uv.y, v1.uv.y, v2.uv.y);
    a.world = lanes8::low(world), a.normal = lanes8::low(normal), a.u = lanes8::low(u), a.v = lanes8::low(v);
    b.world = lanes8::high(world), b.normal = lanes8::high(normal), b.u = lanes8::high(u), b.v = lanes8::high(v);
    if (quads & 1u) a.duv = uv_derivatives(a.w, t);
    if (quads & 2u) b.duv = uv_derivatives(b.w, t);
    return quads;
}

#undef RT_PAIR_LANES

} // namespace pair8

// quad_lanes_many's loop for AVX2: two quads at a time in 8 lanes where they see one triangle (as a run of quads
// along a row mostly does), else one in 4.
[[gnu::target("avx2")]] std::uint32_t quad_lanes_pairs(const QuadInput* in, std::size_t count, Interpolation mode,
                                                      glm::vec3 eye) {
    std::uint32_t done = 0;
    for (std::size_t j = 0; j < count;) {
        const QuadInput& p = in[j];
        if (j + 1 < count && in[j + 1].triangle == p.triangle && in[j + 1].setup == p.setup &&
            in[j + 1].double_sided == p.double_sided) {
            LaneValues a, b;
            unsigned quads = pair8::lane_values(*p.setup, *p.triangle, *p.centres, *in[j + 1].centres, mode, eye,
                                                p.double_sided, a, b);
            if (quads & 1u) store_lanes(a, false, *p.out), done |= 1u << j;
            if (quads & 2u) store_lanes(b, false, *in[j + 1].out), done |= 1u << (j + 1);
            j += 2;
            continue;
        }
        LaneValues l;
        if (lane_values(*p.setup, *p.triangle, *p.centres, mode, eye, p.double_sided, l)) {
            store_lanes(l, false, *p.out);
            done |= 1u << j;
        }
        ++j;
    }
    return done;
}

} // namespace

std::uint32_t quad_lanes_many(const QuadInput* in, std::size_t count, Interpolation mode, glm::vec3 eye,
                              int max_lanes) {
    if (max_lanes >= 8 && lanes8::cpu_has_avx2()) return quad_lanes_pairs(in, count, mode, eye);
    return quad_lanes_each(in, count, mode, eye);
}

// The lanes stored straight from their vectors into the batch's arrays: no QuadLanes in between, which would cost
// a store and a load of each value.
[[gnu::target_clones("avx2", "default")]] bool append_quad_lanes(const TriangleSetup& s, const TriangleRef& t,
                                                                 const QuadCentres& centres, Interpolation mode,
                                                                 glm::vec3 eye, bool double_sided,
                                                                 const QuadStamp& stamp, FragmentBatch& batch) {
    LaneValues l;
    if (!lane_values(s, t, centres, mode, eye, double_sided, l)) return false;
    std::size_t first = batch.gathered;
    batch.gathered += 4;
    const i32x4 x = {stamp.qx, stamp.qx + 1, stamp.qx, stamp.qx + 1};
    const i32x4 y = {stamp.qy, stamp.qy, stamp.qy + 1, stamp.qy + 1};
    const i32x4 material = {stamp.material, stamp.material, stamp.material, stamp.material};
    const i32x4 object_id = {stamp.object_id, stamp.object_id, stamp.object_id, stamp.object_id};
    const u32x4 corners = {stamp.corners, stamp.corners, stamp.corners, stamp.corners};
    __builtin_memcpy(batch.x.data() + first, &x, sizeof x);
    __builtin_memcpy(batch.y.data() + first, &y, sizeof y);
    __builtin_memcpy(batch.material.data() + first, &material, sizeof material);
    __builtin_memcpy(batch.object_id.data() + first, &object_id, sizeof object_id);
    __builtin_memcpy(batch.corners.data() + first, &corners, sizeof corners);
    __builtin_memcpy(batch.eye_depth.data() + first, &l.eye_depth, sizeof l.eye_depth);
    store_vec3s(batch.position.data() + first, l.world);
    store_vec3s(batch.normal.data() + first, l.normal);
    store_vec2s(batch.uv.data() + first, {l.u, l.v});
    store_four(batch.duv_dx.data() + first, l.duv.dx);
    store_four(batch.duv_dy.data() + first, l.duv.dy);
    store_dvec3s(batch.weights.data() + first, l.w);
    return true;
}

} // namespace rt::raster
