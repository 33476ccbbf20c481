// Normal mapping (15.2), core side: decoding n = 2 rgb - 1 against closed forms, the fall-backs (zero texel,
// zero or degenerate tangents, mirrored uvs), MikkTSpace-style tangents against the closed-form dP/du, and the
// baked normal map of a height field against its analytic normal within the quantisation bound.
#include "core/height_field.h"
#include "core/normal_map.h"
#include "core/shapes.h"
#include "core/tangents.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>
#include <limits>

using namespace rt;

namespace {

bool unit_and_finite(glm::vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::abs(glm::length(v) - 1.0f) < 1e-5f;
}

const glm::vec3 N(0.0f, 0.0f, 1.0f);
const glm::vec4 T(1.0f, 0.0f, 0.0f, 1.0f);

} // namespace

TEST_CASE("decode: (1 0.5 0.5) is the tangent and (0.5 0.5 1) the normal", "[core][normal_map]") {
    CHECK(decode_normal({1.0f, 0.5f, 0.5f}, 1.0f) == glm::vec3(1.0f, 0.0f, 0.0f));
    CHECK(decode_normal({0.5f, 0.5f, 1.0f}, 1.0f) == glm::vec3(0.0f, 0.0f, 1.0f));
    CHECK(decode_normal({0.5f, 1.0f, 0.5f}, 1.0f) == glm::vec3(0.0f, 1.0f, 0.0f));
    // In the frame N = +z, T = +x (w = +1): B = cross(N, T) = +y, the image's "up" (glTF's green channel).
    CHECK(glm::length(tangent_to_world(N, T, decode_normal({1.0f, 0.5f, 0.5f}, 1.0f)) - glm::vec3(1, 0, 0)) < 1e-6f);
    CHECK(glm::length(tangent_to_world(N, T, decode_normal({0.5f, 1.0f, 0.5f}, 1.0f)) - glm::vec3(0, 1, 0)) < 1e-6f);
    CHECK(glm::length(tangent_to_world(N, T, decode_normal({0.5f, 0.5f, 1.0f}, 1.0f)) - N) < 1e-6f);
    // w = -1 mirrors the bitangent.
    CHECK(glm::length(tangent_to_world(N, {1, 0, 0, -1}, decode_normal({0.5f, 1.0f, 0.5f}, 1.0f)) - glm::vec3(0, -1, 0)) < 1e-6f);
}

TEST_CASE("decode: scale multiplies x and y before renormalising", "[core][normal_map]") {
    // rgb (0.75, 0.5, 0.75) -> (0.5, 0, 0.5); scale 2 -> (1, 0, 0.5) / |.|.
    glm::vec3 m = decode_normal({0.75f, 0.5f, 0.75f}, 2.0f);
    CHECK(m.x == Approx(1.0 / std::sqrt(1.25)));
    CHECK(m.z == Approx(0.5 / std::sqrt(1.25)));
    CHECK(decode_normal({0.75f, 0.5f, 0.75f}, 0.0f) == glm::vec3(0.0f, 0.0f, 1.0f));
}

TEST_CASE("decode: a texel of (0.5 0.5 0.5) falls back to the interpolated normal", "[core][normal_map]") {
    CHECK(decode_normal({0.5f, 0.5f, 0.5f}, 1.0f) == glm::vec3(0.0f));
    glm::vec3 n = glm::normalize(glm::vec3(0.3f, 0.4f, 0.8f));
    CHECK(tangent_to_world(n, T, decode_normal({0.5f, 0.5f, 0.5f}, 1.0f)) == n);
    // Scale 0 with a texel of z = 0.5 is the zero vector too.
    CHECK(tangent_to_world(n, T, decode_normal({1.0f, 0.0f, 0.5f}, 0.0f)) == n);
}

