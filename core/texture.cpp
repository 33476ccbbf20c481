#include "core/texture.h"

#include "core/error.h"
#include "core/lanes4.h"
#include "core/lanes8.h"
#include "core/texture_quad.h"

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>
#include <immintrin.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace rt {

namespace {

// One level of the mip chain: a 2x2 box filter of `src` (sizes halve, rounding down, at least 1).
MipLevel downsample(const MipLevel& src) {
    MipLevel dst;
    dst.width = std::max(1, src.width / 2);
    dst.height = std::max(1, src.height / 2);
    dst.texels.resize(std::size_t(dst.width) * std::size_t(dst.height));
    for (int j = 0; j < dst.height; ++j) {
        for (int i = 0; i < dst.width; ++i) {
            int i0 = std::min(2 * i, src.width - 1), i1 = std::min(2 * i + 1, src.width - 1);
            int j0 = std::min(2 * j, src.height - 1), j1 = std::min(2 * j + 1, src.height - 1);
            auto t = [&](int x, int y) { return src.texels[std::size_t(y) * std::size_t(src.width) + std::size_t(x)]; };
            dst.texels[std::size_t(j) * std::size_t(dst.width) + std::size_t(i)] =
                0.25f * (t(i0, j0) + t(i1, j0) + t(i0, j1) + t(i1, j1));
        }
    }
    return dst;
}

void build_mip_chain(Texture& tex) {
    while (tex.levels.back().width > 1 || tex.levels.back().height > 1)
        tex.levels.push_back(downsample(tex.levels.back()));
}

// i modulo size in [0, size) (wrap_texel's repeat) and the same of i + 1, with one remainder, or none for a
// power-of-two size, where the low bits of two's complement are the remainder.
std::array<int, 2> repeat_pair(int i, int size) {
    int k = (size & (size - 1)) == 0 ? i & (size - 1) : i % size;
    if (k < 0) k += size;
    return {k, k + 1 == size ? 0 : k + 1};
}

// wrap_texel() of i and i + 1; inside [0, size) every wrap mode leaves both as they are, and the costly
// integer remainders are skipped (bilinear lookups are the truth's and the raster's hot path).
[[gnu::always_inline]] inline std::array<int, 2> wrap_pair(int i, int size, Wrap wrap) {
    if (i >= 0 && i + 1 < size) return {i, i + 1};
    if (wrap == Wrap::repeat) return repeat_pair(i, size);
    return {wrap_texel(i, size, wrap), wrap_texel(i + 1, size, wrap)};
}

// The bilinear blend of level m's texels in columns i and rows j (wrapped), fx and fy in [0, 1) the weights of the
// second column and row.
[[gnu::always_inline]] inline glm::vec4 blend_taps(const MipLevel& m, std::array<int, 2> i, std::array<int, 2> j,
                                                   float fx, float fy) {
    auto texel = [&](int x, int y) { return m.texels[std::size_t(y) * std::size_t(m.width) + std::size_t(x)]; };
    glm::vec4 top = glm::mix(texel(i[0], j[0]), texel(i[1], j[0]), fx);
    glm::vec4 bottom = glm::mix(texel(i[0], j[1]), texel(i[1], j[1]), fx);
    return glm::mix(top, bottom, fy);
}

// A texel-space coordinate's floor as an int: saturated at +-2^30, where float -> int is defined (sanitize_uv
// keeps |uv| <= 1e6, which a texture wider than 2147 texels takes past 2^31). Sane lookups never reach it.
[[gnu::always_inline]] inline int texel_floor(float x) {
    constexpr float limit = 1073741824.0f;
    return int(std::clamp(std::floor(x), -limit, limit));
}

// Bilinear filter within one level. uv in texture space; texel centres at (i + 0.5) / size. Always inlined:
// returned through a call, the vec4 goes through memory in two halves that the caller reloads as one, a stall
// that cost more than the filter's arithmetic.
[[gnu::always_inline]] inline glm::vec4 bilinear(const Texture& tex, int level, glm::vec2 uv, const Sampler& s) {
    const MipLevel& m = tex.levels[std::size_t(level)];
    float x = uv.x * float(m.width) - 0.5f;
    float y = uv.y * float(m.height) - 0.5f;
    float fx = x - std::floor(x), fy = y - std::floor(y);
    return blend_taps(m, wrap_pair(texel_floor(x), m.width, s.wrap_u), wrap_pair(texel_floor(y), m.height, s.wrap_v),
                      fx, fy);
}

// Four lanes (core/lanes4.h).
using lanes4::f32x4, lanes4::i32x4;

// The taps' byte offsets (16 bytes a texel) of up to 8 lanes in memory, t[0] t00's, t[1] t01's, t[2] t10's and
// t[3] t11's, read one at a time: a load each, where the compiler would take every one out of its vector register
// in one or two instructions. In a level with fewer than 2^27 texels the offsets fit an int.
struct TapOffsets {
    alignas(32) std::uint32_t t[4][8];
};
constexpr std::size_t offset_texels = std::size_t(1) << 27;

// The lookups' index arithmetic (core/texture_lanes.inc) in 4 lanes, one per point of a quad.
namespace quad4 {
using F = f32x4;
using I = i32x4;
using lanes4::all_lanes;
#define RT_TEXTURE_LANES [[gnu::always_inline]] inline
#include "core/texture_lanes.inc"
#undef RT_TEXTURE_LANES
} // namespace quad4

// The same in 8 lanes for AVX2: a quad's points at two mip levels, lanes 0-3 at the finer and 4-7 at the coarser.
namespace quad8 {
using F = lanes8::f32x8;
using I = lanes8::i32x8;
using lanes8::all_lanes;
#define RT_TEXTURE_LANES [[gnu::always_inline, gnu::target("avx2")]] inline
#include "core/texture_lanes.inc"
#undef RT_TEXTURE_LANES
} // namespace quad8

// Texel indices row * width + column fit an int in a level with fewer than 2^31 texels (any that fits in memory).
constexpr std::size_t int_indices = std::size_t(1) << 31;

// glm::mix(x, y, a) of two RGBA texels in one SSE register each: x * (1 - a) + y * a, channel by channel, the
// same operations in the same order (nothing is contracted: neither build has FMA), so the same bits.
[[gnu::always_inline]] inline __m128 mix_texels(__m128 x, __m128 y, float a) {
    return _mm_add_ps(_mm_mul_ps(x, _mm_set1_ps(1.0f - a)), _mm_mul_ps(y, _mm_set1_ps(a)));
}

// A texel as one 128-bit load (unaligned: glm::vec4 is aligned to 4 bytes only).
[[gnu::always_inline]] inline __m128 load_texel(const glm::vec4* t) {
    return _mm_loadu_ps(reinterpret_cast<const float*>(t));
}

[[gnu::always_inline]] inline bool power_of_two(int size) { return (size & (size - 1)) == 0; }

// bilinear() at four uvs (lane k is (u[k], v[k]), sanitized) in one level, each lane's RGBA in one register: the
// four lanes' floors, wraps and texel indices in 4-lane vectors, then per lane four 128-bit loads and blend_taps'
// three mixes in SSE (the same operations in the same order, so bilinear()'s bits).
[[gnu::always_inline]] inline void bilinear_quad(const Texture& tex, int level, f32x4 u, f32x4 v, const Sampler& s,
                                                 __m128 (&out)[4]) {
    const MipLevel& m = tex.levels[std::size_t(level)];
    quad4::Taps t;
    if (m.texels.size() >= int_indices || !quad4::tap_lanes(u, v, i32x4{} + m.width, i32x4{} + m.height,
                                                            power_of_two(m.width), power_of_two(m.height), s, t)) {
        for (int k = 0; k < 4; ++k) {
            glm::vec4 c = bilinear(tex, level, {u[k], v[k]}, s);
            out[k] = load_texel(&c);
        }
        return;
    }
    const glm::vec4* texels = m.texels.data();
    for (int k = 0; k < 4; ++k) {
        __m128 top = mix_texels(load_texel(texels + t.t00[k]), load_texel(texels + t.t01[k]), t.fx[k]);
        __m128 bottom = mix_texels(load_texel(texels + t.t10[k]), load_texel(texels + t.t11[k]), t.fx[k]);
        out[k] = mix_texels(top, bottom, t.fy[k]);
    }
}

// Lane k's level level[k]: its texels, and quad4::tap_lanes' taps at (u[k], v[k]) in it. False, where tap_lanes is
// or where level 0 (the largest) has `limit` texels or more, with t unset.
[[gnu::always_inline]] inline bool level_taps(const Texture& tex, i32x4 level, f32x4 u, f32x4 v, const Sampler& s,
                                              std::size_t limit, const glm::vec4* (&texels)[4], quad4::Taps& t) {
    i32x4 width, height;
    for (int k = 0; k < 4; ++k) {
        const MipLevel& m = tex.levels[std::size_t(level[k])];
        texels[k] = m.texels.data(), width[k] = m.width, height[k] = m.height;
    }
    return tex.levels.front().texels.size() < limit &&
           quad4::tap_lanes(u, v, width, height, lanes4::all_lanes((width & (width - 1)) == 0),
                            lanes4::all_lanes((height & (height - 1)) == 0), s, t);
}

// bilinear() at four uvs (lane k is (u[k], v[k]), sanitized), lane k in level level[k]: bilinear_quad()'s steps
// with each lane's level size, so bilinear()'s bits.
[[gnu::always_inline]] inline void bilinear_levels(const Texture& tex, i32x4 level, f32x4 u, f32x4 v,
                                                   const Sampler& s, __m128 (&out)[4]) {
    const glm::vec4* texels[4];
    quad4::Taps t;
    // With fewer than 2^31 texels in level 0, the largest, every level's indices fit an int.
    if (!level_taps(tex, level, u, v, s, int_indices, texels, t)) {
        for (int k = 0; k < 4; ++k) {
            glm::vec4 c = bilinear(tex, level[k], {u[k], v[k]}, s);
            out[k] = load_texel(&c);
        }
        return;
    }
    for (int k = 0; k < 4; ++k) {
        __m128 top = mix_texels(load_texel(texels[k] + t.t00[k]), load_texel(texels[k] + t.t01[k]), t.fx[k]);
        __m128 bottom = mix_texels(load_texel(texels[k] + t.t10[k]), load_texel(texels[k] + t.t11[k]), t.fx[k]);
        out[k] = mix_texels(top, bottom, t.fy[k]);
    }
}

glm::vec4 nearest(const Texture& tex, int level, glm::vec2 uv, const Sampler& s) {
    const MipLevel& m = tex.levels[std::size_t(level)];
    return fetch(tex, level, texel_floor(uv.x * float(m.width)), texel_floor(uv.y * float(m.height)), s);
}

// Keeps a coordinate finite and within a range where float -> int conversion is defined; a wrapped texture
// repeats every 2^20 texels at most in practice, so the clamp never changes a sane lookup.
glm::vec2 sanitize_uv(glm::vec2 uv) {
    constexpr float limit = 1.0e6f;
    if (!std::isfinite(uv.x)) uv.x = 0.0f;
    if (!std::isfinite(uv.y)) uv.y = 0.0f;
    return glm::clamp(uv, glm::vec2(-limit), glm::vec2(limit));
}

// sanitize_uv of four coordinates: a lane that is not finite (x - x is NaN) becomes 0, then the clamp. The limits
// are never -0 or NaN, so the order of the comparisons cannot change a result.
[[gnu::always_inline]] inline f32x4 sanitize_lanes(f32x4 x) {
    constexpr float limit = 1.0e6f;
    const f32x4 zero = {0.0f, 0.0f, 0.0f, 0.0f}, lo = zero - limit, hi = zero + limit;
    x = (x - x) == 0.0f ? x : zero;
    x = x < lo ? lo : x;
    return x > hi ? hi : x;
}

// Trilinear's two mip levels and the weight of the coarser: lod clamped to the chain (a non-finite lod reads
// level 0), l0 = floor(lod), l1 the next level (or l0 at the coarsest), f = lod - l0.
struct LevelBlend {
    int l0 = 0, l1 = 0;
    float f = 0.0f;
};

LevelBlend trilinear_levels(const Texture& tex, float lod) {
    float max_level = float(tex.levels.size() - 1);
    float l = std::isfinite(lod) ? std::clamp(lod, 0.0f, max_level) : 0.0f;
    int l0 = int(std::floor(l));
    return {l0, std::min(l0 + 1, int(max_level)), l - float(l0)};
}

// sample_quad()'s bilinear blends in AVX2, two lookups in one 256-bit vector (lookup a's RGBA in the low half, b's
// in the high). Each half does mix_texels()'s multiplications and addition on the same values in the same order,
// so bilinear_quad()'s bits: the weights 1 - fx etc. are the same single float subtraction, done in 8 lanes
// before they are spread over each half rather than after.

// Texels *a and *b in the low and high half.
[[gnu::always_inline, gnu::target("avx2")]] inline __m256 load_texels(const glm::vec4* a, const glm::vec4* b) {
    return _mm256_insertf128_ps(_mm256_castps128_ps256(load_texel(a)), load_texel(b), 1);
}

// Lane a of w in every lane of the low half, lane b in the high: one permute.
[[gnu::always_inline, gnu::target("avx2")]] inline __m256 halves(lanes8::f32x8 w, int a, int b) {
    return _mm256_permutevar8x32_ps(__m256(w), _mm256_setr_epi32(a, a, a, a, b, b, b, b));
}

// mix_texels() in both halves, x * (1 - a) + y * a, with the weights 1 - a and a of each half given.
[[gnu::always_inline, gnu::target("avx2")]] inline __m256 mix_texel_pairs(__m256 x, __m256 y, __m256 one_minus_a,
                                                                         __m256 a) {
    return _mm256_add_ps(_mm256_mul_ps(x, one_minus_a), _mm256_mul_ps(y, a));
}

// The texel `offset` bytes past t.
[[gnu::always_inline]] inline const glm::vec4* texel_at(const glm::vec4* t, std::uint32_t offset) {
    return reinterpret_cast<const glm::vec4*>(reinterpret_cast<const char*>(t) + offset);
}

// The weights of up to 8 lanes: 1 - fx, fx, 1 - fy, fy.
struct TapWeights {
    lanes8::f32x8 fx1, fx, fy1, fy;
};

[[gnu::always_inline, gnu::target("avx2")]] inline TapWeights tap_weights(lanes8::f32x8 fx, lanes8::f32x8 fy) {
    return {1.0f - fx, fx, 1.0f - fy, fy};
}

// One tap of lanes a and b, `offsets` bytes past ta and tb: the low and high half.
[[gnu::always_inline, gnu::target("avx2")]] inline __m256 tap_pair(const glm::vec4* ta, const glm::vec4* tb,
                                                                  const std::uint32_t (&offsets)[8], int a, int b) {
    return load_texels(texel_at(ta, offsets[a]), texel_at(tb, offsets[b]));
}

// blend_taps() of lanes a and b (levels whose texels start at ta and tb), the low and high half: bilinear_quad()'s
// three mixes for two lookups at once.
[[gnu::always_inline, gnu::target("avx2")]] inline __m256 blend_pair(const glm::vec4* ta, const glm::vec4* tb,
                                                                    const TapOffsets& o, const TapWeights& w, int a,
                                                                    int b) {
    const __m256 wx1 = halves(w.fx1, a, b), wx = halves(w.fx, a, b);
    __m256 top = mix_texel_pairs(tap_pair(ta, tb, o.t[0], a, b), tap_pair(ta, tb, o.t[1], a, b), wx1, wx);
    __m256 bottom = mix_texel_pairs(tap_pair(ta, tb, o.t[2], a, b), tap_pair(ta, tb, o.t[3], a, b), wx1, wx);
    return mix_texel_pairs(top, bottom, halves(w.fy1, a, b), halves(w.fy, a, b));
}

// bilinear_quad() in level `level`, the index arithmetic in 4 lanes (quad4's, the same) and the blends of points
// 0 and 1, then 2 and 3, two at a time. False, nothing written, where bilinear_quad() falls back to bilinear().
[[gnu::always_inline, gnu::target("avx2")]] inline bool one_level8(const Texture& tex, int level, f32x4 u, f32x4 v,
                                                                  const Sampler& s, glm::vec4 (&out)[4]) {
    const MipLevel& m = tex.levels[std::size_t(level)];
    quad4::Taps t;
    if (m.texels.size() >= offset_texels || !quad4::tap_lanes(u, v, i32x4{} + m.width, i32x4{} + m.height,
                                                              power_of_two(m.width), power_of_two(m.height), s, t))
        return false;
    TapOffsets o;
    quad4::store_offsets(t, o);
    const TapWeights w = tap_weights(lanes8::join(t.fx, t.fx), lanes8::join(t.fy, t.fy));
    const glm::vec4* texels = m.texels.data();
    for (int k = 0; k < 4; k += 2)
        _mm256_storeu_ps(reinterpret_cast<float*>(out + k), blend_pair(texels, texels, o, w, k, k + 1));
    return true;
}

// The trilinear quad lookup with a level blend (b.f > 0): the index arithmetic of levels b.l0 (lanes 0-3) and b.l1
// (lanes 4-7) in one 8-lane pass (quad8's, each lane bilinear_quad()'s operations on its level's size), each
// point's two levels blended side by side, then mix_texels(lower, upper, f) as lower * (1 - f) and upper * f in one
// multiplication and the halves' sum. False, nothing written, where either bilinear_quad() would fall back.
[[gnu::always_inline, gnu::target("avx2")]] inline bool two_levels8(const Texture& tex, LevelBlend b, f32x4 u,
                                                                   f32x4 v, const Sampler& s, glm::vec4 (&out)[4]) {
    const MipLevel &m0 = tex.levels[std::size_t(b.l0)], &m1 = tex.levels[std::size_t(b.l1)];
    const int w0 = m0.width, w1 = m1.width, h0 = m0.height, h1 = m1.height;
    quad8::Taps t;
    if (m0.texels.size() >= offset_texels ||  // l0 is the larger level
        !quad8::tap_lanes(lanes8::join(u, u), lanes8::join(v, v), lanes8::i32x8{w0, w0, w0, w0, w1, w1, w1, w1},
                          lanes8::i32x8{h0, h0, h0, h0, h1, h1, h1, h1}, power_of_two(w0) && power_of_two(w1),
                          power_of_two(h0) && power_of_two(h1), s, t))
        return false;
    TapOffsets o;
    quad8::store_offsets(t, o);
    const TapWeights w = tap_weights(t.fx, t.fy);
    const float g = 1.0f - b.f;
    const __m256 level_weights = _mm256_setr_ps(g, g, g, g, b.f, b.f, b.f, b.f);
    const glm::vec4 *lower = m0.texels.data(), *upper = m1.texels.data();
    for (int k = 0; k < 4; ++k) {
        __m256 c = _mm256_mul_ps(blend_pair(lower, upper, o, w, k, k + 4), level_weights);
        _mm_storeu_ps(reinterpret_cast<float*>(out + k),
                      _mm_add_ps(_mm256_castps256_ps128(c), _mm256_extractf128_ps(c, 1)));
    }
    return true;
}

} // namespace

