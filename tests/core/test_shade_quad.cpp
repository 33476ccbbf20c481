// The raster quad's and the truth's batched sampling and shading (core/texture_quad.h, core/shade_quad.h): the same
// bits as the per-point functions at points chosen to take every road (wraps, levels, lights, visibilities), and one
// colour in closed form; the projector image looked up four at a time (core/projector.h projected_texels).
#include "core/projector.h"
#include "core/shade_quad.h"
#include "core/shading.h"
#include "core/texture_quad.h"
#include "noise_texture.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace rt;

namespace {

using test::noise_texture;
using test::same_bits;

// Four uvs of one quad: a corner and its one-pixel steps, as a raster quad's.
void quad_uvs(glm::vec2 corner, glm::vec2 dx, glm::vec2 dy, glm::vec2 (&uv)[4]) {
    uv[0] = corner, uv[1] = corner + dx, uv[2] = corner + dy, uv[3] = corner + dx + dy;
}

} // namespace

namespace {

// The corners of the quads looked up: inside, on edges, wrapped far away, saturated, not finite.
std::vector<glm::vec2> lookup_corners() {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    return {{0.3f, 0.6f}, {0.0f, 0.0f}, {-0.07f, 1.02f}, {-3.3f, 7.9f}, {0.999f, -0.001f},
            {1e6f, -1e6f}, {nan, 0.5f}, {0.5f, inf}};
}

// Lookups compared with sample() lane by lane.
struct LaneCount {
    int compared = 0, differing = 0;
};

// Every texture x filter x wrap x corner x entry of `lods`: `four(tex, sampler, uv, lods[i], out)` against
// sample() at each lane's uv and lod `lane_lod(lods[i], k)`.
template <class Lod, class Four, class LaneLod>
LaneCount against_sample(const std::vector<Texture>& textures, const std::vector<Lod>& lods, Four four,
                         LaneLod lane_lod) {
    LaneCount n;
    for (const Texture& tex : textures)
        for (Filter f : {Filter::nearest, Filter::bilinear, Filter::trilinear})
            for (Wrap w : {Wrap::repeat, Wrap::clamp, Wrap::mirror})
                for (glm::vec2 c : lookup_corners())
                    for (const Lod& lod : lods) {
                        Sampler s{f, w, w};
                        glm::vec2 uv[4];
                        quad_uvs(c, {0.013f, 0.002f}, {-0.001f, 0.021f}, uv);
                        glm::vec4 out[4];
                        four(tex, s, uv, lod, out);
                        for (int k = 0; k < 4; ++k, ++n.compared)
                            if (!same_bits(out[k], sample(tex, s, uv[k], lane_lod(lod, k)))) ++n.differing;
                    }
    return n;
}

// A power-of-two, an odd-sized and a 2048-texel-wide texture (whose x at uv 1e6 passes 2^30 texels).
std::vector<Texture> lookup_textures() {
    return {noise_texture(8, 8, 1), noise_texture(5, 3, 2), noise_texture(2048, 2, 3)};
}

} // namespace

TEST_CASE("sample_quad gives sample()'s bits in every lane", "[core][texture]") {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<float> lods = {0.0f, 0.5f, 1.7f, 2.0f, -1.0f, 100.0f, nan, inf};
    auto quad = [](const Texture& t, const Sampler& s, const glm::vec2(&uv)[4], float lod, glm::vec4(&out)[4]) {
        sample_quad(t, s, uv, lod, out);
    };
    LaneCount n = against_sample(lookup_textures(), lods, quad, [](float lod, int) { return lod; });
    CHECK(n.compared == 3 * 3 * 3 * 8 * 8 * 4);
    CHECK(n.differing == 0);
}

