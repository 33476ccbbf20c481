// Texture sampling shared by both renderers (section 15.1): values at known points, in closed form.
#include "core/lanes8.h"
#include "core/shading.h"
#include "core/texture.h"
#include "core/texture_quad.h"
#include "noise_texture.h"

#include <catch2/catch.hpp>

#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace rt;

namespace {

// A 4x2 texture whose red channel is the texel's column and green its row: bilinear results are then
// the (wrapped) texel-space coordinates themselves, easy to state in closed form.
Texture ramp_texture() {
    Image img(4, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) img.at(x, y) = glm::vec4(float(x), float(y), 0.0f, 1.0f);
    return make_texture("ramp", img);
}

Sampler sampler(Filter f, Wrap w) {
    return Sampler{f, w, w};
}

} // namespace

TEST_CASE("bilinear sampling at texel centres and between them", "[core][texture]") {
    Texture t = ramp_texture();
    Sampler s = sampler(Filter::bilinear, Wrap::clamp);
    // Texel (1, 0) has its centre at uv = (1.5/4, 0.5/2).
    CHECK(sample(t, s, {1.5f / 4, 0.5f / 2}, 0).r == Approx(1.0f));
    // Halfway between the centres of columns 1 and 2, a quarter of the way from row 0 to row 1.
    glm::vec4 v = sample(t, s, {2.0f / 4, 0.75f / 2}, 0);
    CHECK(v.r == Approx(1.5f));
    CHECK(v.g == Approx(0.25f));
    CHECK(v.a == Approx(1.0f));
}

TEST_CASE("wrap modes: repeat, clamp, mirror", "[core][texture]") {
    CHECK(wrap_texel(-1, 4, Wrap::repeat) == 3);
    CHECK(wrap_texel(5, 4, Wrap::repeat) == 1);
    CHECK(wrap_texel(-1, 4, Wrap::clamp) == 0);
    CHECK(wrap_texel(9, 4, Wrap::clamp) == 3);
    CHECK(wrap_texel(-1, 4, Wrap::mirror) == 0);  // GL MIRRORED_REPEAT: ... 1 0 | 0 1 2 3 | 3 2 ...
    CHECK(wrap_texel(4, 4, Wrap::mirror) == 3);
    CHECK(wrap_texel(6, 4, Wrap::mirror) == 1);
    CHECK(wrap_texel(8, 4, Wrap::mirror) == 0);

    Texture t = ramp_texture();
    // At u = 0 (the left edge), bilinear blends column 0 with its wrapped neighbour at column -1.
    glm::vec2 edge{0.0f, 0.25f};
    CHECK(sample(t, sampler(Filter::bilinear, Wrap::repeat), edge, 0).r == Approx(1.5f));  // (3 + 0) / 2
    CHECK(sample(t, sampler(Filter::bilinear, Wrap::clamp), edge, 0).r == Approx(0.0f));
    CHECK(sample(t, sampler(Filter::bilinear, Wrap::mirror), edge, 0).r == Approx(0.0f));
    // u = 1.25 is texel-space x = 5.0, halfway between the centres of columns 4 and 5: repeat reads
    // columns 0 and 1, mirror reads 3 and 2, clamp reads 3 twice.
    CHECK(sample(t, sampler(Filter::bilinear, Wrap::repeat), {1.25f, 0.25f}, 0).r == Approx(0.5f));
    CHECK(sample(t, sampler(Filter::bilinear, Wrap::mirror), {1.25f, 0.25f}, 0).r == Approx(2.5f));
    CHECK(sample(t, sampler(Filter::bilinear, Wrap::clamp), {1.25f, 0.25f}, 0).r == Approx(3.0f));
}

TEST_CASE("nearest sampling picks the texel containing uv", "[core][texture]") {
    Texture t = ramp_texture();
    Sampler s = sampler(Filter::nearest, Wrap::repeat);
    CHECK(sample(t, s, {0.49f, 0.9f}, 0) == glm::vec4(1, 1, 0, 1));
    CHECK(sample(t, s, {0.51f, 0.1f}, 0) == glm::vec4(2, 0, 0, 1));
}

