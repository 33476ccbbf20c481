#include "core/shade_quad.h"

#include "core/lanes4.h"
#include "core/lanes8.h"
#include "core/texture_quad.h"

#include <glm/trigonometric.hpp>
#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

namespace rt {

namespace {

// Four lanes (core/lanes4.h); lane k is point k of the quad.
using namespace lanes4;

[[gnu::always_inline]] inline f32x4 splat(float v) { return f32x4{v, v, v, v}; }

[[gnu::always_inline]] inline Vec3x4 splat(glm::vec3 v) { return {splat(v.x), splat(v.y), splat(v.z)}; }

// glm::dot of vec3 per lane: (x + y) + z.
[[gnu::always_inline]] inline f32x4 dot(const Vec3x4& a, const Vec3x4& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// std::sqrt of each lane in one SSE instruction (correctly rounded, as std::sqrt), without the scalar call's
// errno check per lane.
[[gnu::always_inline]] inline f32x4 sqrt_lanes(f32x4 v) { return f32x4(_mm_sqrt_ps(__m128(v))); }


// diffuse * texel k's rgb in lane k: the texels turned into one vector per channel by shuffles (a 4x4 transpose
// without its fourth row), then one multiplication per channel, where lane-by-lane products cost an extract and
// an insert each.
[[gnu::always_inline]] inline Vec3x4 times_texels(glm::vec3 diffuse, const glm::vec4 (&t)[4]) {
    static_assert(sizeof(glm::vec4) == sizeof(f32x4));
    f32x4 p[4];
    __builtin_memcpy(p, t, sizeof p);
    f32x4 xy01 = __builtin_shufflevector(p[0], p[1], 0, 4, 1, 5);
    f32x4 xy23 = __builtin_shufflevector(p[2], p[3], 0, 4, 1, 5);
    f32x4 zw01 = __builtin_shufflevector(p[0], p[1], 2, 6, 3, 7);
    f32x4 zw23 = __builtin_shufflevector(p[2], p[3], 2, 6, 3, 7);
    return {diffuse.x * __builtin_shufflevector(xy01, xy23, 0, 1, 4, 5),
            diffuse.y * __builtin_shufflevector(xy01, xy23, 2, 3, 6, 7),
            diffuse.z * __builtin_shufflevector(zw01, zw23, 0, 1, 4, 5)};
}

// diffuse_albedo (shading.h) of the four points: material diffuse times the texture at the quad's one lod.
[[gnu::always_inline]] inline Vec3x4 albedo(const Scene& scene, const Material& m, const SurfaceQuad& q) {
    if (m.diffuse_texture < 0) return splat(m.diffuse);
    const Texture& tex = scene.textures[std::size_t(m.diffuse_texture)];
    glm::vec4 t[4];
    sample_quad(tex, m.sampler, q.uv, quad_lod(tex, m.sampler, q.duv_dx, q.duv_dy), t);
    return times_texels(m.diffuse, t);
}

// color += shading.cpp projector_light (15.4) per lane: each projector a point light whose radiant colour is
// intensity times the texel it throws on the point, point k's texels at projected[k * count + j], j < count =
// projected.size() / 4; the lanes where a texel is black or the point faces away add nothing.
[[gnu::always_inline]] inline void add_projector_light(const Scene& scene, std::span<const glm::vec3> projected,
                                                       const Vec3x4& p, const Vec3x4& n, const Vec3x4& kd,
                                                       Vec3x4& color) {
    const std::size_t count = projected.size() / 4;
    Vec3x4 sum = splat(glm::vec3(0.0f));
    for (std::size_t j = 0; j < count && j < scene.projectors.size(); ++j) {
        const glm::vec3 t[4] = {projected[j], projected[count + j], projected[2 * count + j], projected[3 * count + j]};
        const Vec3x4 texel{f32x4{t[0].x, t[1].x, t[2].x, t[3].x}, f32x4{t[0].y, t[1].y, t[2].y, t[3].y},
                           f32x4{t[0].z, t[1].z, t[2].z, t[3].z}};
        i32x4 some = ~((texel.x == 0.0f) & (texel.y == 0.0f) & (texel.z == 0.0f));  // != glm::vec3(0)
        if (no_lane(some)) continue;
        const Projector& projector = scene.projectors[j];
        Vec3x4 d{projector.position.x - p.x, projector.position.y - p.y, projector.position.z - p.z};
        f32x4 dist2 = dot(d, d);
        dist2 = dist2 < 1e-12f ? splat(1e-12f) : dist2;  // std::max(dist2, 1e-12f)
        f32x4 n_dot_l = dot(n, d) / sqrt_lanes(dist2);
        i32x4 lit = some & (n_dot_l > 0.0f);
        f32x4 s = projector.intensity * n_dot_l / dist2;
        sum.x = lit ? sum.x + s * texel.x : sum.x;
        sum.y = lit ? sum.y + s * texel.y : sum.y;
        sum.z = lit ? sum.z + s * texel.z : sum.z;
    }
    color = {color.x + kd.x * sum.x, color.y + kd.y * sum.y, color.z + kd.z * sum.z};
}

// The lighting in 4 lanes (one quad) and in 8 (two quads of one material, for AVX2).
namespace light4 {
using F = f32x4;
using I = i32x4;
using V = Vec3x4;
constexpr int width = 4;
#define RT_LIGHT_LANES [[gnu::always_inline]] inline
#include "core/light_lanes.inc"
#undef RT_LIGHT_LANES
} // namespace light4

namespace light8 {
using F = lanes8::f32x8;
using I = lanes8::i32x8;
using V = lanes8::Vec3x8;
constexpr int width = 8;
#define RT_LIGHT_LANES [[gnu::always_inline, gnu::target("avx2")]] inline
using lanes8::dot;
using lanes8::no_lane;
using lanes8::sqrt_lanes;
RT_LIGHT_LANES F splat(float v) { return lanes8::splat8(v); }
RT_LIGHT_LANES V splat(glm::vec3 v) { return {splat(v.x), splat(v.y), splat(v.z)}; }
#include "core/light_lanes.inc"
#undef RT_LIGHT_LANES
} // namespace light8

// shade()'s ambient, lights and (where `projected` is not empty) projector light at four points of material m
// with diffuse colours kd.
[[gnu::always_inline]] inline void light_lanes(const Scene& scene, const Material& m, const Vec3x4& kd,
                                               const Vec3x4& p, const Vec3x4& n, const Vec3x4& eye,
                                               std::span<const float> light_visibility, glm::vec3 (&out)[4],
                                               std::span<const glm::vec3> projected = {}) {
    Vec3x4 color = light4::ambient_and_lights(scene, m, kd, p, n, eye, light_visibility);
    if (!projected.empty()) add_projector_light(scene, projected, p, n, kd, color);
    store_vec3s(out, color);
}

// diffuse_albedo (shading.h) of four points of material m, each at its own lod.
[[gnu::always_inline]] inline Vec3x4 albedo(const Scene& scene, const Material& m, const SurfacePoint* const (&q)[4]) {
    if (m.diffuse_texture < 0) return splat(m.diffuse);
    Vec3x4 kd;
    if (q[0]->footprint_mean || q[1]->footprint_mean || q[2]->footprint_mean || q[3]->footprint_mean) {
        for (int k = 0; k < 4; ++k) {
            glm::vec3 c = diffuse_albedo(scene, *q[k]);
            kd.x[k] = c.x, kd.y[k] = c.y, kd.z[k] = c.z;
        }
        return kd;
    }
    const Texture& tex = scene.textures[std::size_t(m.diffuse_texture)];
    glm::vec2 uv[4];
    float lod[4];
    for (int k = 0; k < 4; ++k) uv[k] = q[k]->uv, lod[k] = diffuse_lod(tex, *q[k]);
    glm::vec4 t[4];
    sample_four(tex, m.sampler, uv, lod, t);
    return times_texels(m.diffuse, t);
}

// shade_quad_pair() in 8 lanes, a's points in lanes 0-3 and b's in 4-7: each quad's texture lookup at its own lod,
// then the lighting of both at once.
[[gnu::target("avx2")]] void shade_quad_pair8(const Scene& scene, const SurfaceQuad& a, const SurfaceQuad& b,
                                              glm::vec3 eye, std::span<const float> light_visibility,
                                              glm::vec3 (&out_a)[4], glm::vec3 (&out_b)[4]) {
    const Material& m = scene.materials[std::size_t(a.material)];
    const Vec3x4 kd_a = albedo(scene, m, a), kd_b = albedo(scene, m, b);  // first, as in shade_quad
    const lanes8::Vec3x8 colour = light8::ambient_and_lights(
        scene, m, lanes8::join(kd_a, kd_b), lanes8::load_vec3s(a.position, b.position),
        lanes8::load_vec3s(a.normal, b.normal), light8::splat(eye), light_visibility);
    store_vec3s(out_a, lanes8::low(colour));
    store_vec3s(out_b, lanes8::high(colour));
}

} // namespace

// Built for AVX2 and for baseline x86-64, picked at load time by the CPU (AVX2 without FMA: no operation is
// contracted, both builds give the same bits), as the texture lookups are.
[[gnu::target_clones("avx2", "default")]] void shade_quad(const Scene& scene, const SurfaceQuad& q, glm::vec3 eye,
                                                          std::span<const float> light_visibility,
                                                          glm::vec3 (&out)[4]) {
    const Material& m = scene.materials[std::size_t(q.material)];
    const Vec3x4 kd = albedo(scene, m, q);  // first: the points are loaded after the texture lookup's call, not
                                            // held in registers the call may overwrite (spilled and reloaded)
    light_lanes(scene, m, kd, load_vec3s(q.position), load_vec3s(q.normal), splat(eye), light_visibility, out);
}

void shade_quad_pair(const Scene& scene, const SurfaceQuad& a, const SurfaceQuad& b, glm::vec3 eye,
                     std::span<const float> light_visibility, glm::vec3 (&out_a)[4], glm::vec3 (&out_b)[4],
                     int max_lanes) {
    if (max_lanes >= 8 && lanes8::cpu_has_avx2())
        return shade_quad_pair8(scene, a, b, eye, light_visibility, out_a, out_b);
    const std::size_t half = light_visibility.size() / 2;  // a's points' factors, then b's
    shade_quad(scene, a, eye, light_visibility.first(half), out_a);
    shade_quad(scene, b, eye, light_visibility.subspan(half), out_b);
}

void shade_points(const Scene& scene, const SurfacePoint* const (&points)[4], glm::vec3 eye,
                  std::span<const float> light_visibility, glm::vec3 (&out)[4]) {
    const glm::vec3 eyes[4] = {eye, eye, eye, eye};
    shade_points(scene, points, eyes, light_visibility, out);
}

// Built as shade_quad is.
[[gnu::target_clones("avx2", "default")]] void shade_points(const Scene& scene, const SurfacePoint* const (&points)[4],
                                                            const glm::vec3 (&eyes)[4],
                                                            std::span<const float> light_visibility,
                                                            glm::vec3 (&out)[4], std::span<const glm::vec3> projected) {
    const Material& m = scene.materials[std::size_t(points[0]->material)];
    glm::vec3 position[4], normal[4];
    for (int k = 0; k < 4; ++k) position[k] = points[k]->position, normal[k] = points[k]->normal;
    light_lanes(scene, m, albedo(scene, m, points), load_vec3s(position), load_vec3s(normal), load_vec3s(eyes),
                light_visibility, out, projected);
}

} // namespace rt
