// Homogeneous clipping (Sutherland-Hodgman) against the view volume, before the divide by w.
#include "raster/clip.h"
#include "raster/raster.h"
#include "raster_scenes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

using namespace rt;
using namespace rt::raster;

namespace {

ClipVertex vertex(glm::vec4 clip, glm::vec2 uv) {
    ClipVertex v;
    v.clip = clip;
    v.world = glm::vec3(clip);
    v.uv = uv;
    return v;
}

bool same_bits(const ClipVertex& a, const ClipVertex& b) {
    return std::memcmp(&a, &b, sizeof(ClipVertex)) == 0;
}

} // namespace

TEST_CASE("a triangle crossing the near plane is clipped at w + z = 0 with varyings interpolated", "[raster][clip]") {
    // a and c inside (w + z = 1), b outside (w + z = -2): both crossings are a third of the way towards b.
    ClipVertex a = vertex({0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f});
    ClipVertex b = vertex({0.0f, 0.0f, -3.0f, 1.0f}, {1.0f, 0.0f});
    ClipVertex c = vertex({0.5f, 0.0f, 0.0f, 1.0f}, {0.0f, 1.0f});
    ClipPolygon p = clip_triangle(a, b, c);
    REQUIRE(p.count == 4);
    CHECK(same_bits(p.v[0], a));
    CHECK(same_bits(p.v[3], c));
    // a -> b crossing: a + (b - a) / 3
    CHECK(p.v[1].clip.x == Approx(0.0f));
    CHECK(p.v[1].clip.z == Approx(-1.0f));
    CHECK(p.v[1].clip.w + p.v[1].clip.z == Approx(0.0f).margin(1e-6));
    CHECK(p.v[1].uv.x == Approx(1.0f / 3.0f));
    CHECK(p.v[1].uv.y == Approx(0.0f).margin(1e-7));
    // c -> b crossing, from the inside end: c + (b - c) / 3
    CHECK(p.v[2].clip.x == Approx(1.0f / 3.0f));
    CHECK(p.v[2].clip.w + p.v[2].clip.z == Approx(0.0f).margin(1e-6));
    CHECK(p.v[2].uv.x == Approx(1.0f / 3.0f));
    CHECK(p.v[2].uv.y == Approx(2.0f / 3.0f));
    CHECK(p.v[2].world.x == Approx(1.0f / 3.0f));
}

TEST_CASE("a vertex behind the eye (w < 0) is clipped away and never divided by", "[raster][clip]") {
    ClipVertex a = vertex({-0.5f, -0.5f, 0.5f, 1.0f}, {0.0f, 0.0f});
    ClipVertex b = vertex({0.5f, -0.5f, 0.5f, 1.0f}, {1.0f, 0.0f});
    ClipVertex c = vertex({0.0f, 2.0f, 3.0f, -2.0f}, {0.0f, 1.0f});  // behind the eye
    ClipPolygon p = clip_triangle(a, b, c);
    REQUIRE(p.count >= 3);
    for (int i = 0; i < p.count; ++i) {
        const glm::vec4& v = p.v[std::size_t(i)].clip;
        CHECK(v.w > 0.0f);
        for (int plane = 0; plane < clip_plane_count; ++plane) CHECK(plane_distance(v, plane) >= -1e-6f);
    }
}

TEST_CASE("outcodes: inside, outside one plane, not finite", "[raster][clip]") {
    CHECK(outcode({0.0f, 0.0f, 0.0f, 1.0f}) == 0u);
    CHECK(outcode({2.0f, 0.0f, 0.0f, 1.0f}) == (1u << 1));   // x > w
    CHECK(outcode({0.0f, 0.0f, -2.0f, 1.0f}) == (1u << 4));  // near
    CHECK(outcode({0.0f, 0.0f, 0.0f, std::nanf("")}) == 63u);
    ClipPolygon gone = clip_triangle(vertex({2.0f, 0.0f, 0.0f, 1.0f}, {}), vertex({3.0f, 1.0f, 0.0f, 1.0f}, {}),
                                     vertex({2.0f, 1.0f, 0.0f, 1.0f}, {}));
    CHECK(gone.count == 0);
}

TEST_CASE("two triangles sharing a clipped edge get bit-identical new vertices", "[raster][clip]") {
    ClipVertex s0 = vertex({-0.3f, 0.1f, 0.7f, 1.0f}, {0.1f, 0.2f});
    ClipVertex s1 = vertex({0.2f, -0.4f, -5.0f, 0.5f}, {0.9f, 0.3f});  // outside near
    ClipVertex l = vertex({0.6f, 0.6f, 0.2f, 1.0f}, {0.4f, 0.8f});
    ClipVertex r = vertex({-0.7f, -0.2f, 0.1f, 1.0f}, {0.7f, 0.1f});
    ClipPolygon p = clip_triangle(s0, s1, l);  // shared edge s0 -> s1
    ClipPolygon q = clip_triangle(s1, s0, r);  // shared edge s1 -> s0
    REQUIRE(p.count == 4);
    REQUIRE(q.count == 4);
    // p: s0, X(s0,s1), X(l,s1), l.   q: X(r,s1)... find the crossing of the shared edge in q.
    bool found = false;
    for (int i = 0; i < q.count; ++i) found = found || same_bits(q.v[std::size_t(i)], p.v[1]);
    CHECK(found);
}

TEST_CASE("a ground plane reaching behind the camera renders without NaN", "[raster][clip]") {
    Scene s = test::flat_scene(64);
    s.camera.eye = {0.0f, 1.0f, 0.0f};
    s.camera.target = {0.0f, 1.0f, -1.0f};
    // A large triangle on y = 0 around the eye (vertices behind it and far beyond the far plane).
    test::add_mesh(s, {{-1e3f, 0.0f, 1e3f}, {1e3f, 0.0f, 1e3f}, {0.0f, 0.0f, -1e3f}}, 3);
    s.meshes.back().normals.assign(3, glm::vec3(0.0f, 1.0f, 0.0f));
    RenderResult r = render_raster(s, plan_effects(s));
    CHECK(r.counters.at("triangles.clipped") == 1);
    CHECK(r.counters.at("triangles.culled") == 0);
    for (const glm::vec4& p : r.image.rgba)
        REQUIRE((std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b)));
    // Row y sees the ground at eye depth -1 / ndc.y (eye 1 above it, tan 45 = 1): within the far plane (10)
    // for ndc.y <= -0.1, i.e. rows 35..63; nothing above.
    CHECK(r.image.at(32, 63).a == 1.0f);
    CHECK(r.image.at(32, 0).a == 0.0f);
    CHECK(r.image.at(0, 34).a == 0.0f);
    CHECK(r.image.at(0, 35).a == 1.0f);
    CHECK(test::count_covered(r.image) == 64 * 29);
    // Depth along the view axis, closed form at the centre of row 50: ndc.y = 1 - 101/64.
    CHECK(test::aov(r.image, "depth", 10, 50) == Approx(-1.0 / (1.0 - 101.0 / 64.0)).epsilon(2e-4));
}