TEST_CASE("mip chain and trilinear blending", "[core][texture]") {
    Texture t = ramp_texture();
    REQUIRE(t.levels.size() == 3);  // 4x2, 2x1, 1x1
    CHECK(t.levels[1].width == 2);
    CHECK(t.levels[1].height == 1);
    CHECK(t.levels[1].texels[0].r == Approx(0.5f));  // mean of columns 0 and 1
    CHECK(t.levels[2].texels[0].r == Approx(1.5f));  // mean of all
    CHECK(t.levels[2].texels[0].g == Approx(0.5f));
    Sampler s = sampler(Filter::trilinear, Wrap::clamp);
    glm::vec2 uv{0.25f, 0.5f};  // level 1 texel 0's centre
    CHECK(sample(t, s, uv, 1.0f).r == Approx(0.5f));
    CHECK(sample(t, s, uv, 2.0f).r == Approx(1.5f));
    CHECK(sample(t, s, uv, 1.5f).r == Approx(1.0f));  // halfway between the two levels
    CHECK(sample(t, s, uv, 99.0f).r == Approx(1.5f)); // clamped to the last level
}

TEST_CASE("texture_lod is log2 of the footprint in texels", "[core][texture]") {
    Texture t = make_checkerboard("c", 256, 8, glm::vec4(1), glm::vec4(0));
    CHECK(texture_lod(t, {1.0f / 256, 0}, {0, 1.0f / 256}) == Approx(0.0f));
    CHECK(texture_lod(t, {2.0f / 256, 0}, {0, 1.0f / 256}) == Approx(1.0f));
    CHECK(texture_lod(t, {0, 0}, {0, 0}) == 0.0f);
    float unbounded = texture_lod(t, {INFINITY, 0}, {0, 0});
    CHECK(sample(t, Sampler{}, {0.3f, 0.3f}, unbounded) == t.levels.back().texels[0]);  // the coarsest level
    CHECK(t.levels.size() == 9);
}

TEST_CASE("non-finite uv never reads out of bounds", "[core][texture]") {
    Texture t = ramp_texture();
    glm::vec4 v = sample(t, sampler(Filter::trilinear, Wrap::repeat), {NAN, INFINITY}, NAN);
    CHECK(std::isfinite(v.r));
}

TEST_CASE("a coordinate past 2^31 texels saturates at 2^30 instead of overflowing int", "[core][texture]") {
    // 3000 columns whose red is the column: uv.x = 9e5 is texel x = 2.7e9, past int's range; its floor
    // saturates at 2^30, which repeats to column 2^30 mod 3000 = 2824 (an overflowed conversion gave INT_MIN,
    // column 352).
    Image img(3000, 1);
    for (int x = 0; x < 3000; ++x) img.at(x, 0) = glm::vec4(float(x), 0.0f, 0.0f, 1.0f);
    Texture t = make_texture("columns", img);
    CHECK(sample(t, sampler(Filter::nearest, Wrap::repeat), {9.0e5f, 0.5f}, 0).r == 2824.0f);
    CHECK(sample(t, sampler(Filter::bilinear, Wrap::repeat), {9.0e5f, 0.5f}, 0).r == 2824.0f);  // fraction 0
    CHECK(sample(t, sampler(Filter::nearest, Wrap::clamp), {-9.0e5f, 0.5f}, 0).r == 0.0f);
    CHECK(sample(t, sampler(Filter::nearest, Wrap::clamp), {9.0e5f, 0.5f}, 0).r == 2999.0f);
}

