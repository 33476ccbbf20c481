// Cube maps (section 15.3): GL's face selection (table 8.19), its inverse, seamless filtering across edges
// and corners, mip levels, degenerate faces and directions, and the OpenEXR / lat-long builders, all against
// values known in closed form.
#include "core/cubemap.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

using namespace rt;

namespace {

// Face f's texel (i, j) holds red = f * 1000 + j * n + i: every texel is told apart by its value.
CubeMap numbered_cube(int n) {
    std::array<Image, 6> faces;
    for (int f = 0; f < 6; ++f) {
        faces[std::size_t(f)] = Image(n, n);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) faces[std::size_t(f)].at(i, j) = glm::vec4(float(f * 1000 + j * n + i), 0, 0, 1);
    }
    return cube_from_faces("numbered", faces);
}

float texel_value(int f, int n, int i, int j) {
    return float(f * 1000 + j * n + i);
}

bool finite(glm::vec4 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

} // namespace

TEST_CASE("cube_coord follows GL table 8.19 on every face", "[core][cubemap]") {
    struct Case {
        glm::vec3 d;
        int face;
        glm::vec2 uv;  // ((sc / ma + 1) / 2, (tc / ma + 1) / 2)
    };
    const Case cases[] = {
        {{2.0f, 0.4f, -0.6f}, 0, {0.65f, 0.4f}},   // +x: sc = -rz, tc = -ry
        {{-2.0f, 0.4f, -0.6f}, 1, {0.35f, 0.4f}},  // -x: sc = rz, tc = -ry
        {{0.4f, 2.0f, -0.6f}, 2, {0.6f, 0.35f}},   // +y: sc = rx, tc = rz
        {{0.4f, -2.0f, -0.6f}, 3, {0.6f, 0.65f}},  // -y: sc = rx, tc = -rz
        {{0.4f, -0.6f, 2.0f}, 4, {0.6f, 0.65f}},   // +z: sc = rx, tc = -ry
        {{0.4f, -0.6f, -2.0f}, 5, {0.4f, 0.65f}},  // -z: sc = -rx, tc = -ry
    };
    for (const Case& c : cases) {
        CubeCoord cc = cube_coord(c.d);
        CHECK(cc.face == c.face);
        CHECK(cc.uv.x == Approx(c.uv.x));
        CHECK(cc.uv.y == Approx(c.uv.y));
    }
}

TEST_CASE("cube_coord resolves ties on edges and corners as x over y over z", "[core][cubemap]") {
    CHECK(cube_coord({1, 1, 0}).face == 0);
    CHECK(cube_coord({-1, 1, 0}).face == 1);
    CHECK(cube_coord({1, 0, -1}).face == 0);
    CHECK(cube_coord({0, 1, 1}).face == 2);
    CHECK(cube_coord({0, -1, -1}).face == 3);
    CHECK(cube_coord({1, 1, 1}).face == 0);
    CHECK(cube_coord({-1, -1, -1}).face == 1);
    CHECK(cube_coord({0, 0, -1}).face == 5);
    // On the +x / -z edge the +x face is read at its right border.
    CHECK(cube_coord({1, 0, -1}).uv.x == 1.0f);
}

TEST_CASE("cube_direction is the inverse of cube_coord", "[core][cubemap]") {
    for (int f = 0; f < 6; ++f) {
        for (float u : {0.01f, 0.3f, 0.5f, 0.77f, 0.99f}) {
            for (float v : {0.02f, 0.5f, 0.64f, 0.98f}) {
                glm::vec3 d = cube_direction(f, {u, v});
                CHECK(glm::length(d) == Approx(1.0f));
                CubeCoord c = cube_coord(d);
                CHECK(c.face == f);
                CHECK(c.uv.x == Approx(u).margin(1e-6));
                CHECK(c.uv.y == Approx(v).margin(1e-6));
            }
        }
    }
}

TEST_CASE("bilinear lookups at texel centres read that texel exactly", "[core][cubemap]") {
    const int n = 4;
    CubeMap cube = numbered_cube(n);
    for (int f = 0; f < 6; ++f) {
        glm::vec3 d = cube_direction(f, {2.5f / n, 1.5f / n});
        CHECK(sample_cube(cube, d, Filter::bilinear, 0.0f).r == Approx(texel_value(f, n, 2, 1)));
        CHECK(sample_cube(cube, d, Filter::nearest, 0.0f).r == Approx(texel_value(f, n, 2, 1)));
    }
}