TEST_CASE("sample_four gives sample()'s bits in every lane, each at its own lod", "[core][texture]") {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    // Four lods a lookup: the lanes in different levels, one blended and one not, out of range, not finite.
    struct Lods {
        float lane[4];
    };
    std::vector<Lods> lods = {{{0.0f, 0.5f, 1.7f, 2.0f}}, {{-1.0f, 100.0f, nan, inf}}, {{0.25f, 0.25f, 0.25f, 0.25f}},
                              {{3.0f, 0.0f, 2.5f, -inf}}, {{0.0f, 0.0f, 0.0f, 0.0f}}};
    auto four = [](const Texture& t, const Sampler& s, const glm::vec2(&uv)[4], const Lods& lod, glm::vec4(&out)[4]) {
        sample_four(t, s, uv, lod.lane, out);
    };
    LaneCount n = against_sample(lookup_textures(), lods, four, [](const Lods& lod, int k) { return lod.lane[k]; });
    CHECK(n.compared == 3 * 3 * 3 * 8 * 5 * 4);
    CHECK(n.differing == 0);
}

TEST_CASE("sample_quad gives sample()'s bits over a sweep of quads, wraps per axis and lods", "[core][texture]") {
    // Random quads of every size from within one texel to across many repeats, so that the lanes of one quad are
    // inside, on an edge and wrapped at once; each axis with its own wrap; power-of-two, odd and one-texel sides.
    std::vector<Texture> textures = {noise_texture(64, 32, 4), noise_texture(7, 5, 5), noise_texture(1, 4, 6),
                                     noise_texture(16, 1, 7)};
    const Wrap wraps[] = {Wrap::repeat, Wrap::clamp, Wrap::mirror};
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> corner(-2.5f, 3.5f), step(-0.2f, 0.2f), lod(-1.0f, 7.0f);
    LaneCount n;
    for (const Texture& tex : textures)
        for (Filter f : {Filter::nearest, Filter::bilinear, Filter::trilinear})
            for (Wrap wu : wraps)
                for (Wrap wv : wraps)
                    for (int q = 0; q < 60; ++q) {
                        Sampler s{f, wu, wv};
                        glm::vec2 uv[4];
                        float scale = q % 3 == 0 ? 0.01f : 1.0f;  // a third of the quads within a texel or two
                        quad_uvs({corner(rng), corner(rng)}, scale * glm::vec2(step(rng), step(rng)),
                                 scale * glm::vec2(step(rng), step(rng)), uv);
                        float l = q % 5 == 0 ? float(q % 2) : lod(rng);  // whole levels too, unblended
                        glm::vec4 out[4];
                        sample_quad(tex, s, uv, l, out);
                        for (int k = 0; k < 4; ++k, ++n.compared)
                            if (!same_bits(out[k], sample(tex, s, uv[k], l))) ++n.differing;
                    }
    CHECK(n.compared == 4 * 3 * 3 * 3 * 60 * 4);
    CHECK(n.differing == 0);
}

TEST_CASE("sample_four gives sample()'s bits over a sweep of uvs, wraps per axis and a lod per lane", "[core][texture]") {
    // Four unrelated uvs a lookup (the truth's hits), each lane in its own levels, so that one lookup mixes levels
    // of power-of-two and odd sizes, lanes inside, on an edge and wrapped; whole lods too (no blend in that lane).
    std::vector<Texture> textures = {noise_texture(64, 32, 12), noise_texture(12, 7, 13), noise_texture(1, 4, 14),
                                     noise_texture(16, 1, 15)};
    const Wrap wraps[] = {Wrap::repeat, Wrap::clamp, Wrap::mirror};
    std::mt19937 rng(16);
    std::uniform_real_distribution<float> coordinate(-2.5f, 3.5f), near(0.2f, 0.8f), lod(-1.0f, 8.0f);
    LaneCount n;
    for (const Texture& tex : textures)
        for (Wrap wu : wraps)
            for (Wrap wv : wraps)
                for (int q = 0; q < 80; ++q) {
                    Sampler s{Filter::trilinear, wu, wv};
                    glm::vec2 uv[4];
                    float l[4];
                    for (int k = 0; k < 4; ++k) {
                        bool inside = q % 2 == 0;  // half the lookups with every lane inside the texture
                        uv[k] = inside ? glm::vec2(near(rng), near(rng)) : glm::vec2(coordinate(rng), coordinate(rng));
                        l[k] = (q + k) % 4 == 0 ? float((q + k) % 7) : lod(rng);
                    }
                    glm::vec4 out[4];
                    sample_four(tex, s, uv, l, out);
                    for (int k = 0; k < 4; ++k, ++n.compared)
                        if (!same_bits(out[k], sample(tex, s, uv[k], l[k]))) ++n.differing;
                }
    CHECK(n.compared == 4 * 3 * 3 * 80 * 4);
    CHECK(n.differing == 0);
}