TEST_CASE("shade: ambient plus Lambert plus Blinn-Phong in closed form", "[core][shading]") {
    Scene scene;
    scene.ambient = glm::vec3(0.1f);
    Material m;
    m.diffuse = glm::vec3(0.5f);
    m.specular = glm::vec3(0.2f);
    m.shininess = 1.0f;
    scene.materials.push_back(m);
    Light light;
    light.position = {0.0f, 2.0f, 0.0f};  // straight above, distance 2
    light.intensity = 8.0f;               // irradiance 8 / 2^2 = 2
    scene.lights.push_back(light);
    SurfacePoint p;
    p.normal = {0.0f, 1.0f, 0.0f};
    glm::vec3 eye{0.0f, 1.0f, 0.0f};  // v = l = n, so h = n and n.h = 1
    glm::vec3 c = shade(scene, p, eye);
    CHECK(c.r == Approx(0.1f * 0.5f + 2.0f * (0.5f * 1.0f + 0.2f * 1.0f)));
    float visibility[] = {0.0f};
    CHECK(shade(scene, p, eye, visibility).r == Approx(0.05f));  // a shadowed light leaves only ambient
}

namespace {

using test::noise_texture;
using test::same_bits;

// sample_quad's 8-lane road against its 4-lane road and against sample(), lane by lane.
struct LaneRoads {
    int lanes = 0, differ_from_four = 0, differ_from_sample = 0;
    int eight = 0;  // lookups that the 8-lane road did
};

void compare_roads(const Texture& tex, const Sampler& s, const glm::vec2 (&uv)[4], float lod, LaneRoads& n) {
    glm::vec4 wide[4], narrow[4];
    if (sample_quad(tex, s, uv, lod, wide, 8) == 8) ++n.eight;
    CHECK(sample_quad(tex, s, uv, lod, narrow, 4) == 4);
    for (int k = 0; k < 4; ++k, ++n.lanes) {
        if (!same_bits(wide[k], narrow[k])) ++n.differ_from_four;
        if (!same_bits(wide[k], sample(tex, s, uv[k], lod))) ++n.differ_from_sample;
    }
}

// Lods over every level of a 64-texel side (7 levels): whole ones (no level blend), fractions, below 0 and past the
// coarsest, huge, not finite.
std::vector<float> road_lods(std::mt19937& rng) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<float> lods = {0.0f, 1.0f, 2.0f, 3.0f, 5.0f, 6.0f, 7.0f, -0.5f, -7.0f, 6.5f, 1e30f, -inf, inf, nan};
    std::uniform_real_distribution<float> d(-1.0f, 7.5f);
    for (int i = 0; i < 10; ++i) lods.push_back(d(rng));
    return lods;
}

} // namespace

TEST_CASE("sample_quad's 8-lane road gives its 4-lane road's and sample()'s bits", "[core][texture]") {
    // Power-of-two square and non-square, one texel, odd sides; quads within a texel and across several repeats;
    // each axis with its own wrap.
    const std::vector<Texture> textures = {noise_texture(64, 64, 21), noise_texture(64, 16, 22),
                                           noise_texture(1, 1, 23), noise_texture(12, 7, 24)};
    const Wrap wraps[] = {Wrap::repeat, Wrap::clamp, Wrap::mirror};
    std::mt19937 rng(25);
    const std::vector<float> lods = road_lods(rng);
    std::uniform_real_distribution<float> corner(-3.0f, 4.0f), step(-0.3f, 0.3f);
    LaneRoads n;
    int quads = 0;
    for (const Texture& tex : textures)
        for (Filter f : {Filter::nearest, Filter::bilinear, Filter::trilinear})
            for (Wrap wu : wraps)
                for (Wrap wv : wraps)
                    for (int q = 0; q < 12; ++q) {
                        float scale = q % 3 == 0 ? 0.002f : 1.0f;  // a third within a texel or two
                        glm::vec2 c{corner(rng), corner(rng)}, dx = scale * glm::vec2(step(rng), step(rng)),
                                  dy = scale * glm::vec2(step(rng), step(rng));
                        glm::vec2 uv[4] = {c, c + dx, c + dy, c + dx + dy};
                        if (q == 10) uv[0] = {-std::numeric_limits<float>::infinity(), 1e7f};  // saturated
                        if (q == 11) uv[1].x = std::numeric_limits<float>::quiet_NaN();  // read as 0
                        for (float lod : lods) compare_roads(tex, Sampler{f, wu, wv}, uv, lod, n), ++quads;
                    }
    CHECK(n.lanes == 4 * quads);
    CHECK(n.differ_from_four == 0);
    CHECK(n.differ_from_sample == 0);
    // The 8-lane road takes every bilinear and trilinear lookup with a repeat or clamp on each axis of the three
    // power-of-two textures, and with a clamp on both of the odd one, so those are compared; never a nearest one.
    if (lanes8::cpu_has_avx2()) {
        CHECK(n.eight >= (3 * 4 + 1) * 2 * 12 * int(lods.size()));
        CHECK(n.eight <= 4 * 9 * 2 * 12 * int(lods.size()));
    }
}

