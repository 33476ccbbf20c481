#include "raster/shadow_map.h"

#include "core/height_field.h"
#include "core/lanes4.h"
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
// the window's functions: so visibility_lanes's AVX2 build compiles them for AVX2 too (floor in one instruction).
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

// shadow_map_visibility for four points at once, lights with one face (spot, directional): the arithmetic up to the
// comparisons in 4-lane vectors (GCC's vector extensions, each lane doing the scalar code's float operations in the
// same order, so the same bits), then each lane's filtered comparison.
[[gnu::always_inline]] inline f32x4 splat(float v) { return f32x4{v, v, v, v}; }

// std::sqrt of each lane in one SSE instruction (correctly rounded, as std::sqrt), without the scalar call's
// errno check per lane.
[[gnu::always_inline]] inline f32x4 sqrt_lanes(f32x4 v) { return f32x4(_mm_sqrt_ps(__m128(v))); }

[[gnu::always_inline]] inline f32x4 dot(const Vec3x4& a, const Vec3x4& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

[[gnu::always_inline]] inline Vec3x4 select(const i32x4& m, const Vec3x4& a, const Vec3x4& b) {
    return {m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z};
}

// towards_light per lane for a light at `position` (spot); a directional light's is -direction in every lane.
[[gnu::always_inline]] inline Vec3x4 towards_point(glm::vec3 position, const Vec3x4& p) {
    Vec3x4 d{position.x - p.x, position.y - p.y, position.z - p.z};
    f32x4 len = sqrt_lanes(dot(d, d));
    i32x4 some = len > 0.0f;
    Vec3x4 up{splat(0.0f), splat(1.0f), splat(0.0f)};
    return select(some, Vec3x4{d.x / len, d.y / len, d.z / len}, up);
}

// Where the lanes' lookups fall: `lit` where shadow_map_visibility returns 1 before comparing, else the texel
// coordinates and the depth less the tolerance that filtered_compare takes.
struct LookupLanes {
    i32x4 lit;
    f32x4 u, v, depth;
};

// A matrix row j (m[c][j], c = 0..3) in all four lanes.
struct RowLanes {
    f32x4 c0, c1, c2, c3;
};

[[gnu::always_inline]] inline RowLanes row_lanes(const glm::mat4& m, int j) {
    return {splat(m[0][j]), splat(m[1][j]), splat(m[2][j]), splat(m[3][j])};
}

// Row j of glm's m * vec4(p, 1), the row given as row_lanes(m, j): (m0 x + m1 y) + (m2 z + m3 * 1).
[[gnu::always_inline]] inline f32x4 transform_row(const RowLanes& r, const Vec3x4& p) {
    return (r.c0 * p.x + r.c1 * p.y) + (r.c2 * p.z + r.c3);
}

// What lookup_lanes reads of the face and the light, copied once per batch into lanes: held apart from the
// results, which are floats too, so that the compiler keeps them in registers rather than reloading them after
// every store.
struct LookupConstants {
    RowLanes view_z, clip_x, clip_y, clip_w;  // rows 2 of view, 0, 1, 3 of view_projection
    bool orthographic = false;
    float texel_slope = 0.0f, near = 0.0f, size = 0.0f;
    float normal_offset = 0.0f, bias = 0.0f, slope_bias = 0.0f, reach = 0.0f;
};

[[gnu::always_inline]] inline LookupConstants lookup_constants(const ShadowView& face, const ShadowMapParams& params) {
    LookupConstants c;
    c.view_z = row_lanes(face.view, 2);
    c.clip_x = row_lanes(face.view_projection, 0), c.clip_y = row_lanes(face.view_projection, 1);
    c.clip_w = row_lanes(face.view_projection, 3);
    c.orthographic = face.orthographic;
    c.texel_slope = face.texel_slope, c.near = face.near, c.size = float(face.size);
    c.normal_offset = params.normal_offset, c.bias = params.bias, c.slope_bias = params.slope_bias;
    c.reach = tap_reach(params);
    return c;
}

[[gnu::always_inline]] inline LookupLanes lookup_lanes(const LookupConstants& c, const Vec3x4& l, const Vec3x4& p,
                                                       const Vec3x4& normal) {
    Vec3x4 n = select(dot(normal, l) < 0.0f, Vec3x4{-normal.x, -normal.y, -normal.z}, normal);
    f32x4 texel = splat(c.texel_slope);
    if (!c.orthographic) {
        f32x4 depth = -transform_row(c.view_z, p);
        texel = c.texel_slope * (depth < 0.0f ? splat(0.0f) : depth);  // texel_width(std::max(depth, 0))
    }
    f32x4 offset = c.normal_offset * texel;
    Vec3x4 q{p.x + offset * n.x, p.y + offset * n.y, p.z + offset * n.z};
    f32x4 w = transform_row(c.clip_w, q);
    f32x4 x = transform_row(c.clip_x, q) / w, y = transform_row(c.clip_y, q) / w;
    LookupLanes out;
    out.u = 0.5f * (x + 1.0f) * c.size;
    out.v = 0.5f * (1.0f - y) * c.size;
    f32x4 depth = -transform_row(c.view_z, q);  // light_depth
    f32x4 ax = x < 0.0f ? -x : x, ay = y < 0.0f ? -y : y;
    out.lit = ~((w > 0.0f) & (ax <= 1.0f) & (ay <= 1.0f)) | (depth < c.near);
    f32x4 cosine = dot(n, l);
    cosine = cosine < 1e-4f ? splat(1e-4f) : (1.0f < cosine ? splat(1.0f) : cosine);  // std::clamp
    f32x4 tan_theta = sqrt_lanes(1.0f - cosine * cosine) / cosine;
    tan_theta = max_tan_theta < tan_theta ? splat(max_tan_theta) : tan_theta;  // std::min
    out.depth = depth - (c.bias + c.slope_bias * texel * tan_theta * c.reach);
    return out;
}

// filtered_compare for four lookups at once, each lane's result with filtered_compare's bits: the windows' origins
// and tap spans in 4-lane integers, each lane's window compared a row of four texels at a time, and the taps of
// the lanes whose window is not uniform weighted four lanes at once (each lane doing bilinear_compare's float
// operations in the same order).

// int(std::floor(x)) per lane, for |x| < 2^31: truncate, then one less where that rounded up.
[[gnu::always_inline]] inline i32x4 floor_lanes(f32x4 x) {
    i32x4 t = __builtin_convertvector(x, i32x4);
    return t + (x < __builtin_convertvector(t, f32x4));  // a true comparison is -1
}

[[gnu::always_inline]] inline i32x4 splat_int(std::int32_t v) { return i32x4{v, v, v, v}; }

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

// The lookups' windows (CompareWindow's [i0, i0 + n) x [j0, j0 + n)) and whether each is the lane's whole tap
// span, inside the image by a row of whole four-texel groups: `direct` lanes compare their window row by row.
struct WindowLanes {
    i32x4 i0, j0;
    int n = 0, groups = 0;  // window side; four-texel groups per window row
    i32x4 direct;
};

[[gnu::always_inline]] inline WindowLanes window_lanes(const ShadowView& face, ShadowFilter filter, int r,
                                                       const LookupLanes& q, f32x4 u, f32x4 v) {
    bool bilinear = filter == ShadowFilter::bilinear;
    WindowLanes w;
    w.n = 2 * r + 1 + (bilinear ? 1 : 0);
    w.groups = (w.n + 3) / 4;
    w.i0 = floor_lanes(bilinear ? u - 0.5f : u) - r;
    w.j0 = floor_lanes(bilinear ? v - 0.5f : v) - r;
    i32x4 whole = splat_int(-1);
    if (bilinear) {  // tap_span's
        i32x4 i_lo = floor_lanes((u + float(-r)) - 0.5f), i_hi = floor_lanes((u + float(r)) - 0.5f) + 1;
        i32x4 j_lo = floor_lanes((v + float(-r)) - 0.5f), j_hi = floor_lanes((v + float(r)) - 0.5f) + 1;
        whole = (i_lo == w.i0) & (i_hi == w.i0 + (w.n - 1)) & (j_lo == w.j0) & (j_hi == w.j0 + (w.n - 1));
    }
    i32x4 inside = (w.i0 >= 0) & (w.j0 >= 0) & (w.i0 + 4 * w.groups <= face.size) & (w.j0 + w.n <= face.size);
    w.direct = ~q.lit & whole & inside;
    if (w.n > CompareWindow::max_side) w.direct = splat_int(0);
    return w;
}

// uniform_window of a 4x4 window (bilinear taps at radius 1, the default): its four rows of four texels.
[[gnu::always_inline]] inline float uniform_window4(const float* first, std::size_t row, float depth) {
    f32x4 d = splat(depth), r[4];
    for (std::size_t j = 0; j < 4; ++j) __builtin_memcpy(&r[j], first + j * row, sizeof r[j]);
    i32x4 lit0 = r[0] >= d, lit1 = r[1] >= d, lit2 = r[2] >= d, lit3 = r[3] >= d;
    if (all_lanes((lit0 & lit1) & (lit2 & lit3))) return 1.0f;
    return no_lane((lit0 | lit1) | (lit2 | lit3)) ? 0.0f : -1.0f;
}

// Lane k's window compared with its depth, row by row: 1 or 0 when every texel compares alike, else -1.
[[gnu::always_inline]] inline float uniform_window(const ShadowView& face, const WindowLanes& w, int k, float depth) {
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

// filtered_compare of lane k into result[k * stride], 1 where the lane is `lit`. (Scalar stores: lanes written
// one by one and read back as a vector would wait for the stores.)
[[gnu::always_inline]] inline void filtered_compare_lanes(const ShadowView& face, const ShadowMapParams& params,
                                                          const LookupLanes& q, float* result, std::size_t stride) {
    int r = params.filter == ShadowFilter::none ? 0 : params.pcf_radius;
    f32x4 u = q.lit ? splat(0.0f) : q.u, v = q.lit ? splat(0.0f) : q.v;  // within [0, size] where not lit
    if (r == 0) {  // one tap (a GPU's sampler2DShadow, or one texel): its value is the uniform window's where the
                   // window is uniform (filtered_compare), so it is taken in every lane, without the test
        f32x4 tap = tap_sum_lanes(face, params.filter, 0, u, v, q.depth);
        for (std::size_t k = 0; k < 4; ++k) result[k * stride] = q.lit[k] ? 1.0f : tap[k];
        return;
    }
    WindowLanes w = window_lanes(face, params.filter, r, q, u, v);
    bool taps = false;
    if (w.n == 4 && all_lanes(q.lit | w.direct)) {  // the default window, each lane lit or compared directly
        const i32x4 first = w.j0 * face.size + w.i0;  // below 2^31: map_size <= 8192
        const std::size_t row = std::size_t(face.size);
        for (std::size_t k = 0; k < 4; ++k) {
            float value = q.lit[k] ? 1.0f
                                   : uniform_window4(face.depth.data() + std::size_t(std::uint32_t(first[k])), row,
                                                     q.depth[k]);
            result[k * stride] = value;
            taps = taps || value < 0.0f;
        }
    } else {
        for (std::size_t k = 0; k < 4; ++k) {
            float value = q.lit[k] ? 1.0f : (w.direct[k] ? uniform_window(face, w, int(k), q.depth[k]) : -1.0f);
            result[k * stride] = value;
            taps = taps || value < 0.0f;
        }
    }
    if (!taps) return;
    f32x4 filtered = tap_sum_lanes(face, params.filter, r, u, v, q.depth);
    for (std::size_t k = 0; k < 4; ++k)
        if (result[k * stride] < 0.0f) result[k * stride] = filtered[k];
}

// Visibility of light `light` (one face, looked up with constants c) at four points a[0..3] with normals b[0..3],
// point k's into out[k * lights].
[[gnu::always_inline]] inline void visibility_four(const ShadowView& face, const Light& light,
                                                   const LookupConstants& c, const glm::vec3* a, const glm::vec3* b,
                                                   float* out, std::size_t lights) {
    // Element by element: callgrind counts fewer instructions here than for lanes4's load_vec3s.
    Vec3x4 p{f32x4{a[0].x, a[1].x, a[2].x, a[3].x}, f32x4{a[0].y, a[1].y, a[2].y, a[3].y},
             f32x4{a[0].z, a[1].z, a[2].z, a[3].z}};
    Vec3x4 n{f32x4{b[0].x, b[1].x, b[2].x, b[3].x}, f32x4{b[0].y, b[1].y, b[2].y, b[3].y},
             f32x4{b[0].z, b[1].z, b[2].z, b[3].z}};
    Vec3x4 l = light.type == LightType::directional
                   ? Vec3x4{splat(-light.direction.x), splat(-light.direction.y), splat(-light.direction.z)}
                   : towards_point(light.position, p);
    // Into a local array first: stores through `out` might alias c's floats, which would then be reloaded.
    float result[4];
    filtered_compare_lanes(face, light.shadow, lookup_lanes(c, l, p, n), result, 1);
    for (std::size_t k = 0; k < 4; ++k) out[k * lights] = result[k];
}

// Visibility of light `light` (one face) at the batch's points four at a time, [0, 4 * (n / 4)), into
// out[k * lights + light]; returns how many points it did.
[[gnu::target_clones("avx2", "default")]] std::size_t visibility_lanes(const ShadowView& face, const Light& light,
                                                                       const LookupConstants& c, std::size_t index,
                                                                       const FragmentBatch& batch, std::size_t lights,
                                                                       std::span<float> out) {
    std::size_t first = 0;
    for (; first + 4 <= batch.size(); first += 4)
        visibility_four(face, light, c, batch.position.data() + first, batch.normal.data() + first,
                        &out[first * lights + index], lights);
    return first;
}

// What the evaluator reads of one shadow map, found once: its light, where its factor goes (the light's index),
// and for a light with one face (spot, directional) that face and its lookup constants.
struct MapLookup {
    const ShadowMap* map = nullptr;
    const Light* light = nullptr;
    std::size_t index = 0;
    const ShadowView* face = nullptr;  // null for a point light's six faces
    LookupConstants constants;
};

// The evaluator's context: the scene and each map's MapLookup.
struct ShadowContext {
    const Scene* scene = nullptr;
    std::vector<MapLookup> lookups;
};

// One light's visibility over the batch: four points at a time where the light has one face.
void light_visibilities(const ShadowMap& map, const Light& light, const LookupConstants& c,
                        const FragmentBatch& batch, std::size_t lights, std::span<float> out) {
    std::size_t index = std::size_t(map.light), k = 0;
    if (light.type != LightType::point) k = visibility_lanes(map.faces[0], light, c, index, batch, lights, out);
    for (; k < batch.size(); ++k)
        out[k * lights + index] = shadow_map_visibility(map, light, batch.position[k], batch.normal[k]);
}

void shadow_batch(const ShadowContext& c, const FragmentBatch& batch, std::span<float> out) {
    std::size_t lights = c.scene->lights.size();
    for (const MapLookup& m : c.lookups) light_visibilities(*m.map, *m.light, m.constants, batch, lights, out);
}

// shadow_batch of the points of whole quads, quad j's at out[j * 4 * lights]: the same bits (visibility_lanes'
// arithmetic), each light's lookups over all the quads at once.
[[gnu::target_clones("avx2", "default")]] void shadow_quads(const ShadowContext& c, std::span<const QuadPoints> quads,
                                                            std::span<float> out) {
    const std::size_t lights = c.scene->lights.size();
    for (const MapLookup& m : c.lookups)
        for (std::size_t j = 0; j < quads.size(); ++j) {
            const QuadPoints& q = quads[j];
            float* quad_out = out.data() + 4 * j * lights;
            if (m.face) {
                visibility_four(*m.face, *m.light, m.constants, q.position, q.normal, quad_out + m.index, lights);
                continue;
            }
            for (std::size_t k = 0; k < 4; ++k)
                quad_out[k * lights + m.index] = shadow_map_visibility(*m.map, *m.light, q.position[k], q.normal[k]);
        }
}

} // namespace

BatchEvaluator<std::span<float>> shadow_map_evaluator(const ShadowMaps& maps, const Scene& scene) {
    ShadowContext context{&scene, {}};
    for (const ShadowMap& map : maps.maps) {  // found once here rather than once per batch or quad
        MapLookup m;
        m.map = &map, m.light = &scene.lights[std::size_t(map.light)], m.index = std::size_t(map.light);
        if (m.light->type != LightType::point && !map.faces.empty()) {
            m.face = &map.faces[0];
            m.constants = lookup_constants(*m.face, m.light->shadow);
        }
        context.lookups.push_back(m);
    }
    return make_evaluator<std::span<float>>(std::move(context), &shadow_batch, &shadow_quads);
}

Image shadow_map_image(const ShadowMap& map, int max_face_size) {
    int size = map.faces.empty() ? 1 : map.faces[0].size;
    int step = (size + max_face_size - 1) / max_face_size;  // every step-th texel, so a face fits max_face_size
    int out = (size + step - 1) / step;
    Image image(out * int(map.faces.size()), out, glm::vec4(0.0f));
    for (std::size_t f = 0; f < map.faces.size(); ++f)
        for (int j = 0; j < out; ++j)
            for (int i = 0; i < out; ++i) {
                float d = map.faces[f].depth[std::size_t(j * step) * std::size_t(size) + std::size_t(i * step)];
                if (std::isfinite(d)) image.at(int(f) * out + i, j) = glm::vec4(d, d, d, 1.0f);
            }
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
