#include "raster/shadow_map.h"

#include "core/height_field.h"
#include "core/lanes4.h"
#include "core/lanes8.h"
#include "core/shapes.h"
#include "raster/pipeline.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>
#include <immintrin.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace rt::raster {

namespace {

constexpr float max_tan_theta = 20.0f;  // slope-scaled bias stops growing past ~87 degrees

// What the light's views are fitted to: the scene's bounds, or the cube [-1, 1]^3 for a scene without positions.
Bounds fitted_bounds(const Scene& scene) {
    Bounds b = scene_bounds(scene);
    if (b.empty()) b.lo = glm::vec3(-1.0f), b.hi = glm::vec3(1.0f);
    return b;
}

// Any unit vector not parallel to `dir`, for lookAt.
glm::vec3 up_for(glm::vec3 dir) {
    return std::abs(dir.y) < 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
}

// Distance from p to the box (0 inside) and to its farthest corner.
glm::vec2 distance_range(const Bounds& b, glm::vec3 p) {
    glm::vec3 outside = glm::max(glm::max(b.lo - p, p - b.hi), glm::vec3(0.0f));
    glm::vec3 far_corner = glm::max(glm::abs(b.lo - p), glm::abs(b.hi - p));
    return {glm::length(outside), glm::length(far_corner)};
}

// near, far of a perspective light view covering the scene's bounds (near from the params when set).
glm::vec2 perspective_range(const Bounds& b, const Light& light) {
    glm::vec2 d = distance_range(b, light.position);
    float far = std::max(d.y * 1.01f, 1e-3f);
    float near = light.shadow.near > 0.0f ? light.shadow.near : std::max(0.99f * d.x, far * 1e-4f);
    return {std::min(near, 0.5f * far), far};
}

ShadowView perspective_view(glm::vec3 eye, glm::vec3 dir, glm::vec3 up, float fov_deg, glm::vec2 range, int size) {
    ShadowView v;
    v.view = glm::lookAt(eye, eye + dir, up);
    v.view_projection = glm::perspective(glm::radians(fov_deg), 1.0f, range.x, range.y) * v.view;
    v.near = range.x, v.far = range.y;
    v.texel_slope = 2.0f * std::tan(glm::radians(0.5f * fov_deg)) / float(size);
    v.size = size;
    return v;
}

std::vector<ShadowView> spot_views(const Bounds& b, const Light& light) {
    float fov = std::min(2.0f * light.outer_cone_deg, 170.0f);
    return {perspective_view(light.position, light.direction, up_for(light.direction), fov,
                             perspective_range(b, light), light.shadow.map_size)};
}

// GL's cube-map faces: +x, -x, +y, -y, +z, -z with their conventional up vectors.
std::vector<ShadowView> point_views(const Bounds& b, const Light& light) {
    static const glm::vec3 dirs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const glm::vec3 ups[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    std::vector<ShadowView> views;
    for (int f = 0; f < 6; ++f)
        views.push_back(perspective_view(light.position, dirs[f], ups[f], 90.0f, perspective_range(b, light),
                                         light.shadow.map_size));
    return views;
}

// Orthographic along the light's direction, covering the bounding sphere (centre c, radius r).
std::vector<ShadowView> directional_views(const Bounds& b, const Light& light) {
    glm::vec3 c = 0.5f * (b.lo + b.hi);
    float r = std::max(0.5f * glm::length(b.hi - b.lo), 1e-3f) * 1.01f;
    ShadowView v;
    glm::vec3 eye = c - 2.0f * r * light.direction;
    v.view = glm::lookAt(eye, c, up_for(light.direction));
    v.view_projection = glm::ortho(-r, r, -r, r, r, 3.0f * r) * v.view;
    v.orthographic = true;
    v.near = r, v.far = 3.0f * r;
    v.size = light.shadow.map_size;
    v.texel_slope = 2.0f * r / float(v.size);
    return {v};
}

// Linear depth of a stored z_ndc (GL: [-1, 1] from near to far).
float linear_depth(const ShadowView& v, float z_ndc) {
    if (!std::isfinite(z_ndc)) return std::numeric_limits<float>::infinity();
    double n = v.near, f = v.far, z = z_ndc;
    if (v.orthographic) return float(n + 0.5 * (z + 1.0) * (f - n));
    return float(2.0 * n * f / ((f + n) - z * (f - n)));
}

// Four depths at once (core/lanes4.h), each lane doing linear_depth's double operations in the same order (the
// same bits).
using namespace lanes4;

// linear_depth of depth[0 .. count), in place. Built for AVX2 (no FMA) and for baseline x86-64, picked at load
// time by the CPU.
[[gnu::target_clones("avx2", "default")]] void linear_depths(const ShadowView& v, float* depth, std::size_t count) {
    const double n = v.near, f = v.far;
    const f32x4 infinity = {std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity()};
    std::size_t i = 0;
    for (; i + 4 <= count; i += 4) {
        f32x4 z_ndc;
        __builtin_memcpy(&z_ndc, depth + i, sizeof z_ndc);
        f64x4 z = __builtin_convertvector(z_ndc, f64x4);
        f64x4 linear = v.orthographic ? n + 0.5 * (z + 1.0) * (f - n) : 2.0 * n * f / ((f + n) - z * (f - n));
        i32x4 finite = (z_ndc - z_ndc) == 0.0f;  // false for infinities and NaN
        f32x4 out = finite ? __builtin_convertvector(linear, f32x4) : infinity;
        __builtin_memcpy(depth + i, &out, sizeof out);
    }
    for (; i < count; ++i) depth[i] = linear_depth(v, depth[i]);
}

void render_face(const Scene& scene, const Light& light, ShadowView& face, int tile_size) {
    View view{face.view_projection, face.size, face.size, light.position};
    VisibilityPass pass = render_visibility(scene, view, tile_size, false);
    face.depth = std::move(pass.visibility.depth);  // z_ndc, made linear in place, rows in parallel
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, face.depth.size(), std::size_t(face.size) * 16),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          linear_depths(face, face.depth.data() + r.begin(), r.size());
                      });
}