TEST_CASE("quad_lod is texture_lod where sample_quad reads it, and sample_quad's bits either way", "[core][texture]") {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<Texture> textures = {noise_texture(64, 32, 8), noise_texture(1, 1, 9)};
    // Footprints from a tenth of a texel to many texels of the 64-texel side, exactly one texel, zero, unbounded
    // and not finite.
    std::vector<std::pair<glm::vec2, glm::vec2>> derivatives = {
        {{0.1f / 64, 0.0f}, {0.0f, 0.1f / 32}}, {{1.0f / 64, 0.0f}, {0.0f, 1.0f / 32}},
        {{0.9f / 64, 0.3f / 32}, {0.2f / 64, 0.8f / 32}}, {{1.5f / 64, 0.0f}, {0.0f, 0.2f / 32}},
        {{0.0f, 0.0f}, {0.0f, 9.0f / 32}}, {{0.7f, 0.1f}, {0.0f, 0.4f}}, {{0.0f, 0.0f}, {0.0f, 0.0f}},
        {{inf, 0.0f}, {0.0f, 0.0f}}, {{nan, 0.0f}, {0.0f, 0.0f}}, {{0.0f, 0.0f}, {nan, 0.0f}},
        {{2.0f / 64, 0.0f}, {nan, 0.0f}}};
    int compared = 0, differing = 0, equal_lods = 0;
    for (const Texture& tex : textures)
        for (Filter f : {Filter::nearest, Filter::bilinear, Filter::trilinear})
            for (const auto& [dx, dy] : derivatives) {
                Sampler s{f, Wrap::repeat, Wrap::clamp};
                float full = texture_lod(tex, dx, dy), lod = quad_lod(tex, s, dx, dy);
                if (f == Filter::trilinear && tex.levels.size() > 1 && full > 0.0f) {
                    CHECK(lod == full);  // where the lod picks a level, the very same value
                    ++equal_lods;
                } else {
                    CHECK(lod == 0.0f);
                }
                glm::vec2 uv[4];
                quad_uvs({0.37f, 0.61f}, {0.013f, 0.002f}, {-0.001f, 0.021f}, uv);
                glm::vec4 a[4], b[4];
                sample_quad(tex, s, uv, full, a);
                sample_quad(tex, s, uv, lod, b);
                for (int k = 0; k < 4; ++k, ++compared)
                    if (!same_bits(a[k], b[k])) ++differing;
            }
    // The 64 x 32 texture's trilinear footprints over a texel: 1.5, 9, 44.8, unbounded and 2 beside a NaN.
    CHECK(equal_lods == 5);
    CHECK(compared == 2 * 3 * 11 * 4);
    CHECK(differing == 0);
}

namespace {

// Two materials (textured with specular, plain without), three lights of each type, one of them a spot with a soft
// cone.
Scene lit_scene() {
    Scene scene;
    scene.ambient = {0.1f, 0.07f, 0.05f};
    scene.textures.push_back(noise_texture(16, 16, 4));
    Material textured;
    textured.diffuse = {0.9f, 0.8f, 0.7f};
    textured.diffuse_texture = 0;
    textured.specular = {0.3f, 0.3f, 0.3f};
    textured.shininess = 24.0f;
    Material plain;
    plain.diffuse = {0.5f, 0.6f, 0.4f};
    scene.materials = {textured, plain};
    Light sun;
    sun.type = LightType::directional;
    sun.direction = glm::normalize(glm::vec3(-0.4f, -1.0f, -0.3f));
    sun.intensity = 1.5f;
    Light bulb;
    bulb.position = {0.5f, 2.0f, 0.2f};
    Light spot;
    spot.type = LightType::spot;
    spot.position = {-1.0f, 3.0f, 0.0f};
    spot.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.0f));
    spot.inner_cone_deg = 10.0f;
    spot.outer_cone_deg = 40.0f;
    spot.color = {1.0f, 0.9f, 0.8f};
    scene.lights = {sun, bulb, spot};
    return scene;
}