Texture make_texture(const std::string& name, Image image) {
    RT_CHECK(image.width > 0 && image.height > 0);
    Texture tex;
    tex.name = name;
    tex.levels.push_back(MipLevel{image.width, image.height, std::move(image.rgba)});
    build_mip_chain(tex);
    return tex;
}

Texture make_checkerboard(const std::string& name, int resolution, int checks, glm::vec4 color_a,
                          glm::vec4 color_b) {
    RT_CHECK(resolution > 0 && checks > 0);
    Image image(resolution, resolution);
    for (int y = 0; y < resolution; ++y) {
        for (int x = 0; x < resolution; ++x) {
            int cx = x * checks / resolution, cy = y * checks / resolution;
            image.at(x, y) = ((cx + cy) % 2 == 0) ? color_a : color_b;
        }
    }
    return make_texture(name, image);
}

Texture make_checkerboard(const std::string& name, const CheckerboardParams& p) {
    return make_checkerboard(name, p.resolution, p.checks, glm::vec4(p.color_a, 1.0f), glm::vec4(p.color_b, 1.0f));
}

int wrap_texel(int i, int size, Wrap wrap) {
    switch (wrap) {
    case Wrap::clamp:
        return std::clamp(i, 0, size - 1);
    case Wrap::mirror: {
        int period = 2 * size;
        int k = ((i % period) + period) % period;
        return k < size ? k : period - 1 - k;
    }
    case Wrap::repeat:
    default:
        return ((i % size) + size) % size;
    }
}