// The face of a point light's cube that sees direction d (its major axis), as GL selects cube faces.
int cube_face(glm::vec3 d) {
    glm::vec3 a = glm::abs(d);
    if (a.x >= a.y && a.x >= a.z) return d.x >= 0.0f ? 0 : 1;
    if (a.y >= a.z) return d.y >= 0.0f ? 2 : 3;
    return d.z >= 0.0f ? 4 : 5;
}

// Where the point is in a face's image: texel coordinates (u, v) (texel centres at +0.5) and its depth.
struct Projected {
    bool inside = false;
    float u = 0.0f, v = 0.0f;
    float depth = 0.0f;
};

// 15.4's projection P_s M_s x, divided by w per fragment; outside the frustum's sides (or behind) = not inside.
Projected project(const ShadowView& face, glm::vec3 p) {
    glm::vec4 clip = face.view_projection * glm::vec4(p, 1.0f);
    if (!(clip.w > 0.0f)) return {};
    float x = clip.x / clip.w, y = clip.y / clip.w;
    if (!(std::abs(x) <= 1.0f && std::abs(y) <= 1.0f)) return {};
    return {true, 0.5f * (x + 1.0f) * float(face.size), 0.5f * (1.0f - y) * float(face.size), light_depth(face, p)};
}

// 1 when texel (i, j) (clamped to the image: cube seams and edges) does not occlude depth - tolerance.
[[gnu::always_inline]] inline float compare(const ShadowView& face, int i, int j, float depth) {
    i = std::clamp(i, 0, face.size - 1);
    j = std::clamp(j, 0, face.size - 1);
    return face.depth[std::size_t(j) * std::size_t(face.size) + std::size_t(i)] >= depth ? 1.0f : 0.0f;
}

// The comparisons of a square window of texels [i0, i0 + n) x [j0, j0 + n), each made once for all the taps of
// one lookup that read it; texels outside the window are compared directly.
struct CompareWindow {
    static constexpr int max_side = 8;
    const ShadowView* face = nullptr;
    float depth = 0.0f;
    int i0 = 0, j0 = 0, n = 0;
    float result[max_side][max_side];
    int lit_count = 0;  // results that are 1