TEST_CASE("seamless bilinear: a lookup on an edge is the mean of the two faces' edge texels", "[core][cubemap]") {
    const int n = 4;
    CubeMap cube = numbered_cube(n);
    for (int j = 0; j < n; ++j) {
        float tc = 2.0f * (float(j) + 0.5f) / float(n) - 1.0f;  // row j's centre on +x (tc = -ry)
        // The +x / -z edge: +x column n-1 meets -z column 0 in the same row.
        glm::vec4 a = sample_cube(cube, {1.0f, -tc, -1.0f}, Filter::bilinear, 0.0f);
        CHECK(a.r == Approx(0.5f * (texel_value(0, n, n - 1, j) + texel_value(5, n, 0, j))));
        // The +x / +z edge: +x column 0 meets +z column n-1.
        glm::vec4 b = sample_cube(cube, {1.0f, -tc, 1.0f}, Filter::bilinear, 0.0f);
        CHECK(b.r == Approx(0.5f * (texel_value(0, n, 0, j) + texel_value(4, n, n - 1, j))));
    }
    // The +x / +y edge along +x's top row: +x row 0 meets +y's right column (sc = rx = 1), row by -rz.
    for (int i = 0; i < n; ++i) {
        float sc = 2.0f * (float(i) + 0.5f) / float(n) - 1.0f;  // +x column i (sc = -rz)
        glm::vec4 c = sample_cube(cube, {1.0f, 1.0f, -sc}, Filter::bilinear, 0.0f);
        // On +y, tc = rz / ry = -sc: row (tc + 1) / 2 * n.
        int row = int(std::floor((-sc + 1.0f) * 0.5f * float(n)));
        CHECK(c.r == Approx(0.5f * (texel_value(0, n, i, 0) + texel_value(2, n, n - 1, row))));
    }
}

TEST_CASE("seamless bilinear: a lookup on a corner is the mean of the three corner texels", "[core][cubemap]") {
    const int n = 4;
    CubeMap cube = numbered_cube(n);
    // Corner (1, 1, 1): +x texel (0, 0), +y texel (n-1, n-1), +z texel (n-1, 0).
    float expected = (texel_value(0, n, 0, 0) + texel_value(2, n, n - 1, n - 1) + texel_value(4, n, n - 1, 0)) / 3.0f;
    CHECK(sample_cube(cube, {1, 1, 1}, Filter::bilinear, 0.0f).r == Approx(expected));
    // The same corner approached from inside each of the three faces reads (nearly) the same value.
    for (glm::vec3 d : {glm::vec3(1.0f, 0.9999f, 0.9999f), glm::vec3(0.9999f, 1.0f, 0.9999f),
                        glm::vec3(0.9999f, 0.9999f, 1.0f)})
        CHECK(sample_cube(cube, d, Filter::bilinear, 0.0f).r == Approx(expected).epsilon(1e-3));
}