TEST_CASE("zero and degenerate tangents and mirrored uvs give finite unit normals", "[core][normal_map]") {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    glm::vec3 m = decode_normal({0.9f, 0.2f, 0.7f}, 1.0f);
    for (glm::vec4 t : {glm::vec4(0.0f), glm::vec4(0, 0, 1, 1), glm::vec4(0, 0, -3, -1), glm::vec4(nan, 0, 0, 1),
                        glm::vec4(inf, 1, 0, 1), glm::vec4(1e-30f, 0, 0, 0), glm::vec4(1, 0, 0, -1)}) {
        glm::vec3 r = tangent_to_world(N, t, m);
        CHECK(unit_and_finite(r));
        CHECK(r.z == Approx(m.z).margin(1e-5));  // the normal's share is kept whatever the tangent
    }
    // Generated tangents on a quad whose uvs are mirrored (u runs against x): w = -1 and the frame still works.
    Mesh quad = make_plane({2.0f, 2.0f}, {1.0f, 1.0f}, 1);
    for (glm::vec2& uv : quad.uvs) uv.x = 1.0f - uv.x;
    generate_tangents(quad);
    for (const glm::vec4& t : quad.tangents) {
        CHECK(glm::length(glm::vec3(t) - glm::vec3(-1, 0, 0)) < 1e-6f);
        CHECK(glm::length(glm::cross(glm::vec3(0, 1, 0), glm::vec3(t)) * t.w - glm::vec3(0, 0, -1)) < 1e-6f);  // B = -dP/dv
        CHECK(unit_and_finite(tangent_to_world({0, 1, 0}, t, m)));
    }
    // A triangle with all three uvs equal (zero uv area): an arbitrary tangent perpendicular to the normal.
    Mesh flat = make_plane({2.0f, 2.0f}, {1.0f, 1.0f}, 1);
    for (glm::vec2& uv : flat.uvs) uv = glm::vec2(0.5f);
    generate_tangents(flat);
    for (std::size_t i = 0; i < flat.tangents.size(); ++i) {
        CHECK(unit_and_finite(glm::vec3(flat.tangents[i])));
        CHECK(std::abs(glm::dot(glm::vec3(flat.tangents[i]), flat.normals[i])) < 1e-6f);
        CHECK(std::abs(flat.tangents[i].w) == 1.0f);
    }
}

TEST_CASE("generated tangents of a plane are dP/du with the bitangent along -dP/dv", "[core][normal_map]") {
    Mesh plane = make_plane({3.0f, 2.0f}, {2.0f, 1.0f}, 4);
    generate_tangents(plane);
    REQUIRE(plane.tangents.size() == plane.positions.size());
    for (std::size_t i = 0; i < plane.tangents.size(); ++i) {
        glm::vec4 t = plane.tangents[i];
        CHECK(glm::length(glm::vec3(t) - glm::vec3(1, 0, 0)) < 1e-6f);  // u grows along +x
        CHECK(t.w == 1.0f);  // cross(+y, +x) = -z = -dP/dv (v grows along +z)
    }
}

TEST_CASE("generated tangents of a uv sphere follow the closed-form dP/du", "[core][normal_map]") {
    Mesh sphere = make_sphere(1.5f, 48, 24, {1.0f, 1.0f});
    generate_tangents(sphere);
    double worst = 0.0, worst_seam = 0.0;
    for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
        glm::vec3 p = sphere.positions[i] / 1.5f;
        glm::vec4 t = sphere.tangents[i];
        REQUIRE(unit_and_finite(glm::vec3(t)));
        CHECK(std::abs(glm::dot(glm::vec3(t), sphere.normals[i])) < 1e-5f);
        if (std::abs(p.y) > 0.9f) continue;  // near the poles dP/du vanishes and the caps' fans skew the sums
        // shapes.h: u = 0 at -z, 0.25 at -x, 0.5 at +z: u turns -z -> -x -> +z, so dP/du ~ (p.z, 0, -p.x).
        glm::vec3 du = glm::normalize(glm::vec3(p.z, 0.0f, -p.x));
        double e = glm::length(glm::vec3(t) - du);
        bool seam = sphere.uvs[i].x == 0.0f || sphere.uvs[i].x == 1.0f;
        (seam ? worst_seam : worst) = std::max(seam ? worst_seam : worst, e);
        CHECK(t.w == 1.0f);
    }
    WARN("largest |T - dP/du| on the 48 x 24 sphere within 64 degrees of the equator: " << worst
         << " off the seam, " << worst_seam << " on it");
    // Off the seam the chords on either side of a vertex tilt oppositely and cancel; on the seam (its vertices
    // are split, their uvs differ) only one side's chord counts, tilted by half a segment: pi / 48 = 0.065.
    CHECK(worst < 1e-5);  // measured 5.3e-7
    CHECK(worst_seam < 0.07);
}

TEST_CASE("a mirroring transform keeps the bitangent meaning of w", "[core][normal_map]") {
    Mesh plane = make_plane({2.0f, 2.0f}, {1.0f, 1.0f}, 1);
    generate_tangents(plane);
    Mesh mirrored = plane;
    transform_mesh(mirrored, object_matrix({0, 0, 0}, {0, 0, 0}, {-1.0f, 1.0f, 1.0f}));
    Mesh regenerated = mirrored;
    regenerated.tangents.clear();
    generate_tangents(regenerated);
    for (std::size_t i = 0; i < mirrored.tangents.size(); ++i) {
        CHECK(glm::length(glm::vec3(mirrored.tangents[i]) - glm::vec3(regenerated.tangents[i])) < 1e-6f);
        CHECK(mirrored.tangents[i].w == regenerated.tangents[i].w);
        CHECK(mirrored.tangents[i].w == -1.0f);
    }
}