    [[gnu::always_inline]] CompareWindow(const ShadowView& f, int i_first, int j_first, int side, float d)
        : face(&f), depth(d), i0(i_first), j0(j_first), n(std::min(side, max_side)) {
        if (i0 < 0 || j0 < 0 || i0 + n > f.size || j0 + n > f.size) {  // at the map's edge: clamped
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) lit_count += int(result[j][i] = compare(f, i0 + i, j0 + j, d));
            return;
        }
        for (int j = 0; j < n; ++j) {  // inside: compare()'s clamps do nothing, read the rows directly
            const float* row = f.depth.data() + std::size_t(j0 + j) * std::size_t(f.size) + std::size_t(i0);
            for (int i = 0; i < n; ++i) {
                bool lit = row[i] >= d;
                result[j][i] = lit ? 1.0f : 0.0f;
                lit_count += lit ? 1 : 0;
            }
        }
    }
    [[gnu::always_inline]] float at(int i, int j) const {
        int di = i - i0, dj = j - j0;
        if (di >= 0 && di < n && dj >= 0 && dj < n) return result[dj][di];
        return compare(*face, i, j, depth);
    }
    // Whether texels [i_lo, i_hi] x [j_lo, j_hi] lie in the window and all compare alike (then *value is theirs).
    [[gnu::always_inline]] bool uniform(int i_lo, int i_hi, int j_lo, int j_hi, float* value) const {
        if (i_lo < i0 || j_lo < j0 || i_hi >= i0 + n || j_hi >= j0 + n) return false;
        if (i_lo == i0 && j_lo == j0 && i_hi == i0 + n - 1 && j_hi == j0 + n - 1) {  // the whole window
            if (lit_count != 0 && lit_count != n * n) return false;
            *value = lit_count == 0 ? 0.0f : 1.0f;
            return true;
        }
        float first = result[j_lo - j0][i_lo - i0];
        for (int j = j_lo - j0; j <= j_hi - j0; ++j)
            for (int i = i_lo - i0; i <= i_hi - i0; ++i)
                if (result[j][i] != first) return false;
        *value = first;
        return true;
    }
};

// The texels the taps -r..r read along one axis at texel coordinate u: [lo, hi]. Each tap's floor is taken of
// the same float expression as the tap itself computes, and float addition is monotonic, so the outer taps
// bound the others.
[[gnu::always_inline]] inline std::pair<int, int> tap_span(ShadowFilter filter, int r, float u) {
    if (filter == ShadowFilter::bilinear)
        return {int(std::floor((u + float(-r)) - 0.5f)), int(std::floor((u + float(r)) - 0.5f)) + 1};
    int i = int(std::floor(u));
    return {i - r, i + r};
}

// GPU-style 2x2 comparison: the four texels around (u, v), their results weighted bilinearly.
[[gnu::always_inline]] inline float bilinear_compare(const CompareWindow& w, float u, float v) {
    float fu = u - 0.5f, fv = v - 0.5f;
    int i = int(std::floor(fu)), j = int(std::floor(fv));
    float a = fu - float(i), b = fv - float(j);
    float top = (1.0f - a) * w.at(i, j) + a * w.at(i + 1, j);
    float bottom = (1.0f - a) * w.at(i, j + 1) + a * w.at(i + 1, j + 1);
    return (1.0f - b) * top + b * bottom;
}

// The window of texels the taps at -r..r around (u, v) read (nearest: r..r from floor(u); bilinear: one more).
[[gnu::always_inline]] inline CompareWindow tap_window(const ShadowView& face, ShadowFilter filter, int r, Projected q,
                                                       float depth) {
    float shift = filter == ShadowFilter::bilinear ? 0.5f : 0.0f;
    int i = int(std::floor(q.u - shift)) - r, j = int(std::floor(q.v - shift)) - r;
    return CompareWindow(face, i, j, 2 * r + 1 + (filter == ShadowFilter::bilinear ? 1 : 0), depth);
}

// The filtered comparison over the (2r + 1)^2 taps; `depth` already has the tolerance subtracted. Inline, with
// the window's functions.
[[gnu::always_inline]] inline float filtered_compare(const ShadowView& face, const ShadowMapParams& params, Projected q,
                                                     float depth) {
    int r = params.filter == ShadowFilter::none ? 0 : params.pcf_radius;
    CompareWindow w = tap_window(face, params.filter, r, q, depth);
    // Every tap reading texels that all compare alike gives that result exactly: a bilinear tap's weights sum
    // to exactly 1 in float ((1 - a) + a == 1 for every float a in [0, 1), checked exhaustively), and a sum
    // of n ones divided by n is 1. So the taps are skipped, as a GPU skips a lit or shadowed quad's PCF.
    auto [i_lo, i_hi] = tap_span(params.filter, r, q.u);
    auto [j_lo, j_hi] = tap_span(params.filter, r, q.v);
    float all = 0.0f;
    if (w.uniform(i_lo, i_hi, j_lo, j_hi, &all)) return all;
    float sum = 0.0f;
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            if (params.filter == ShadowFilter::bilinear)
                sum += bilinear_compare(w, q.u + float(dx), q.v + float(dy));
            else
                sum += w.at(int(std::floor(q.u)) + dx, int(std::floor(q.v)) + dy);
        }
    return sum / float((2 * r + 1) * (2 * r + 1));
}