glm::vec4 fetch(const Texture& tex, int level, int i, int j, const Sampler& s) {
    const MipLevel& m = tex.levels[std::size_t(level)];
    int x = wrap_texel(i, m.width, s.wrap_u);
    int y = wrap_texel(j, m.height, s.wrap_v);
    return m.texels[std::size_t(y) * std::size_t(m.width) + std::size_t(x)];
}

glm::vec4 sample(const Texture& tex, const Sampler& s, glm::vec2 uv, float lod) {
    RT_CHECK(!tex.levels.empty());
    uv = sanitize_uv(uv);
    switch (s.filter) {
    case Filter::nearest:
        return nearest(tex, 0, uv, s);
    case Filter::bilinear:
        return bilinear(tex, 0, uv, s);
    case Filter::trilinear:
    default: {
        const LevelBlend b = trilinear_levels(tex, lod);
        glm::vec4 a = bilinear(tex, b.l0, uv, s);
        return b.f > 0.0f ? glm::mix(a, bilinear(tex, b.l1, uv, s), b.f) : a;
    }
    }
}

// sample_quad() in 4 lanes. Built for AVX2 and for baseline x86-64, picked at load time by the CPU (AVX2 without
// FMA: no operation is contracted, both builds give the same bits).
[[gnu::target_clones("avx2", "default")]] void sample_quad4(const Texture& tex, const Sampler& s, const glm::vec2* uv,
                                                            float lod, glm::vec4 (&out)[4]) {
    lanes4::Vec2x4 given = lanes4::load_vec2s(uv);
    f32x4 u = sanitize_lanes(given.x), v = sanitize_lanes(given.y);
    if (s.filter == Filter::nearest) {
        for (int k = 0; k < 4; ++k) out[k] = nearest(tex, 0, {u[k], v[k]}, s);
        return;
    }
    __m128 lower[4];
    if (s.filter == Filter::bilinear) {
        bilinear_quad(tex, 0, u, v, s, lower);
    } else {  // trilinear
        const LevelBlend b = trilinear_levels(tex, lod);
        bilinear_quad(tex, b.l0, u, v, s, lower);
        if (b.f > 0.0f) {
            __m128 upper[4];
            bilinear_quad(tex, b.l1, u, v, s, upper);
            for (int k = 0; k < 4; ++k) lower[k] = mix_texels(lower[k], upper[k], b.f);
        }
    }
    for (int k = 0; k < 4; ++k) _mm_storeu_ps(reinterpret_cast<float*>(&out[k]), lower[k]);
}