TEST_CASE("bilinear and trilinear lookups inside a face blend its four texels as glm::mix, to the bit", "[core][cubemap]") {
    // Random texels on every face, random directions and lods: where all four taps of a level fall inside the face
    // (sample_cube reads them in place there), the lookup is glm::mix of those texels, weights as GL's.
    const int n = 8;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), coord(-1.0f, 1.0f), lod(-0.5f, 3.5f);
    std::array<Image, 6> faces;
    for (Image& face : faces) {
        face = Image(n, n);
        for (glm::vec4& t : face.rgba) t = {unit(rng), unit(rng), unit(rng), unit(rng)};
    }
    CubeMap cube = cube_from_faces("noise", faces);
    // Level `level`'s bilinear value at c, when its four taps are inside the face.
    auto inside = [&](const CubeCoord& c, int level, glm::vec4& value) {
        const MipLevel& m = cube.faces[std::size_t(c.face)].levels[std::size_t(level)];
        float x = c.uv.x * float(m.width) - 0.5f, y = c.uv.y * float(m.width) - 0.5f;
        int i = int(std::floor(x)), j = int(std::floor(y));
        if (i < 0 || j < 0 || i + 1 >= m.width || j + 1 >= m.width) return false;
        auto t = [&](int a, int b) { return m.texels[std::size_t(b * m.width + a)]; };
        float fx = x - std::floor(x), fy = y - std::floor(y);
        value = glm::mix(glm::mix(t(i, j), t(i + 1, j), fx), glm::mix(t(i, j + 1), t(i + 1, j + 1), fx), fy);
        return true;
    };
    int bilinear = 0, trilinear = 0, differing = 0, at_edges = 0;
    for (int k = 0; k < 3000; ++k) {
        glm::vec3 d{coord(rng), coord(rng), coord(rng)};
        CubeCoord c = cube_coord(d);
        glm::vec4 expected;
        if (!inside(c, 0, expected)) {
            ++at_edges;
            continue;
        }
        ++bilinear;
        glm::vec4 got = sample_cube(cube, d, Filter::bilinear, 0.0f);
        if (std::memcmp(&got, &expected, sizeof got) != 0) ++differing;
        float l = lod(rng);
        float lc = std::clamp(l, 0.0f, float(cube.faces[0].levels.size() - 1));
        int l0 = int(std::floor(lc)), l1 = std::min(l0 + 1, int(cube.faces[0].levels.size() - 1));
        glm::vec4 a, b;
        if (!inside(c, l0, a) || !inside(c, l1, b)) continue;
        float f = lc - float(l0);
        glm::vec4 blended = f > 0.0f ? glm::mix(a, b, f) : a;
        ++trilinear;
        got = sample_cube(cube, d, Filter::trilinear, l);
        if (std::memcmp(&got, &blended, sizeof got) != 0) ++differing;
    }
    CHECK(bilinear > 1500);  // most lookups inside the face at level 0,
    CHECK(trilinear > 300);  // many in both of their levels,
    CHECK(at_edges > 300);   // and the rest across an edge (the tests above check those)
    CHECK(differing == 0);
}

TEST_CASE("trilinear reads the mip chain of every face", "[core][cubemap]") {
    const int n = 2;
    CubeMap cube = numbered_cube(n);
    REQUIRE(cube.faces[0].levels.size() == 2);
    for (int f = 0; f < 6; ++f) {
        glm::vec3 centre = cube_direction(f, {0.5f, 0.5f});
        float mean = 0.25f * (texel_value(f, n, 0, 0) + texel_value(f, n, 1, 0) + texel_value(f, n, 0, 1) +
                              texel_value(f, n, 1, 1));
        CHECK(sample_cube(cube, centre, Filter::trilinear, 1.0f).r == Approx(mean));
        CHECK(sample_cube(cube, centre, Filter::trilinear, 50.0f).r == Approx(mean));  // clamped to the last level
        CHECK(sample_cube(cube, centre, Filter::trilinear, std::numeric_limits<float>::infinity()).r == Approx(mean));
        // Level 0 at the face centre is the mean of the four texels too (bilinear at their common corner).
        CHECK(sample_cube(cube, centre, Filter::trilinear, 0.5f).r == Approx(mean));
    }
    // Off centre, lod 0.5 is halfway between level 0 and level 1.
    glm::vec3 d = cube_direction(0, {0.25f, 0.25f});
    float l0 = texel_value(0, n, 0, 0);
    float l1 = sample_cube(cube, d, Filter::trilinear, 1.0f).r;
    CHECK(sample_cube(cube, d, Filter::trilinear, 0.5f).r == Approx(0.5f * (l0 + l1)));
}

TEST_CASE("cube maps with 1x1 faces filter seamlessly", "[core][cubemap]") {
    CubeMap cube = numbered_cube(1);
    REQUIRE(cube.faces[0].levels.size() == 1);
    for (int f = 0; f < 6; ++f) CHECK(sample_cube(cube, cube_direction(f, {0.5f, 0.5f}), Filter::bilinear, 0).r == Approx(1000.0f * float(f)));
    CHECK(sample_cube(cube, {1, 0, -1}, Filter::bilinear, 0).r == Approx(0.5f * (0.0f + 5000.0f)));
    CHECK(sample_cube(cube, {1, 1, 1}, Filter::trilinear, 3.0f).r == Approx((0.0f + 2000.0f + 4000.0f) / 3.0f));
}