// How far (in texels, plus the half texel of the nearest lookup) the texels compared lie from the point: the
// slope-scaled tolerance must cover a plane's depth change over that distance.
float tap_reach(const ShadowMapParams& params) {
    if (params.filter == ShadowFilter::none) return 1.0f;
    return float(1 + params.pcf_radius) + (params.filter == ShadowFilter::bilinear ? 0.5f : 0.0f);
}

// Unit direction from the point towards the light.
glm::vec3 towards_light(const Light& light, glm::vec3 p) {
    if (light.type == LightType::directional) return -light.direction;
    glm::vec3 d = light.position - p;
    float len = glm::length(d);
    return len > 0.0f ? d / len : glm::vec3(0.0f, 1.0f, 0.0f);
}

const ShadowView& face_for(const ShadowMap& map, const Light& light, glm::vec3 p) {
    if (light.type != LightType::point) return map.faces[0];
    return map.faces[std::size_t(cube_face(p - light.position))];
}

} // namespace

std::vector<ShadowView> shadow_views(const Scene& scene, const Light& light) {
    Bounds b = fitted_bounds(scene);
    switch (light.type) {
    case LightType::spot: return spot_views(b, light);
    case LightType::point: return point_views(b, light);
    case LightType::directional: break;
    }
    return directional_views(b, light);
}

ShadowMaps render_shadow_maps(const Scene& full_scene, int tile_size) {
    Scene filtered;
    bool all = all_meshes_cast_shadows(full_scene);
    if (!all) filtered = shadow_casters(full_scene);
    const Scene& scene = all ? full_scene : filtered;  // lights stay full_scene's
    ShadowMaps maps;
    maps.of_light.assign(full_scene.lights.size(), -1);
    for (std::size_t i = 0; i < full_scene.lights.size(); ++i) {
        const Light& light = full_scene.lights[i];
        if (!light.cast_shadows) continue;
        ShadowMap map{int(i), shadow_views(scene, light)};
        for (ShadowView& face : map.faces) render_face(scene, light, face, tile_size);
        maps.passes += map.faces.size();
        maps.of_light[i] = int(maps.maps.size());
        maps.maps.push_back(std::move(map));
    }
    return maps;
}

float light_depth(const ShadowView& view, glm::vec3 position) {
    return -(view.view * glm::vec4(position, 1.0f)).z;
}

float shadow_map_visibility(const ShadowMap& map, const Light& light, glm::vec3 position, glm::vec3 normal) {
    const ShadowMapParams& params = light.shadow;
    glm::vec3 l = towards_light(light, position);
    glm::vec3 n = glm::dot(normal, l) < 0.0f ? -normal : normal;  // the side the light is on
    const ShadowView& first = face_for(map, light, position);
    float texel = first.texel_width(std::max(light_depth(first, position), 0.0f));
    glm::vec3 q = position + params.normal_offset * texel * n;  // normal offset, in texels
    const ShadowView& face = face_for(map, light, q);
    Projected proj = project(face, q);
    if (!proj.inside || proj.depth < face.near) return 1.0f;
    float cos_theta = std::clamp(glm::dot(n, l), 1e-4f, 1.0f);
    float tan_theta = std::min(std::sqrt(1.0f - cos_theta * cos_theta) / cos_theta, max_tan_theta);
    float tolerance = params.bias + params.slope_bias * texel * tan_theta * tap_reach(params);
    return filtered_compare(face, params, proj, proj.depth - tolerance);
}

void shadow_map_visibilities(const ShadowMaps& maps, const Scene& scene, glm::vec3 position, glm::vec3 normal,
                             std::span<float> visibility) {
    for (const ShadowMap& map : maps.maps)
        visibility[std::size_t(map.light)] =
            shadow_map_visibility(map, scene.lights[std::size_t(map.light)], position, normal);
}