namespace {

// sample_quad() for a bilinear or trilinear filter in AVX2: in 8 lanes, or where a level's lookup would fall back
// to bilinear(), all of it by sample_quad4(). Returns the lane count, as sample_quad().
[[gnu::target("avx2")]] int sample_quad8(const Texture& tex, const Sampler& s, const glm::vec2* uv, float lod,
                                         glm::vec4 (&out)[4]) {
    lanes4::Vec2x4 given = lanes4::load_vec2s(uv);
    f32x4 u = sanitize_lanes(given.x), v = sanitize_lanes(given.y);
    const LevelBlend b = s.filter == Filter::trilinear ? trilinear_levels(tex, lod) : LevelBlend{};
    if (b.f > 0.0f ? two_levels8(tex, b, u, v, s, out) : one_level8(tex, b.l0, u, v, s, out)) return 8;
    sample_quad4(tex, s, uv, lod, out);
    return 4;
}

} // namespace

int sample_quad(const Texture& tex, const Sampler& s, const glm::vec2* uv, float lod, glm::vec4 (&out)[4],
                int max_lanes) {
    RT_CHECK(!tex.levels.empty());
    if (max_lanes >= 8 && s.filter != Filter::nearest && lanes8::cpu_has_avx2())
        return sample_quad8(tex, s, uv, lod, out);
    sample_quad4(tex, s, uv, lod, out);
    return 4;
}