TEST_CASE("height field gradients match finite differences of the height", "[core][normal_map]") {
    for (HeightPattern pattern : {HeightPattern::bumps, HeightPattern::sinusoid}) {
        HeightFieldParams p;
        p.pattern = pattern, p.size = {3.0f, 2.0f}, p.amplitude = 0.2f, p.frequency = 3.0f;
        for (glm::dvec2 uv : {glm::dvec2(0.13, 0.71), glm::dvec2(0.5, 0.25), glm::dvec2(0.91, 0.04)}) {
            double h = 1e-6;
            double hx = (height(p, uv + glm::dvec2(h, 0)) - height(p, uv - glm::dvec2(h, 0))) / (2 * h * p.size.x);
            double hz = (height(p, uv + glm::dvec2(0, h)) - height(p, uv - glm::dvec2(0, h))) / (2 * h * p.size.y);
            glm::dvec2 g = height_gradient(p, uv);
            CHECK(g.x == Approx(hx).margin(1e-7));
            CHECK(g.y == Approx(hz).margin(1e-7));
        }
    }
}

// The largest angle (radians) between the baked map's decoded texels, taken to world space on the flat
// rectangle's frame (T = +x, B = -z, N = +y), and the exact normal at the texel centres.
double worst_bake_angle(int bits) {
    HeightFieldParams p;
    p.pattern = HeightPattern::sinusoid, p.amplitude = 0.15f, p.frequency = 2.0f, p.map_resolution = 64, p.bit_depth = bits;
    Texture tex = bake_normal_map(p, "baked");
    const MipLevel& level = tex.levels[0];
    double worst = 0.0;
    for (int j = 0; j < level.height; ++j)
        for (int i = 0; i < level.width; ++i) {
            glm::vec3 m = decode_normal(glm::vec3(level.texels[std::size_t(j * level.width + i)]), 1.0f);
            glm::vec3 world = tangent_to_world({0, 1, 0}, {1, 0, 0, 1}, m);
            glm::dvec3 exact = height_normal(p, {(i + 0.5) / 64.0, (j + 0.5) / 64.0});
            glm::dvec3 w(world);  // the angle by atan2: acos loses half the digits near 0
            worst = std::max(worst, std::atan2(glm::length(glm::cross(w, exact)), glm::dot(w, exact)));
        }
    return worst;
}

TEST_CASE("the baked normal map of a sinusoid matches its analytic normal to quantisation error", "[core][normal_map]") {
    // Rounding each channel moves it by at most 1/(2 (2^b - 1)), each decoded component by 1/(2^b - 1), the
    // vector by at most sqrt(3)/(2^b - 1) before renormalising; for a unit vector that bounds the angle by
    // asin of it: 8 bits: 6.8e-3 rad; 16 bits: 2.6e-5 rad (plus float rounding, ~1e-6).
    double bound8 = std::asin(std::sqrt(3.0) / 255.0), bound16 = std::asin(std::sqrt(3.0) / 65535.0) + 2e-6;
    double a8 = worst_bake_angle(8), a16 = worst_bake_angle(16);
    WARN("worst baked-normal angle: 8 bits " << a8 << " rad (bound " << bound8 << "), 16 bits " << a16
                                             << " rad (bound " << bound16 << ")");
    CHECK(a8 <= bound8);
    CHECK(a16 <= bound16);
    CHECK(a8 > 20 * a16);  // the 8-bit map is coarser, as quantisation says
    CHECK(quantise(0.5f, 8) == Approx(128.0f / 255.0f));
}

TEST_CASE("the fine mesh of a height field has the exact normals and heights", "[core][normal_map]") {
    HeightFieldParams p;
    p.fine_subdivisions = 16;
    Mesh fine = make_fine_mesh(p);
    CHECK(fine.indices.size() / 3 == 2u * 16u * 16u);
    for (std::size_t i = 0; i < fine.positions.size(); ++i) {
        glm::dvec2 uv(fine.uvs[i]);
        CHECK(fine.positions[i].y == Approx(height(p, uv)).margin(1e-6));
        CHECK(fine.positions[i].x == Approx((uv.x - 0.5) * p.size.x).margin(1e-5));
        CHECK(unit_and_finite(fine.normals[i]));
    }
}