// Four surface points and what they share, held for a SurfaceQuad to view.
struct QuadPoints {
    glm::vec3 position[4];
    glm::vec3 normal[4];
    glm::vec2 uv[4];
    glm::vec2 duv_dx{0.0f}, duv_dy{0.0f};
    int material = 0;
    SurfaceQuad view() const { return {position, normal, uv, duv_dx, duv_dy, material}; }
};

// Four random points around the origin with random unit normals (some facing away from the lights), seeded.
QuadPoints random_quad(std::mt19937& rng, int material) {
    std::uniform_real_distribution<float> d(-1.0f, 1.0f);
    QuadPoints q;
    for (int k = 0; k < 4; ++k) {
        q.position[k] = {2.0f * d(rng), 0.5f * d(rng), 2.0f * d(rng)};
        q.normal[k] = glm::normalize(glm::vec3(d(rng), d(rng) + 0.8f, d(rng)));
        q.uv[k] = {d(rng), d(rng)};
    }
    q.duv_dx = {0.02f * d(rng), 0.01f * d(rng)};
    q.duv_dy = {0.01f * d(rng), 0.03f * d(rng)};
    q.material = material;
    return q;
}

// n light visibility factors, each none, a quarter, all or a negative one (which shade() takes as none), seeded.
std::vector<float> random_visibility(std::mt19937& rng, std::size_t n) {
    static constexpr float factors[] = {0.0f, 0.25f, 1.0f, -0.5f};
    std::uniform_int_distribution<int> pick(0, 3);
    std::vector<float> visibility(n);
    for (float& v : visibility) v = factors[pick(rng)];
    return visibility;
}

} // namespace

TEST_CASE("shade_quad gives shade()'s bits in every lane", "[core][shading]") {
    Scene scene = lit_scene();
    glm::vec3 eye(0.0f, 4.0f, 5.0f);
    std::mt19937 rng(7);
    int compared = 0, differing = 0;
    for (int round = 0; round < 200; ++round) {
        QuadPoints q = random_quad(rng, round % 2);
        std::vector<float> visibility = random_visibility(rng, 4 * scene.lights.size());
        bool all_visible = round % 5 == 0;  // an empty span: no shadow effect
        std::span<const float> vis = all_visible ? std::span<const float>() : std::span<const float>(visibility);
        glm::vec3 out[4];
        shade_quad(scene, q.view(), eye, vis, out);
        for (int k = 0; k < 4; ++k, ++compared) {
            SurfacePoint p{q.position[k], q.normal[k], q.uv[k], q.duv_dx, q.duv_dy, q.material, 0};
            std::span<const float> own = all_visible ? vis : vis.subspan(std::size_t(k) * 3, 3);
            if (!same_bits(out[k], shade(scene, p, eye, own))) ++differing;
        }
    }
    CHECK(compared == 800);
    CHECK(differing == 0);
}

