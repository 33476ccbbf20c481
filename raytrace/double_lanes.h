// Eight doubles that one AVX-512 operation processes at once, for the truth's chains of double divisions and
// square roots (ray generation, ray differentials, normals): the divider of this project's x86-64 CPUs takes
// about the same time per instruction at any vector width, so eight lanes cost what two do. Every operation is
// IEEE per lane, rounded as the scalar operation would be, so a computation written lane-wise in the scalar
// code's order gives the scalar code's bits; the files compile with -ffp-contract=off (no fused multiply-add).
// Code using these lanes is marked RT_WIDE_LANES and runs only where wide_lanes() says the CPU has them; the
// two-lane DoublePair path (double_pair.h, SSE2) stays for every other CPU and gives the same bits.
#pragma once

namespace rt {

typedef double Double8 __attribute__((vector_size(64)));
typedef float Float8 __attribute__((vector_size(32)));

#define RT_WIDE_LANES __attribute__((target("avx512f")))

// Whether this CPU runs RT_WIDE_LANES code (AVX-512F), asked once.
bool wide_lanes();

RT_WIDE_LANES inline Double8 splat8(double v) { return Double8{v, v, v, v, v, v, v, v}; }

// Each lane's IEEE square root, rounding as the current mode (4 is _MM_FROUND_CUR_DIRECTION): _mm512_sqrt_pd's
// builtin, spelled per compiler (GCC 12's intrinsic warns about its undefined pass-through; clang, for the fuzz
// build, has no masked form).
#if defined(__clang__)
RT_WIDE_LANES inline Double8 sqrt8(Double8 v) { return __builtin_ia32_sqrtpd512(v, 4); }
#else
RT_WIDE_LANES inline Double8 sqrt8(Double8 v) { return __builtin_ia32_sqrtpd512_mask(v, v, 0xff, 4); }
#endif

} // namespace rt