namespace {

// trilinear_levels() of four lods: each lane's l0, l1 and f, and whether it blends (f > 0).
struct LevelLanes {
    i32x4 l0, l1, blend;
    f32x4 f;
};

// std::clamp(lod, 0, max_level) is lod < 0 ? 0 : (max_level < lod ? max_level : lod), and floor is truncation on
// [0, max_level] (-0 truncates to 0 as it floors to -0).
[[gnu::always_inline]] inline LevelLanes trilinear_lanes(const Texture& tex, const float (&lod)[4]) {
    const f32x4 zero = {0.0f, 0.0f, 0.0f, 0.0f}, max_level = zero + float(tex.levels.size() - 1);
    f32x4 l = {lod[0], lod[1], lod[2], lod[3]};
    l = (l - l) == zero ? l : zero;  // a lod that is not finite reads level 0
    l = l < zero ? zero : l;
    l = max_level < l ? max_level : l;
    const i32x4 l0 = __builtin_convertvector(l, i32x4), top = __builtin_convertvector(max_level, i32x4);
    const f32x4 f = l - __builtin_convertvector(l0, f32x4);
    return {l0, l0 + 1 < top ? l0 + 1 : top, f > zero, f};
}

// Four uvs as lanes, sanitized.
[[gnu::always_inline]] inline lanes4::Vec2x4 sanitized_uvs(const glm::vec2 (&uv)[4]) {
    return {sanitize_lanes(f32x4{uv[0].x, uv[1].x, uv[2].x, uv[3].x}),
            sanitize_lanes(f32x4{uv[0].y, uv[1].y, uv[2].y, uv[3].y})};
}

} // namespace