TEST_CASE("zero and non-finite directions read the +x face centre and stay finite", "[core][cubemap]") {
    CubeMap cube = numbered_cube(4);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    glm::vec4 centre = sample_cube(cube, {1, 0, 0}, Filter::bilinear, 0);
    for (glm::vec3 d : {glm::vec3(0.0f), glm::vec3(nan, 0, 0), glm::vec3(0, nan, 1), glm::vec3(inf, 1, 0),
                        glm::vec3(-0.0f, 0.0f, -0.0f)}) {
        CubeCoord c = cube_coord(d);
        CHECK(c.face == 0);
        CHECK(c.uv == glm::vec2(0.5f));
        for (Filter f : {Filter::nearest, Filter::bilinear, Filter::trilinear}) {
            glm::vec4 v = sample_cube(cube, d, f, nan);
            CHECK(finite(v));
        }
        CHECK(sample_cube(cube, d, Filter::bilinear, 0).r == centre.r);
    }
    // Tiny and huge directions select faces like unit ones.
    CHECK(cube_coord({1e-30f, 0, 0}).face == 0);
    CHECK(cube_coord({0, -1e30f, 0}).face == 3);
}

TEST_CASE("cube_lod measures the footprint in level-0 texels", "[core][cubemap]") {
    CubeMap cube = numbered_cube(8);
    CHECK(cube_lod(cube, 2.0f / 8.0f) == Approx(0.0f).margin(1e-6));
    CHECK(cube_lod(cube, 8.0f / 8.0f) == Approx(2.0f));
    CHECK(cube_lod(cube, 0.0f) == 0.0f);
    CHECK(cube_lod(cube, std::numeric_limits<float>::quiet_NaN()) == 0.0f);
    CHECK(cube_lod(cube, std::numeric_limits<float>::infinity()) == std::numeric_limits<float>::max());
}

namespace {

// OpenEXR's forward cube-strip convention (ImfEnvmap.cpp, CubeMap::direction and CubeMap::pixelPosition),
// written out independently of the builder: the strip pixel and direction of position p on `face`.
glm::vec3 exr_direction(int face, glm::vec2 p, int sof) {
    glm::vec2 pos = p / float(sof - 1) * 2.0f - 1.0f;
    switch (face) {
    case 0: return {1, pos.x, pos.y};
    case 1: return {-1, pos.x, pos.y};
    case 2: return {pos.x, 1, pos.y};
    case 3: return {pos.x, -1, pos.y};
    case 4: return {pos.x, pos.y, 1};
    default: return {pos.x, pos.y, -1};
    }
}

glm::ivec2 exr_pixel(int face, glm::ivec2 p, int sof) {
    int min = face * sof, max = min + sof - 1;
    switch (face) {
    case 0: return {p.y, max - p.x};
    case 1: return {sof - 1 - p.y, max - p.x};
    case 2: return {p.x, max - p.y};
    case 3: return {p.x, min + p.y};
    case 4: return {sof - 1 - p.x, max - p.y};
    default: return {p.x, max - p.y};
    }
}

} // namespace

TEST_CASE("cube_from_strip follows OpenEXR's cube layout", "[core][cubemap]") {
    // A strip whose every pixel holds its own OpenEXR direction: the cube must return the lookup direction.
    const int sof = 16;
    Image strip(sof, 6 * sof);
    for (int f = 0; f < 6; ++f)
        for (int y = 0; y < sof; ++y)
            for (int x = 0; x < sof; ++x) {
                glm::ivec2 px = exr_pixel(f, {x, y}, sof);
                strip.at(px.x, px.y) = glm::vec4(glm::normalize(exr_direction(f, glm::vec2(x, y), sof)), 1.0f);
            }
    CubeMap cube = cube_from_strip("strip", strip);
    REQUIRE(cube.size == sof);
    for (int f = 0; f < 6; ++f)
        for (glm::vec2 uv : {glm::vec2(0.5f), glm::vec2(0.2f, 0.7f), glm::vec2(0.9f, 0.1f)}) {
            glm::vec3 d = cube_direction(f, uv);
            glm::vec3 got(sample_cube(cube, d, Filter::bilinear, 0));
            CHECK(glm::length(got - d) < 0.02f);  // bilinear between directions one texel (~0.12 rad) apart
        }
}