TEST_CASE("the coarse mesh's mapped normal through the baked map is the fine surface's normal", "[core][normal_map]") {
    HeightFieldParams p;
    p.pattern = HeightPattern::bumps, p.amplitude = 0.12f, p.frequency = 3.0f, p.map_resolution = 512, p.bit_depth = 16;
    Scene scene;
    scene.textures.push_back(bake_normal_map(p, "baked"));
    Material m;
    m.normal_texture = 0;
    m.normal_sampler = Sampler{Filter::bilinear, Wrap::clamp, Wrap::clamp};
    scene.materials.push_back(m);
    Mesh coarse = make_plane(p.size, {1.0f, 1.0f}, 1);
    coarse.tangents.assign(coarse.positions.size(), glm::vec4(1, 0, 0, 1));
    double worst = 0.0;
    for (glm::dvec2 uv : {glm::dvec2(0.1, 0.2), glm::dvec2(0.37, 0.81), glm::dvec2(0.6, 0.45), glm::dvec2(0.93, 0.66)}) {
        glm::vec3 n = mapped_normal(scene, coarse, {{0, 1, 0}, {1, 0, 0, 1}, glm::vec2(uv), {}, {}});
        glm::dvec3 exact = height_normal(p, uv);
        worst = std::max(worst, glm::length(glm::dvec3(n) - exact));
    }
    CHECK(worst < 5e-3);  // bilinear interpolation between 512^2 texel centres
}

TEST_CASE("object-space normal maps turn with the object", "[core][normal_map]") {
    // One texel encoding the object-space direction +x: (1, 0.5, 0.5).
    Image texel(1, 1, glm::vec4(1.0f, 0.5f, 0.5f, 1.0f));
    Scene scene;
    scene.textures.push_back(make_texture("object_space", texel));
    Material m;
    m.normal_texture = 0;
    m.normal_space = NormalSpace::object;
    m.normal_sampler = Sampler{Filter::nearest, Wrap::clamp, Wrap::clamp};
    scene.materials.push_back(m);
    Mesh plane = make_plane({1.0f, 1.0f}, {1.0f, 1.0f}, 1);
    transform_mesh(plane, object_matrix({0, 0, 0}, {0, 90, 0}, {1, 1, 1}));  // +x turns to -z
    glm::vec3 n = mapped_normal(scene, plane, {{0, 1, 0}, {}, {0.5f, 0.5f}, {}, {}});
    CHECK(glm::length(n - glm::vec3(0, 0, -1)) < 1e-5f);
}

TEST_CASE("image height field: Catmull-Rom reproduces a ramp and its gradient in closed form", "[core][normal_map]") {
    // g(i, j) = i / (W - 1) at the texel centres u_i = (i + 0.5) / W: a linear function of u, which Catmull-Rom
    // splines reproduce exactly away from the clamped borders, so h = A (u W - 0.5) / (W - 1) and
    // dh/du = A W / (W - 1), dh/dv = 0.
    const int W = 16, H = 8;
    HeightFieldParams p;
    p.pattern = HeightPattern::image;
    p.amplitude = 0.25f;
    p.size = {2.0f, 1.0f};
    p.image = {W, H, std::vector<float>(std::size_t(W * H))};
    for (int j = 0; j < H; ++j)
        for (int i = 0; i < W; ++i) p.image.values[std::size_t(j * W + i)] = float(i) / float(W - 1);
    for (double u : {0.13, 0.31, 0.5, 0.77, 0.86}) {
        for (double v : {0.05, 0.5, 0.95}) {
            CHECK(height(p, {u, v}) == Approx(0.25 * (u * W - 0.5) / (W - 1)).margin(1e-12));
            glm::dvec2 g = height_gradient(p, {u, v});  // per scene unit: d/dx = d/du / size.x
            CHECK(g.x == Approx(0.25 * W / (W - 1) / 2.0).margin(1e-12));
            CHECK(g.y == Approx(0.0).margin(1e-12));
        }
    }
}

TEST_CASE("image height field: the gradient is continuous across texel edges", "[core][normal_map]") {
    // Bilinear heights would jump in gradient at every texel edge; Catmull-Rom's is C1 (to rounding).
    HeightFieldParams p;
    p.pattern = HeightPattern::image;
    p.amplitude = 1.0f;
    p.size = {1.0f, 1.0f};
    p.image = {5, 5, {0.1f, 0.9f, 0.3f, 0.7f, 0.2f, 0.8f, 0.0f, 1.0f, 0.4f, 0.6f, 0.5f, 0.2f, 0.9f, 0.1f, 0.3f,
                      0.6f, 0.4f, 0.8f, 0.2f, 0.7f, 0.3f, 0.5f, 0.1f, 0.9f, 0.0f}};
    const double eps = 1e-9;
    for (int edge = 1; edge < 4; ++edge) {
        double u = (edge + 0.5) / 5.0;  // a texel centre is where the spline's pieces meet
        for (double v : {0.33, 0.52, 0.71}) {
            glm::dvec2 left = height_gradient(p, {u - eps, v}), right = height_gradient(p, {u + eps, v});
            CHECK(std::abs(left.x - right.x) < 1e-6);
            CHECK(std::abs(left.y - right.y) < 1e-6);
            CHECK(std::isfinite(height(p, {u, v})));
        }
    }
    // outside [0, 1]^2 (clamped indices): finite
    CHECK(std::isfinite(height(p, {-0.5, 1.5})));
    CHECK(std::isfinite(height_gradient(p, {1.5, -0.5}).x));
}