// sample_four() of a trilinear filter in 4 lanes, built as sample_quad4() is.
[[gnu::target_clones("avx2", "default")]] void sample_four4(const Texture& tex, const Sampler& s,
                                                            const glm::vec2 (&uv)[4], const float (&lod)[4],
                                                            glm::vec4 (&out)[4]) {
    const lanes4::Vec2x4 c = sanitized_uvs(uv);
    const LevelLanes b = trilinear_lanes(tex, lod);
    __m128 lower[4];
    bilinear_levels(tex, b.l0, c.x, c.y, s, lower);
    if (!lanes4::no_lane(b.blend)) {
        __m128 upper[4];
        bilinear_levels(tex, b.l1, c.x, c.y, s, upper);
        for (int k = 0; k < 4; ++k)
            if (b.blend[k]) lower[k] = mix_texels(lower[k], upper[k], b.f[k]);
    }
    for (int k = 0; k < 4; ++k) _mm_storeu_ps(reinterpret_cast<float*>(&out[k]), lower[k]);
}

namespace {

// bilinear_levels() at levels[k] in lane k in AVX2: quad4's index arithmetic, points 0-1 and 2-3 blended in pairs,
// as one_level8 with each lane's level. False, nothing written, where bilinear_levels() falls back to bilinear().
[[gnu::always_inline, gnu::target("avx2")]] inline bool own_levels8(const Texture& tex, i32x4 level, f32x4 u, f32x4 v,
                                                                   const Sampler& s, glm::vec4 (&out)[4]) {
    const glm::vec4* texels[4];
    quad4::Taps t;
    if (!level_taps(tex, level, u, v, s, offset_texels, texels, t)) return false;
    TapOffsets o;
    quad4::store_offsets(t, o);
    const TapWeights w = tap_weights(lanes8::join(t.fx, t.fx), lanes8::join(t.fy, t.fy));
    for (int k = 0; k < 4; k += 2)
        _mm256_storeu_ps(reinterpret_cast<float*>(out + k), blend_pair(texels[k], texels[k + 1], o, w, k, k + 1));
    return true;
}

// sample_four4()'s lookup where some lane blends, in AVX2: lane k's l0 (lanes 0-3) and l1 (lanes 4-7) in one
// 8-lane pass of the index arithmetic, each point's two levels blended side by side (as two_levels8), then in a
// lane that blends mix_texels(lower, upper, f[k]) as one multiplication by (1 - f[k], f[k]) and the halves' sum,
// elsewhere the lower half. A lane that does not blend has its l1 taps found and read for nothing (a valid level,
// wrapped indices). False, nothing written, where bilinear_levels() at l0 or l1 would fall back.
[[gnu::always_inline, gnu::target("avx2")]] inline bool blended_levels8(const Texture& tex, const LevelLanes& b,
                                                                       f32x4 u, f32x4 v, const Sampler& s,
                                                                       glm::vec4 (&out)[4]) {
    const glm::vec4* texels[8];
    lanes8::i32x8 width, height;
    for (int k = 0; k < 8; ++k) {
        const MipLevel& m = tex.levels[std::size_t(k < 4 ? b.l0[k] : b.l1[k - 4])];
        texels[k] = m.texels.data(), width[k] = m.width, height[k] = m.height;
    }
    quad8::Taps t;
    if (tex.levels.front().texels.size() >= offset_texels ||
        !quad8::tap_lanes(lanes8::join(u, u), lanes8::join(v, v), width, height,
                          lanes8::all_lanes((width & (width - 1)) == 0), lanes8::all_lanes((height & (height - 1)) == 0),
                          s, t))
        return false;
    TapOffsets o;
    quad8::store_offsets(t, o);
    const TapWeights w = tap_weights(t.fx, t.fy);
    const lanes8::f32x8 level_weights = lanes8::join(1.0f - b.f, b.f);
    for (int k = 0; k < 4; ++k) {
        __m256 c = blend_pair(texels[k], texels[k + 4], o, w, k, k + 4);
        __m128 lower = _mm256_castps256_ps128(c);
        if (b.blend[k]) {
            c = _mm256_mul_ps(c, halves(level_weights, k, k + 4));
            lower = _mm_add_ps(_mm256_castps256_ps128(c), _mm256_extractf128_ps(c, 1));
        }
        _mm_storeu_ps(reinterpret_cast<float*>(out + k), lower);
    }
    return true;
}

// sample_four() of a trilinear filter in AVX2: in 8 lanes, or where a level's lookup would fall back to
// bilinear(), all of it by sample_four4(). Returns the lane count, as sample_four().
[[gnu::target("avx2")]] int sample_four8(const Texture& tex, const Sampler& s, const glm::vec2 (&uv)[4],
                                         const float (&lod)[4], glm::vec4 (&out)[4]) {
    const lanes4::Vec2x4 c = sanitized_uvs(uv);
    const LevelLanes b = trilinear_lanes(tex, lod);
    if (lanes4::no_lane(b.blend) ? own_levels8(tex, b.l0, c.x, c.y, s, out) : blended_levels8(tex, b, c.x, c.y, s, out))
        return 8;
    sample_four4(tex, s, uv, lod, out);
    return 4;
}

} // namespace

