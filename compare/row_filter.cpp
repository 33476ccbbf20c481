#include "compare/row_filter.h"

#include "core/lanes4.h"
#include "core/lanes8.h"

#include <cstring>

namespace rt {
namespace {

// Outputs in blocks of `vectors` vectors of V (GCC's generic vectors: whatever registers the target has) held
// while the taps are added in order; the tail one by one in the same order. The vector runs across outputs,
// never across the taps.
template <typename V, typename T, int vectors>
[[gnu::always_inline]] inline void weighted_block(const T* const* src, const T* k, int taps, T* out, int x) {
    constexpr int lanes = int(sizeof(V) / sizeof(T));
    V acc[vectors] = {};
    for (int t = 0; t < taps; ++t) {
        const T kt = k[t];
        for (int v = 0; v < vectors; ++v) {
            V s;
            std::memcpy(&s, src[t] + x + v * lanes, sizeof(V));
            acc[v] += kt * s;
        }
    }
    for (int v = 0; v < vectors; ++v) std::memcpy(out + x + v * lanes, &acc[v], sizeof(V));
}

template <typename V, typename T, int vectors>
[[gnu::always_inline]] inline void weighted_rows_impl(const T* const* src, const T* k, int taps, T* out, int n) {
    constexpr int block = vectors * int(sizeof(V) / sizeof(T));
    int x = 0;
    for (; x + block <= n; x += block) weighted_block<V, T, vectors>(src, k, taps, out, x);
    for (; x < n; ++x) {
        T acc = T(0);
        for (int t = 0; t < taps; ++t) acc += k[t] * src[t][x];
        out[x] = acc;
    }
}

// GCC vector types (core/lanes4.h, core/lanes8.h).
using lanes4::f32x4, lanes4::f64x2, lanes4::f64x4, lanes8::f32x8;

// One copy per instruction set: 256-bit registers where the CPU has AVX2, SSE2's 128-bit ones otherwise. The
// lanes are IEEE multiplies and adds either way (the library is built with -ffp-contract=off, so no fused
// multiply-add changes a rounding): the same bits on every machine.
[[gnu::target("avx2")]] void weighted_rows_avx2(const float* const* src, const float* k, int taps, float* out, int n) {
    weighted_rows_impl<f32x8, float, 4>(src, k, taps, out, n);
}

[[gnu::target("avx2")]] void weighted_rows_avx2(const double* const* src, const double* k, int taps, double* out, int n) {
    weighted_rows_impl<f64x4, double, 4>(src, k, taps, out, n);
}

void weighted_rows_sse2(const float* const* src, const float* k, int taps, float* out, int n) {
    weighted_rows_impl<f32x4, float, 6>(src, k, taps, out, n);
}

void weighted_rows_sse2(const double* const* src, const double* k, int taps, double* out, int n) {
    weighted_rows_impl<f64x2, double, 6>(src, k, taps, out, n);
}

bool have_avx2() {
    static const bool yes = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
    return yes;
}

} // namespace

void weighted_rows(const float* const* src, const float* k, int taps, float* out, int n) {
    if (have_avx2()) weighted_rows_avx2(src, k, taps, out, n);
    else weighted_rows_sse2(src, k, taps, out, n);
}

void weighted_rows(const double* const* src, const double* k, int taps, double* out, int n) {
    if (have_avx2()) weighted_rows_avx2(src, k, taps, out, n);
    else weighted_rows_sse2(src, k, taps, out, n);
}

} // namespace rt