namespace {

// A 128 x 64 lat-long image whose pixel centres, at ((i + 0.5) / w, (j + 0.5) / h), each hold their direction by
// ImfEnvmap's formula.
Image direction_panorama() {
    const int w = 128, h = 64;
    const float pi = 3.14159265358979f;
    Image ll(w, h);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            float lat = -pi * ((float(j) + 0.5f) / float(h) - 0.5f);
            float lon = -2.0f * pi * ((float(i) + 0.5f) / float(w) - 0.5f);
            ll.at(i, j) = glm::vec4(std::sin(lon) * std::cos(lat), std::sin(lat), std::cos(lon) * std::cos(lat), 1);
        }
    return ll;
}

} // namespace

TEST_CASE("cube_from_latlong follows OpenEXR's lat-long layout", "[core][cubemap]") {
    Image ll = direction_panorama();
    CubeMap cube = cube_from_latlong("ll", ll, 16);
    for (int f = 0; f < 6; ++f)
        for (glm::vec2 uv : {glm::vec2(0.5f), glm::vec2(0.2f, 0.7f), glm::vec2(0.9f, 0.1f)}) {
            glm::vec3 d = cube_direction(f, uv);
            glm::vec3 got(sample_cube(cube, d, Filter::bilinear, 0));
            CHECK(glm::length(got - d) < 0.03f);
        }
    // The named axes: +z in the middle column, +x a quarter in from the left, +y at the top.
    CHECK(sample_cube(cube, {0, 0, 1}, Filter::bilinear, 0).z == Approx(1.0f).margin(0.01));
    CHECK(sample_cube(cube, {1, 0, 0}, Filter::bilinear, 0).x == Approx(1.0f).margin(0.01));
    CHECK(sample_cube(cube, {0, 1, 0}, Filter::bilinear, 0).y == Approx(1.0f).margin(0.01));
}

TEST_CASE("sample_latlong reads the panorama along a direction, at its own resolution", "[core][cubemap]") {
    // Each pixel holds its centre's direction (ImfEnvmap's formula): a lookup returns about the direction itself,
    // far closer than through a 16-texel cube resampled from it.
    Image ll = direction_panorama();
    LatLongMap map{ll, false};
    CubeMap cube = cube_from_latlong("ll", ll, 16);
    double panorama_error = 0.0, cube_error = 0.0;
    for (glm::vec3 d : {glm::vec3(0.3f, 0.5f, 0.81f), glm::vec3(-0.7f, 0.1f, 0.2f), glm::vec3(0.2f, -0.9f, -0.4f)}) {
        glm::vec3 u = glm::normalize(d);
        panorama_error = std::max(panorama_error, double(glm::length(glm::vec3(sample_latlong(map, d)) - u)));
        cube_error = std::max(cube_error, double(glm::length(glm::vec3(sample_cube(cube, d, Filter::bilinear, 0)) - u)));
    }
    CHECK(panorama_error < 2e-3);  // bilinear between directions 2 pi / 128 = 0.049 rad apart: error ~ 0.049^2 / 8
    CHECK(cube_error > 2.0 * panorama_error);
    // At a pixel centre's direction the lookup is that pixel (up to the float rounding of the angles).
    glm::vec4 centre = ll.at(40, 20);
    glm::vec4 got = sample_latlong(map, glm::vec3(centre) * 3.0f);  // any length
    for (int c = 0; c < 3; ++c) CHECK(got[c] == Approx(centre[c]).margin(1e-4));
    // A texel of the resampled cube is the panorama's lookup along its centre's direction.
    glm::vec3 d = cube_direction(2, {(3 + 0.5f) / 16.0f, (9 + 0.5f) / 16.0f});
    glm::vec4 texel = cube.faces[2].levels[0].texels[9 * 16 + 3];
    for (int c = 0; c < 3; ++c) CHECK(texel[c] == Approx(sample_latlong(map, d)[c]).margin(1e-6));
    // A zero or non-finite direction reads +x, as sample_cube does; the result is finite.
    glm::vec4 plus_x = sample_latlong(map, {1, 0, 0});
    CHECK(sample_latlong(map, {0, 0, 0}) == plus_x);
    CHECK(sample_latlong(map, {std::numeric_limits<float>::quiet_NaN(), 0, 0}) == plus_x);
    CHECK(plus_x.x == Approx(1.0f).margin(2e-3));
}