int sample_four(const Texture& tex, const Sampler& s, const glm::vec2 (&uv)[4], const float (&lod)[4],
                glm::vec4 (&out)[4], int max_lanes) {
    if (s.filter != Filter::trilinear) return sample_quad(tex, s, uv, 0.0f, out, max_lanes);  // level 0 alone
    RT_CHECK(!tex.levels.empty());
    if (max_lanes >= 8 && lanes8::cpu_has_avx2()) return sample_four8(tex, s, uv, lod, out);
    sample_four4(tex, s, uv, lod, out);
    return 4;
}

namespace {

// The squared lengths of both derivatives scaled to level-0 texels, x * x + y * y (glm::length's sum).
[[gnu::always_inline]] inline f32x4 squared_footprints(const Texture& tex, glm::vec2 duv_dx, glm::vec2 duv_dy) {
    const MipLevel& m = tex.levels.front();
    float w = float(m.width), h = float(m.height);
    f32x4 d = f32x4{duv_dx.x, duv_dx.y, duv_dy.x, duv_dy.y} * f32x4{w, h, w, h};
    f32x4 d2 = d * d;
    return f32x4{d2[0] + d2[1], d2[2] + d2[3], 0.0f, 0.0f};
}

} // namespace

float texture_lod(const Texture& tex, glm::vec2 duv_dx, glm::vec2 duv_dy) {
    // rho = max(|duv/dx|, |duv/dy|): glm::length of both, the two square roots in one SSE instruction.
    f32x4 len = f32x4(_mm_sqrt_ps(__m128(squared_footprints(tex, duv_dx, duv_dy))));
    float rho = std::max(len[0], len[1]);
    if (!(rho > 0.0f)) return 0.0f;  // zero or NaN footprint: the finest level
    if (!std::isfinite(rho)) return std::numeric_limits<float>::max();  // unbounded: the coarsest level
    return std::log2(rho);
}

float quad_lod(const Texture& tex, const Sampler& s, glm::vec2 duv_dx, glm::vec2 duv_dy) {
    if (s.filter == Filter::nearest || s.filter == Filter::bilinear || tex.levels.size() < 2) return 0.0f;
    // texture_lod()'s rho is sqrt(max(l2[0], l2[1])): the square root is monotonic and passes a NaN through, so
    // std::max picks the same lane before it as after. A squared footprint of at most 1 texel (or NaN) is a lod of
    // at most 0 (or 0), level 0 alone: neither square root nor log2 is needed.
    f32x4 l2 = squared_footprints(tex, duv_dx, duv_dy);
    float rho2 = std::max(l2[0], l2[1]);
    if (!(rho2 > 1.0f)) return 0.0f;
    float rho = std::sqrt(rho2);
    if (!std::isfinite(rho)) return std::numeric_limits<float>::max();
    return std::log2(rho);
}

} // namespace rt