TEST_CASE("shade_quad_pair gives shade()'s bits in every lane of both quads, in 8 lanes and in 4", "[core][shading]") {
    Scene scene = lit_scene();
    glm::vec3 eye(0.0f, 4.0f, 5.0f);
    std::mt19937 rng(9);
    const std::size_t lights = scene.lights.size();
    int compared = 0, differing = 0;
    for (int max_lanes : {8, 4})
        for (int round = 0; round < 200; ++round) {
            // Both materials (with and without specular and texture); each quad at its own lod.
            QuadPoints a = random_quad(rng, round % 2), b = random_quad(rng, round % 2);
            std::vector<float> visibility = random_visibility(rng, 8 * lights);  // a's points' factors, then b's
            if (round % 7 == 0)  // every light hidden from a's points: lanes 0-3 add nothing, 4-7 do
                std::fill(visibility.begin(), visibility.begin() + std::ptrdiff_t(4 * lights), 0.0f);
            bool all_visible = round % 5 == 0;  // an empty span: no shadow effect
            std::span<const float> vis = all_visible ? std::span<const float>() : std::span<const float>(visibility);
            glm::vec3 out_a[4], out_b[4];
            shade_quad_pair(scene, a.view(), b.view(), eye, vis, out_a, out_b, max_lanes);
            for (int k = 0; k < 8; ++k, ++compared) {
                const QuadPoints& q = k < 4 ? a : b;
                const int i = k % 4;
                SurfacePoint p{q.position[i], q.normal[i], q.uv[i], q.duv_dx, q.duv_dy, q.material, 0};
                std::span<const float> own = all_visible ? vis : vis.subspan(std::size_t(k) * lights, lights);
                if (!same_bits(k < 4 ? out_a[i] : out_b[i], shade(scene, p, eye, own))) ++differing;
            }
        }
    CHECK(compared == 2 * 200 * 8);
    CHECK(differing == 0);
}

TEST_CASE("shade_points gives shade()'s bits in every lane, each point with its own footprint", "[core][shading]") {
    Scene scene = lit_scene();
    glm::vec3 eye(0.0f, 4.0f, 5.0f);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> d(-1.0f, 1.0f);
    int compared = 0, differing = 0;
    for (int round = 0; round < 300; ++round) {
        QuadPoints q = random_quad(rng, round % 2);
        SurfacePoint p[4];
        for (int k = 0; k < 4; ++k) {
            p[k] = {q.position[k], q.normal[k], q.uv[k], q.duv_dx * (4.0f * d(rng)), q.duv_dy * (3.0f * d(rng)),
                    q.material, 0};
            if (round % 3 == 0) p[k].diffuse_lod = texture_lod(scene.textures[0], p[k].duv_dx, p[k].duv_dy);
            p[k].footprint_mean = round % 7 == 0;  // the reference filter: each point's own mean
        }
        std::vector<float> visibility = random_visibility(rng, 4 * scene.lights.size());
        bool all_visible = round % 5 == 0;
        std::span<const float> vis = all_visible ? std::span<const float>() : std::span<const float>(visibility);
        const SurfacePoint* points[4] = {&p[0], &p[1], &p[2], &p[3]};
        glm::vec3 out[4];
        shade_points(scene, points, eye, vis, out);
        for (int k = 0; k < 4; ++k, ++compared) {
            std::span<const float> own = all_visible ? vis : vis.subspan(std::size_t(k) * 3, 3);
            if (!same_bits(out[k], shade(scene, p[k], eye, own))) ++differing;
        }
    }
    CHECK(compared == 1200);
    CHECK(differing == 0);
}

TEST_CASE("shade_points with projector light gives shade()'s bits in every lane, each point from its own eye", "[core][shading]") {
    Scene scene = lit_scene();
    Projector near, far;  // one close to the points (dist2 small, many facing away), one above them
    near.position = {0.3f, 0.2f, -0.4f};
    near.intensity = 3.0f;
    far.position = {1.0f, 6.0f, 2.0f};
    far.intensity = 40.0f;
    scene.projectors = {near, far};
    const std::size_t projectors = GENERATE(std::size_t(1), std::size_t(2));
    std::mt19937 rng(13);
    std::uniform_int_distribution<int> pick(0, 3);
    std::uniform_real_distribution<float> d(-1.0f, 1.0f), texel(0.0f, 1.0f);
    int compared = 0, differing = 0, projector_lit = 0;
    for (int round = 0; round < 300; ++round) {
        QuadPoints q = random_quad(rng, round % 2);
        SurfacePoint p[4];
        glm::vec3 eyes[4];
        for (int k = 0; k < 4; ++k) {
            p[k] = {q.position[k], q.normal[k], q.uv[k], q.duv_dx, q.duv_dy, q.material, 0};
            eyes[k] = {3.0f * d(rng), 4.0f, 5.0f * d(rng)};
        }
        std::vector<float> visibility = random_visibility(rng, 4 * scene.lights.size());
        std::vector<glm::vec3> projected(4 * projectors);  // black in about a third of the entries: no light
        for (glm::vec3& t : projected) t = pick(rng) == 0 ? glm::vec3(0.0f) : glm::vec3(texel(rng), texel(rng), texel(rng));
        const SurfacePoint* points[4] = {&p[0], &p[1], &p[2], &p[3]};
        glm::vec3 out[4];
        shade_points(scene, points, eyes, visibility, out, projected);
        for (std::size_t k = 0; k < 4; ++k, ++compared) {
            std::span<const float> own = std::span<const float>(visibility).subspan(k * 3, 3);
            std::span<const glm::vec3> texels = std::span<const glm::vec3>(projected).subspan(k * projectors, projectors);
            glm::vec3 expected = shade(scene, p[k], eyes[k], own, texels);
            if (!same_bits(out[k], expected)) ++differing;
            if (!same_bits(expected, shade(scene, p[k], eyes[k], own))) ++projector_lit;
        }
    }
    CHECK(compared == 1200);
    CHECK(projector_lit > 300);  // the projectors' light is in a good share of the colours
    CHECK(differing == 0);
}