namespace {

// shadow_map_visibility for whole quads at once, lights with one face (spot, directional): the arithmetic up to the
// comparisons in lane vectors (shadow_lanes.inc: one quad in 4 lanes, or two in 8 where the CPU has AVX2), then
// each lane's filtered comparison, a quad at a time in 4 lanes (below). Every lane does the scalar code's float
// operations in the same order, so the bits are the same.
[[gnu::always_inline]] inline f32x4 splat(float v) { return f32x4{v, v, v, v}; }

// std::sqrt of each lane in one SSE instruction (correctly rounded, as std::sqrt), without the scalar call's
// errno check per lane.
[[gnu::always_inline]] inline f32x4 sqrt_lanes(f32x4 v) { return f32x4(_mm_sqrt_ps(__m128(v))); }

[[gnu::always_inline]] inline f32x4 dot(const Vec3x4& a, const Vec3x4& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// int(std::floor(x)) per lane, for |x| < 2^31: truncate, then one less where that rounded up.
[[gnu::always_inline]] inline i32x4 floor_lanes(f32x4 x) {
    i32x4 t = __builtin_convertvector(x, i32x4);
    return t + (x < __builtin_convertvector(t, f32x4));  // a true comparison is -1
}

[[gnu::always_inline]] inline i32x4 splat_int(std::int32_t v) { return i32x4{v, v, v, v}; }

// Points p[0..3] as lanes, element by element: callgrind counts fewer instructions here than for lanes4's
// load_vec3s (the compiler folds the loads into its inserts).
[[gnu::always_inline]] inline Vec3x4 gather_points(const glm::vec3* p) {
    return {f32x4{p[0].x, p[1].x, p[2].x, p[3].x}, f32x4{p[0].y, p[1].y, p[2].y, p[3].y},
            f32x4{p[0].z, p[1].z, p[2].z, p[3].z}};
}

// filtered_compare for the four lookups of a quad, each lane's result with filtered_compare's bits: each lane's
// window compared a row of four texels at a time, and the taps of the lanes whose window is not uniform weighted
// four lanes at once (each lane doing bilinear_compare's float operations in the same order).

// compare() per lane: 1 where texel (i, j), clamped to the image, does not occlude the lane's depth.
[[gnu::always_inline]] inline f32x4 compare_lanes(const ShadowView& face, i32x4 i, i32x4 j, f32x4 depth) {
    i32x4 last = splat_int(face.size - 1), zero = splat_int(0);
    i = i < zero ? zero : (i > last ? last : i);
    j = j < zero ? zero : (j > last ? last : j);
    i32x4 index = j * face.size + i;  // below 2^31: map_size <= 8192
    f32x4 texel;
    for (int k = 0; k < 4; ++k) texel[k] = face.depth[std::size_t(index[k])];
    return texel >= depth ? splat(1.0f) : splat(0.0f);
}

// The lanes' taps at -r..r as filtered_compare takes them when its window is not uniform.
[[gnu::always_inline]] inline f32x4 tap_sum_lanes(const ShadowView& face, ShadowFilter filter, int r, f32x4 u,
                                                  f32x4 v, f32x4 depth) {
    f32x4 sum = splat(0.0f);
    i32x4 i = floor_lanes(u), j = floor_lanes(v);
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            if (filter != ShadowFilter::bilinear) {
                sum += compare_lanes(face, i + dx, j + dy, depth);
                continue;
            }
            f32x4 fu = (u + float(dx)) - 0.5f, fv = (v + float(dy)) - 0.5f;  // bilinear_compare's
            i32x4 ti = floor_lanes(fu), tj = floor_lanes(fv);
            f32x4 a = fu - __builtin_convertvector(ti, f32x4), b = fv - __builtin_convertvector(tj, f32x4);
            f32x4 top = (1.0f - a) * compare_lanes(face, ti, tj, depth) + a * compare_lanes(face, ti + 1, tj, depth);
            f32x4 bottom =
                (1.0f - a) * compare_lanes(face, ti, tj + 1, depth) + a * compare_lanes(face, ti + 1, tj + 1, depth);
            sum += (1.0f - b) * top + b * bottom;
        }
    return sum / float((2 * r + 1) * (2 * r + 1));
}

// A quad's four lookups as shadow_lanes.inc finds them: lookup_lanes' (u, v zero where `lit`) and window_lanes'
// (CompareWindow's [i0, i0 + n) x [j0, j0 + n), `direct` where that is the lane's whole tap span inside the image
// by a row of whole four-texel groups; unset for one tap).
struct QuadLookups {
    i32x4 lit;
    f32x4 u, v, depth;
    i32x4 i0, j0, direct;
    int n = 0, groups = 0;  // window side; four-texel groups per window row
};

// uniform_window of a 4x4 window (bilinear taps at radius 1, the default): its four rows of four texels.
[[gnu::always_inline]] inline float uniform_window4(const float* first, std::size_t row, float depth) {
    f32x4 d = splat(depth), r[4];
    for (std::size_t j = 0; j < 4; ++j) __builtin_memcpy(&r[j], first + j * row, sizeof r[j]);
    i32x4 lit0 = r[0] >= d, lit1 = r[1] >= d, lit2 = r[2] >= d, lit3 = r[3] >= d;
    if (all_lanes((lit0 & lit1) & (lit2 & lit3))) return 1.0f;
    return no_lane((lit0 | lit1) | (lit2 | lit3)) ? 0.0f : -1.0f;
}

// Lane k's window compared with its depth, row by row: 1 or 0 when every texel compares alike, else -1.
[[gnu::always_inline]] inline float uniform_window(const ShadowView& face, const QuadLookups& w, int k, float depth) {
    const float* first = face.depth.data() + std::size_t(w.j0[k]) * std::size_t(face.size) + std::size_t(w.i0[k]);
    if (w.n == 4) return uniform_window4(first, std::size_t(face.size), depth);
    f32x4 d = splat(depth);
    i32x4 all = splat_int(-1), any = splat_int(0);
    for (int g = 0; g < w.groups; ++g) {
        int columns = w.n - 4 * g;  // of this group in the window
        i32x4 in_window = i32x4{0, 1, 2, 3} < columns;
        for (int j = 0; j < w.n; ++j) {
            f32x4 texels;
            __builtin_memcpy(&texels, first + std::size_t(j) * std::size_t(face.size) + std::size_t(4 * g),
                             sizeof texels);
            i32x4 lit = texels >= d;
            all &= lit | ~in_window;
            any |= lit & in_window;
        }
    }
    if (all_lanes(all)) return 1.0f;
    return no_lane(any) ? 0.0f : -1.0f;
}

// filtered_compare of the quad's lane k into result[k], 1 where the lane is `lit`, for taps at radius r. (Scalar
// stores: lanes written one by one and read back as a vector would wait for the stores.)
[[gnu::always_inline]] inline void compare_quad(const ShadowView& face, const ShadowMapParams& params, int r,
                                                const QuadLookups& q, float* result) {
    if (r == 0) {  // one tap (a GPU's sampler2DShadow, or one texel): its value is the uniform window's where the
                   // window is uniform (filtered_compare), so it is taken in every lane, without the test
        f32x4 tap = tap_sum_lanes(face, params.filter, 0, q.u, q.v, q.depth);
        for (std::size_t k = 0; k < 4; ++k) result[k] = q.lit[k] ? 1.0f : tap[k];
        return;
    }
    bool taps = false;
    if (q.n == 4 && all_lanes(q.lit | q.direct)) {  // the default window, each lane lit or compared directly
        const i32x4 first = q.j0 * face.size + q.i0;  // below 2^31: map_size <= 8192
        const std::size_t row = std::size_t(face.size);
        for (std::size_t k = 0; k < 4; ++k) {
            float value = q.lit[k] ? 1.0f
                                   : uniform_window4(face.depth.data() + std::size_t(std::uint32_t(first[k])), row,
                                                     q.depth[k]);
            result[k] = value;
            taps = taps || value < 0.0f;
        }
    } else {
        for (std::size_t k = 0; k < 4; ++k) {
            float value = q.lit[k] ? 1.0f : (q.direct[k] ? uniform_window(face, q, int(k), q.depth[k]) : -1.0f);
            result[k] = value;
            taps = taps || value < 0.0f;
        }
    }
    if (!taps) return;
    f32x4 filtered = tap_sum_lanes(face, params.filter, r, q.u, q.v, q.depth);
    for (std::size_t k = 0; k < 4; ++k)
        if (result[k] < 0.0f) result[k] = filtered[k];
}

// The lookup in 4 lanes, one quad at a time.
namespace lookup4 {
using F = f32x4;
using I = i32x4;
using V = Vec3x4;
constexpr int width = 4;
[[gnu::always_inline]] inline f32x4 quarter(f32x4 v, int) { return v; }
[[gnu::always_inline]] inline i32x4 quarter(i32x4 v, int) { return v; }
[[gnu::always_inline]] inline Vec3x4 positions(const QuadPoints* q) { return gather_points(q[0].position); }
[[gnu::always_inline]] inline Vec3x4 normals(const QuadPoints* q) { return gather_points(q[0].normal); }
#define RT_SHADOW_LANES [[gnu::always_inline]] inline
#include "raster/shadow_lanes.inc"
#undef RT_SHADOW_LANES
} // namespace lookup4

// The lookup in 8 lanes, two quads at a time, for AVX2.
namespace lookup8 {
using F = lanes8::f32x8;
using I = lanes8::i32x8;
using V = lanes8::Vec3x8;
constexpr int width = 8;
#define RT_SHADOW_LANES [[gnu::always_inline, gnu::target("avx2")]] inline
using lanes8::dot;
using lanes8::sqrt_lanes;
RT_SHADOW_LANES F splat(float v) { return lanes8::splat8(v); }
RT_SHADOW_LANES I splat_int(std::int32_t v) { return lanes8::splat8_int(v); }
RT_SHADOW_LANES I floor_lanes(F x) {  // as lookup4's
    I t = __builtin_convertvector(x, I);
    return t + (x < __builtin_convertvector(t, F));
}
RT_SHADOW_LANES f32x4 quarter(F v, int h) { return h == 0 ? lanes8::low(v) : lanes8::high(v); }
RT_SHADOW_LANES i32x4 quarter(I v, int h) { return h == 0 ? lanes8::low(v) : lanes8::high(v); }
RT_SHADOW_LANES V positions(const QuadPoints* q) { return lanes8::load_vec3s(q[0].position, q[1].position); }
RT_SHADOW_LANES V normals(const QuadPoints* q) { return lanes8::load_vec3s(q[0].normal, q[1].normal); }
#include "raster/shadow_lanes.inc"
#undef RT_SHADOW_LANES
} // namespace lookup8

// Visibility of light `light` (one face) at the points of `quads`, one quad at a time in 4 lanes, point k of quad j
// into out[(4 j + k) * lights].
[[gnu::target_clones("avx2", "default")]] void visibility_quads4(const ShadowView& face, const Light& light,
                                                                 std::span<const QuadPoints> quads, float* out,
                                                                 std::size_t lights) {
    const lookup4::LookupConstants c = lookup4::lookup_constants(face, light.shadow);
    for (std::size_t j = 0; j < quads.size(); ++j)
        lookup4::visibility_lanes(face, light, c, quads.data() + j, out + 4 * j * lights, lights);
}

// The same two quads at a time in 8 lanes, up to the last even count of quads; returns how many it did. Only where
// the CPU has AVX2 (lanes8::cpu_has_avx2).
[[gnu::target("avx2")]] std::size_t visibility_quads8(const ShadowView& face, const Light& light,
                                                      std::span<const QuadPoints> quads, float* out,
                                                      std::size_t lights) {
    const lookup8::LookupConstants c = lookup8::lookup_constants(face, light.shadow);
    std::size_t j = 0;
    for (; j + 2 <= quads.size(); j += 2)
        lookup8::visibility_lanes(face, light, c, quads.data() + j, out + 4 * j * lights, lights);
    return j;
}

// What the evaluator reads of one shadow map, found once: its light, where its factor goes (the light's index),
// and for a light with one face (spot, directional) that face.
struct MapLookup {
    const ShadowMap* map = nullptr;
    const Light* light = nullptr;
    std::size_t index = 0;
    const ShadowView* face = nullptr;  // null for a point light's six faces
};

// The evaluator's context: the scene, each map's MapLookup, and whether quads go two at a time in 8 lanes.
struct ShadowContext {
    const Scene* scene = nullptr;
    std::vector<MapLookup> lookups;
    bool eight_lanes = false;
};

// Light m's visibility (one face) at the points of `quads`, point k of quad j into out[(4 j + k) * lights]: in
// pairs of quads in 8 lanes where the context allows, an odd last one (or all, without) in 4.
void face_visibilities(const ShadowContext& c, const MapLookup& m, std::span<const QuadPoints> quads, float* out,
                       std::size_t lights) {
    std::size_t done = c.eight_lanes ? visibility_quads8(*m.face, *m.light, quads, out, lights) : 0;
    if (done < quads.size()) visibility_quads4(*m.face, *m.light, quads.subspan(done), out + 4 * done * lights, lights);
}

// One light's visibility over the batch: its whole fours of fragments as quads where the light has one face.
void light_visibilities(const ShadowContext& c, const MapLookup& m, const FragmentBatch& batch, std::size_t lights,
                        std::span<float> out) {
    std::size_t k = 0;
    if (m.face) {
        constexpr std::size_t chunk = 16;  // quads handed over at a time
        QuadPoints quads[chunk];
        while (k + 4 <= batch.size()) {
            std::size_t first = k, count = 0;
            for (; count < chunk && k + 4 <= batch.size(); ++count, k += 4)
                quads[count] = {batch.position.data() + k, batch.normal.data() + k};
            face_visibilities(c, m, std::span<const QuadPoints>(quads, count), out.data() + first * lights + m.index,
                              lights);
        }
    }
    for (; k < batch.size(); ++k)
        out[k * lights + m.index] = shadow_map_visibility(*m.map, *m.light, batch.position[k], batch.normal[k]);
}

void shadow_batch(const ShadowContext& c, const FragmentBatch& batch, std::span<float> out) {
    std::size_t lights = c.scene->lights.size();
    for (const MapLookup& m : c.lookups) light_visibilities(c, m, batch, lights, out);
}

// shadow_batch of the points of whole quads, quad j's at out[j * 4 * lights]: the same bits (the same lanes).
void shadow_quads(const ShadowContext& c, std::span<const QuadPoints> quads, std::span<float> out) {
    if (quads.empty()) return;
    const std::size_t lights = c.scene->lights.size();
    for (const MapLookup& m : c.lookups) {
        if (m.face) {
            face_visibilities(c, m, quads, out.data() + m.index, lights);
            continue;
        }
        for (std::size_t j = 0; j < quads.size(); ++j)
            for (std::size_t k = 0; k < 4; ++k)
                out[(4 * j + k) * lights + m.index] =
                    shadow_map_visibility(*m.map, *m.light, quads[j].position[k], quads[j].normal[k]);
    }
}

} // namespace