TEST_CASE("sample_four's 8-lane road gives its 4-lane road's and sample()'s bits, a lod per lane", "[core][texture]") {
    // Four unrelated uvs a lookup, each lane with its own lod (road_lods': whole, fractional, out of range, not
    // finite), so that one lookup mixes levels, blending and unblended lanes, lanes inside, on an edge and wrapped.
    const std::vector<Texture> textures = {noise_texture(64, 64, 31), noise_texture(64, 16, 32),
                                           noise_texture(1, 1, 33), noise_texture(12, 7, 34)};
    const Wrap wraps[] = {Wrap::repeat, Wrap::clamp, Wrap::mirror};
    std::mt19937 rng(35);
    const std::vector<float> lods = road_lods(rng);
    std::uniform_real_distribution<float> coordinate(-3.0f, 4.0f), near(0.2f, 0.8f);
    std::uniform_int_distribution<std::size_t> pick(0, lods.size() - 1);
    LaneRoads n;
    int quads = 0;
    for (const Texture& tex : textures)
        for (Filter f : {Filter::nearest, Filter::bilinear, Filter::trilinear})
            for (Wrap wu : wraps)
                for (Wrap wv : wraps)
                    for (int q = 0; q < 40; ++q, ++quads) {
                        Sampler s{f, wu, wv};
                        glm::vec2 uv[4];
                        float lod[4];
                        for (int k = 0; k < 4; ++k) {
                            bool inside = q % 2 == 0;  // half the lookups with every lane inside the texture
                            uv[k] = inside ? glm::vec2(near(rng), near(rng)) : glm::vec2(coordinate(rng), coordinate(rng));
                            lod[k] = q % 8 == 1 ? lods[std::size_t(q) % 7] : lods[pick(rng)];  // some all one whole lod
                        }
                        if (q == 39) uv[2] = {std::numeric_limits<float>::quiet_NaN(), 1e9f};
                        glm::vec4 wide[4], narrow[4];
                        if (sample_four(tex, s, uv, lod, wide, 8) == 8) ++n.eight;
                        CHECK(sample_four(tex, s, uv, lod, narrow, 4) == 4);
                        for (int k = 0; k < 4; ++k, ++n.lanes) {
                            if (!same_bits(wide[k], narrow[k])) ++n.differ_from_four;
                            if (!same_bits(wide[k], sample(tex, s, uv[k], lod[k]))) ++n.differ_from_sample;
                        }
                    }
    CHECK(n.lanes == 4 * quads);
    CHECK(quads == 4 * 3 * 3 * 3 * 40);
    CHECK(n.differ_from_four == 0);
    CHECK(n.differ_from_sample == 0);
    // As sample_quad's: at least every bilinear and trilinear lookup under repeat or clamp on the power-of-two
    // textures and clamp on the odd one; never a nearest one.
    if (lanes8::cpu_has_avx2()) {
        CHECK(n.eight >= (3 * 4 + 1) * 2 * 40);
        CHECK(n.eight <= 4 * 9 * 2 * 40);
    }
}