TEST_CASE("shade_quad in closed form: ambient plus Lambert under a directional light", "[core][shading]") {
    Scene scene;
    scene.ambient = glm::vec3(0.1f);
    Material m;
    m.diffuse = glm::vec3(0.5f);
    scene.materials = {m};
    Light sun;
    sun.type = LightType::directional;
    sun.direction = {0.0f, -1.0f, 0.0f};
    sun.intensity = 2.0f;
    scene.lights = {sun};
    QuadPoints q;
    for (int k = 0; k < 4; ++k) q.position[k] = {float(k), 0.0f, 0.0f}, q.normal[k] = {0.0f, 1.0f, 0.0f};
    q.normal[3] = glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f));  // n.l = cos 45 degrees
    float visibility[4] = {1.0f, 0.5f, 0.0f, 1.0f};
    glm::vec3 out[4];
    shade_quad(scene, q.view(), {0.0f, 5.0f, 5.0f}, visibility, out);
    CHECK(out[0].r == Approx(0.05f + 2.0f * 0.5f));
    CHECK(out[1].g == Approx(0.05f + 0.5f * 2.0f * 0.5f));
    CHECK(out[2].b == Approx(0.05f));
    CHECK(out[3].r == Approx(0.05f + 2.0f * 0.5f * std::sqrt(0.5f)));
}

TEST_CASE("projected_texels gives projected_texel's bits, four at a time inside the image and one by one elsewhere",
          "[core][projector]") {
    Scene scene;
    scene.textures.push_back(noise_texture(37, 23, 7));
    Projector p;
    p.image = 0;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> inside(0.0, 1.0), around(-0.2, 1.2), w(0.1, 3.0);
    std::vector<glm::dvec4> q;
    for (int k = 0; k < 403; ++k) {  // mostly inside: whole quads of lookups; then around the edges and behind
        std::uniform_real_distribution<double>& st = k < 240 ? inside : around;
        double wk = k < 360 ? w(rng) : -w(rng);
        q.push_back({st(rng) * wk, st(rng) * wk, 0.5, wk});
    }
    q[1] = {0.0, 0.0, 0.5, 1.0}, q[2] = {1.0, 1.0, 0.5, 1.0};  // the image's corners, inside
    q[250] = {0.5, 0.5, 0.5, 0.0};                            // on the projector's plane
    q[251] = {std::nan(""), 0.5, 0.5, 1.0};
    std::vector<glm::vec3> out(q.size());
    projected_texels(scene, p, q, out);
    std::size_t lit = 0;
    for (std::size_t k = 0; k < q.size(); ++k) {
        INFO("q " << k);
        CHECK(same_bits(out[k], projected_texel(scene, p, q[k])));
        lit += out[k] != glm::vec3(0.0f) ? 1 : 0;
    }
    CHECK(lit > 250);
    Projector dark = p;
    dark.image = -1;  // no image: black everywhere
    projected_texels(scene, dark, q, out);
    for (const glm::vec3& c : out) CHECK(c == glm::vec3(0.0f));
}