BatchEvaluator<std::span<float>> shadow_map_evaluator(const ShadowMaps& maps, const Scene& scene, int max_lanes) {
    ShadowContext context{&scene, {}, max_lanes >= 8 && lanes8::cpu_has_avx2()};
    for (const ShadowMap& map : maps.maps) {  // found once here rather than once per batch or quad
        MapLookup m;
        m.map = &map, m.light = &scene.lights[std::size_t(map.light)], m.index = std::size_t(map.light);
        if (m.light->type != LightType::point && !map.faces.empty()) m.face = &map.faces[0];
        context.lookups.push_back(m);
    }
    return make_evaluator<std::span<float>>(std::move(context), &shadow_batch, &shadow_quads);
}

Image shadow_map_image(const ShadowMap& map, int max_face_size, Image recycled) {
    int size = map.faces.empty() ? 1 : map.faces[0].size;
    int step = (size + max_face_size - 1) / max_face_size;  // every step-th texel, so a face fits max_face_size
    int out = (size + step - 1) / step;
    Image image = reuse_image(out * int(map.faces.size()), out, std::move(recycled));  // every pixel written below
    // Rows in parallel: a 2048² map's image is 16 MB, which one thread would take milliseconds to write.
    tbb::parallel_for(tbb::blocked_range<int>(0, out, 16), [&](const tbb::blocked_range<int>& rows) {
        for (std::size_t f = 0; f < map.faces.size(); ++f)
            for (int j = rows.begin(); j != rows.end(); ++j) {
                const float* row = map.faces[f].depth.data() + std::size_t(j * step) * std::size_t(size);
                glm::vec4* pixel = &image.at(int(f) * out, j);
                for (int i = 0; i < out; ++i) {
                    float d = row[std::size_t(i * step)];
                    pixel[i] = std::isfinite(d) ? glm::vec4(d, d, d, 1.0f) : glm::vec4(0.0f);
                }
            }
    });
    return image;
}

namespace {

struct LentShadowMaps {
    ShadowMaps maps;
    const Scene* scene = nullptr;  // the raster's geometry: `built`, or the caller's scene without height fields
    Scene built;
};

void shadow_maps_at_points(const LentShadowMaps& c, const PointBatch& batch, std::span<float> out) {
    std::size_t lights = c.scene->lights.size();
    for (std::size_t k = 0; k < batch.position.size(); ++k)
        shadow_map_visibilities(c.maps, *c.scene, batch.position[k], batch.normal[k], out.subspan(k * lights, lights));
}

} // namespace

ShadowMapEvaluator shadow_map_point_evaluator(const Scene& scene) {
    auto context = std::make_shared<LentShadowMaps>();
    context->scene = &height_field_geometry(scene, GeometryFor::raster, context->built);
    context->maps = render_shadow_maps(*context->scene, scene.raster.tile_size);
    ShadowMapEvaluator e;
    e.passes = context->maps.passes;
    e.visibility = make_point_evaluator<std::span<float>, LentShadowMaps>(context, &shadow_maps_at_points);
    return e;
}

} // namespace rt::raster
