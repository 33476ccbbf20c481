// Eight lanes for AVX2: two quads side by side, lanes 0-3 the first quad's points (core/lanes4.h's lane order),
// lanes 4-7 the second's. Every lane does the 4-lane code's operations in the same order, so the bits are the
// same; what changes is that one 256-bit instruction does the work of two 128-bit ones (llvmpipe's width).
//
// The functions here are built for AVX2 only (gnu::target("avx2"), no FMA: nothing is contracted) and may be
// called only from code built for AVX2 that runs where cpu_has_avx2() is true. Callers keep their 4-lane code
// as the other road: a CPU without AVX2 runs it, and tests compare the two bit for bit.
#pragma once

#include "core/lanes4.h"

#include <glm/vec3.hpp>
#include <immintrin.h>

#include <cstdint>

namespace rt::lanes8 {

using f32x8 = float __attribute__((vector_size(32)));
using i32x8 = std::int32_t __attribute__((vector_size(32)));

struct Vec3x8 {
    f32x8 x, y, z;
};

// Whether this CPU runs AVX2 code: a test of the bit that libgcc's constructor found (a load and a test; a
// function-local static's guard made each texture lookup save and restore registers around it). Not for code that
// runs before the program's constructors, which would have to call __builtin_cpu_init first.
inline bool cpu_has_avx2() { return __builtin_cpu_supports("avx2"); }

[[gnu::always_inline, gnu::target("avx2")]] inline f32x8 splat8(float v) { return f32x8{v, v, v, v, v, v, v, v}; }

[[gnu::always_inline, gnu::target("avx2")]] inline i32x8 splat8_int(std::int32_t v) {
    return i32x8{v, v, v, v, v, v, v, v};
}

// Whether every lane of a comparison's mask (lanes -1 or 0) is true: the eight sign bits in one instruction, as
// lanes4::all_lanes.
[[gnu::always_inline, gnu::target("avx2")]] inline bool all_lanes(i32x8 m) {
    return _mm256_movemask_ps(__m256(m)) == 255;
}

// Whether no lane of a comparison's mask is true, as lanes4::no_lane.
[[gnu::always_inline, gnu::target("avx2")]] inline bool no_lane(i32x8 m) { return _mm256_movemask_ps(__m256(m)) == 0; }

// Lanes 0-3 from a, 4-7 from b.
[[gnu::always_inline, gnu::target("avx2")]] inline f32x8 join(lanes4::f32x4 a, lanes4::f32x4 b) {
    return __builtin_shufflevector(a, b, 0, 1, 2, 3, 4, 5, 6, 7);
}

[[gnu::always_inline, gnu::target("avx2")]] inline Vec3x8 join(const lanes4::Vec3x4& a, const lanes4::Vec3x4& b) {
    return {join(a.x, b.x), join(a.y, b.y), join(a.z, b.z)};
}

// Lanes 0-3 (the first quad's) and 4-7 (the second's).
[[gnu::always_inline, gnu::target("avx2")]] inline lanes4::f32x4 low(f32x8 v) {
    return __builtin_shufflevector(v, v, 0, 1, 2, 3);
}

[[gnu::always_inline, gnu::target("avx2")]] inline lanes4::f32x4 high(f32x8 v) {
    return __builtin_shufflevector(v, v, 4, 5, 6, 7);
}

[[gnu::always_inline, gnu::target("avx2")]] inline lanes4::i32x4 low(i32x8 v) {
    return __builtin_shufflevector(v, v, 0, 1, 2, 3);
}

[[gnu::always_inline, gnu::target("avx2")]] inline lanes4::i32x4 high(i32x8 v) {
    return __builtin_shufflevector(v, v, 4, 5, 6, 7);
}

// The first quad's points (lanes 0-3) and the second's (4-7) of v, as 4-lane vectors.
[[gnu::always_inline, gnu::target("avx2")]] inline lanes4::Vec3x4 low(const Vec3x8& v) {
    return {low(v.x), low(v.y), low(v.z)};
}

[[gnu::always_inline, gnu::target("avx2")]] inline lanes4::Vec3x4 high(const Vec3x8& v) {
    return {high(v.x), high(v.y), high(v.z)};
}

// std::sqrt of each lane (correctly rounded, as std::sqrt and lanes4's _mm_sqrt_ps).
[[gnu::always_inline, gnu::target("avx2")]] inline f32x8 sqrt_lanes(f32x8 v) {
    return f32x8(_mm256_sqrt_ps(__m256(v)));
}

// glm::dot of vec3 per lane: (x + y) + z, as lanes4's.
[[gnu::always_inline, gnu::target("avx2")]] inline f32x8 dot(const Vec3x8& a, const Vec3x8& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

// Points a[0..3] in lanes 0-3 and b[0..3] in lanes 4-7, one vector per coordinate (lanes4::load_vec3s twice).
[[gnu::always_inline, gnu::target("avx2")]] inline Vec3x8 load_vec3s(const glm::vec3* a, const glm::vec3* b) {
    return join(lanes4::load_vec3s(a), lanes4::load_vec3s(b));
}

} // namespace rt::lanes8
