// Four lanes in GCC's vector extensions (the __attribute__ spelling, which clang, the fuzzers' compiler, reads
// too), for the raster's and the shading's quad code: lane k is point (or pixel) k of a 2x2 quad. Baseline x86-64
// runs a 4-lane double operation as two SSE2 ones, an AVX2 build (target_clones) as one; every lane does the
// scalar code's operations in the same order, so the bits are the scalar code's.
//
// A quad's points are stored as four consecutive glm::vec3 (the fragment batch, shade_quad's inputs and outputs);
// load_vec3s and store_vec3s turn them into one vector per coordinate and back with three 16-byte memory
// operations and a few shuffles instead of an insert or extract per float (fewer instructions in the gathering
// and the shading; not in the shadow lookup, whose loads the compiler folds into its inserts: count before using).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <immintrin.h>

#include <cstdint>

namespace rt::lanes4 {

using f32x4 = float __attribute__((vector_size(16)));
using i32x4 = std::int32_t __attribute__((vector_size(16)));
using u32x4 = std::uint32_t __attribute__((vector_size(16)));
using f64x2 = double __attribute__((vector_size(16)));
using f64x4 = double __attribute__((vector_size(32)));
using i64x2 = std::int64_t __attribute__((vector_size(16)));
using i64x4 = std::int64_t __attribute__((vector_size(32)));

struct Vec3x4 {
    f32x4 x, y, z;
};

// Whether every lane of a comparison's mask (lanes -1 or 0) is true, or none is: the sign bits in one SSE
// instruction, where testing lane by lane costs an extract and a branch per lane.
[[gnu::always_inline]] inline bool all_lanes(i32x4 m) { return _mm_movemask_ps(__m128(m)) == 15; }
[[gnu::always_inline]] inline bool no_lane(i32x4 m) { return _mm_movemask_ps(__m128(m)) == 0; }

// Whether some lane of a double comparison's mask is true: the halves or'ed, their sign bits in one instruction
// (by reference: 32-byte vectors are not passed in registers by the baseline build).
[[gnu::always_inline]] inline bool any_lane(const i64x4& m) {
    i64x2 low = __builtin_shufflevector(m, m, 0, 1), high = __builtin_shufflevector(m, m, 2, 3);
    return _mm_movemask_pd(__m128d(low | high)) != 0;
}

static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "four glm::vec3 are 12 consecutive floats");

// Points p[0..3] as one vector per coordinate.
[[gnu::always_inline]] inline Vec3x4 load_vec3s(const glm::vec3* p) {
    f32x4 a, b, c;  // x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3
    __builtin_memcpy(&a, p, sizeof a);
    __builtin_memcpy(&b, reinterpret_cast<const float*>(p) + 4, sizeof b);
    __builtin_memcpy(&c, reinterpret_cast<const float*>(p) + 8, sizeof c);
    // Seven shufps, each taking two lanes of its first operand and two of its second (intrinsics, which the
    // compiler keeps, where generic shuffles were merged into byte shuffles and ors of twice as many instructions).
    __m128 ma = __m128(a), mb = __m128(b), mc = __m128(c);
    __m128 x23 = _mm_shuffle_ps(mb, mc, _MM_SHUFFLE(1, 1, 2, 2));   // x2 x2 x3 x3
    __m128 y01 = _mm_shuffle_ps(ma, mb, _MM_SHUFFLE(0, 0, 1, 1));   // y0 y0 y1 y1
    __m128 y23 = _mm_shuffle_ps(mb, mc, _MM_SHUFFLE(2, 2, 3, 3));   // y2 y2 y3 y3
    __m128 z01 = _mm_shuffle_ps(ma, mb, _MM_SHUFFLE(1, 1, 2, 2));   // z0 z0 z1 z1
    return {f32x4(_mm_shuffle_ps(ma, x23, _MM_SHUFFLE(2, 0, 3, 0))),  // x0 x1 x2 x3
            f32x4(_mm_shuffle_ps(y01, y23, _MM_SHUFFLE(2, 0, 2, 0))),
            f32x4(_mm_shuffle_ps(z01, mc, _MM_SHUFFLE(3, 0, 2, 0)))};   // z0 z1 z2 z3
}

// The lanes of v stored as points out[0..3].
[[gnu::always_inline]] inline void store_vec3s(glm::vec3* out, const Vec3x4& v) {
    // Two unpacks and seven shufps (intrinsics, as in load_vec3s).
    __m128 x = __m128(v.x), y = __m128(v.y), z = __m128(v.z);
    __m128 xy01 = _mm_unpacklo_ps(x, y);                           // x0 y0 x1 y1
    __m128 xy23 = _mm_unpackhi_ps(x, y);                           // x2 y2 x3 y3
    __m128 zx01 = _mm_shuffle_ps(z, x, _MM_SHUFFLE(1, 1, 0, 0));   // z0 z0 x1 x1
    __m128 yz1 = _mm_shuffle_ps(y, z, _MM_SHUFFLE(1, 1, 1, 1));    // y1 y1 z1 z1
    __m128 zx23 = _mm_shuffle_ps(z, xy23, _MM_SHUFFLE(2, 2, 2, 2)); // z2 z2 x3 x3
    __m128 yz3 = _mm_shuffle_ps(xy23, z, _MM_SHUFFLE(3, 3, 3, 3));  // y3 y3 z3 z3
    __m128 packed[3] = {_mm_shuffle_ps(xy01, zx01, _MM_SHUFFLE(2, 0, 1, 0)),   // x0 y0 z0 x1
                        _mm_shuffle_ps(yz1, xy23, _MM_SHUFFLE(1, 0, 2, 0)),    // y1 z1 x2 y2
                        _mm_shuffle_ps(zx23, yz3, _MM_SHUFFLE(2, 0, 2, 0))};   // z2 x3 y3 z3
    __builtin_memcpy(out, packed, sizeof packed);
}

static_assert(sizeof(glm::vec2) == 2 * sizeof(float), "four glm::vec2 are 8 consecutive floats");

struct Vec2x4 {
    f32x4 x, y;
};

// Points p[0..3] as one vector per coordinate.
[[gnu::always_inline]] inline Vec2x4 load_vec2s(const glm::vec2* p) {
    f32x4 a, b;  // x0 y0 x1 y1 | x2 y2 x3 y3
    __builtin_memcpy(&a, p, sizeof a);
    __builtin_memcpy(&b, reinterpret_cast<const float*>(p) + 4, sizeof b);
    return {__builtin_shufflevector(a, b, 0, 2, 4, 6), __builtin_shufflevector(a, b, 1, 3, 5, 7)};
}

// The lanes of v stored as points out[0..3].
[[gnu::always_inline]] inline void store_vec2s(glm::vec2* out, const Vec2x4& v) {
    f32x4 packed[2] = {__builtin_shufflevector(v.x, v.y, 0, 4, 1, 5), __builtin_shufflevector(v.x, v.y, 2, 6, 3, 7)};
    __builtin_memcpy(out, packed, sizeof packed);
}

} // namespace rt::lanes4
